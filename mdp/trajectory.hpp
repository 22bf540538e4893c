// Trajectories: run an episode, compute its returns, mark first visits (Sutton & Barto §3.3, §5.1).
//
//   Episode ep = run_episode(env, [&](State s, Rng& r) { return pi.sample(s, r); }, rng, 1000);
//   std::vector<double> g = discounted_returns(ep.rewards, 0.9);   // g[t] = G_t
//   std::vector<bool> first = first_visit_mask(ep.states);         // first-visit MC uses g[t]
//                                                                  // where first[t]; every-visit
//                                                                  // MC uses every t
#pragma once

#include <concepts>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/types.hpp"
#include "mdp/environment.hpp"

namespace rl::mdp {

// S_0, A_0, R_1, S_1, A_1, R_2, ..., S_{T-1}, A_{T-1}, R_T, S_T.
// states[t] = S_t and actions[t] = A_t for t < T; rewards[t] = R_{t+1}; final_state = S_T.
struct Episode {
  std::vector<State> states;
  std::vector<Action> actions;
  std::vector<double> rewards;
  bool terminated = false;  // S_T is terminal
  bool truncated = false;   // stopped by a time limit (the environment's, or max_steps)
  State final_state = -1;   // S_T

  int length() const { return static_cast<int>(rewards.size()); }  // T
};

// Runs one episode from env.reset(rng), choosing A_t = act(S_t, rng), for at most max_steps
// steps (then truncated). A template, so a concrete (final) Env makes no virtual call; it works
// as well with Environment&. Throws InvalidOption when max_steps < 1.
template <class Env, class Policy>
requires std::invocable<Policy&, State, Rng&> Episode run_episode(Env& env, Policy&& act, Rng& rng,
                                                                  int max_steps) {
  if (max_steps < 1) {
    throw InvalidOption(fmt::format("run_episode: max_steps {} must be >= 1", max_steps));
  }
  Episode ep;
  State s = env.reset(rng);
  for (int t = 0; t < max_steps; ++t) {
    const Action a = act(s, rng);
    const StepResult r = env.step(a, rng);
    ep.states.push_back(s);
    ep.actions.push_back(a);
    ep.rewards.push_back(r.reward);
    s = r.next;
    if (r.terminated || r.truncated) {
      ep.terminated = r.terminated;
      ep.truncated = r.truncated;
      break;
    }
  }
  ep.final_state = s;
  if (!ep.terminated && !ep.truncated) ep.truncated = true;  // hit max_steps
  return ep;
}

// G_t = R_{t+1} + γ G_{t+1}, G_T = 0 (S&B eq. 3.9), computed backwards; result[t] = G_t.
// Throws InvalidOption unless γ ∈ [0, 1].
std::vector<double> discounted_returns(std::span<const double> rewards, double gamma);

// mask[t] is true when states[t] does not occur in states[0..t): first-visit MC (S&B §5.1).
std::vector<bool> first_visit_mask(std::span<const State> states);
// The same for state-action pairs (S_t, A_t) (S&B §5.2). Throws InvalidModel when the sizes differ.
std::vector<bool> first_visit_mask(std::span<const State> states, std::span<const Action> actions);

}  // namespace rl::mdp
