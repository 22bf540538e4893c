// Evaluating a policy over beliefs by simulation on the true POMDP.
//
// Episode i: the hidden state s₀ ~ b₀; at each step t < H the policy sees only the exact belief
// b_t (never s_t) and picks a_t; the world gives r_t = R(s_t, a_t), s_{t+1} ~ T(·|s_t,a_t) and
// o_{t+1} ~ Z(·|s_{t+1},a_t); the harness updates b_{t+1} = SE(b_t, a_t, o_{t+1}) with
// update_belief. The return is G = Σ_{t<H} γ^t r_t, and the estimate of the policy's value
// V^π(b₀) truncated at H is the mean of G over N episodes, with its standard error s/√N.
//
// Streams: episode i draws from its own seed e_i = rl::derive_seed(seed, i); the world (s₀, T, Z)
// from make_rng(e_i, 0) and the policy from make_rng(e_i, 1). So the numbers do not depend on how
// episodes are spread over threads, and two policies that act alike meet the same world
// (common random numbers: their difference has less noise than either value).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/rng.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

using BeliefPolicy = std::function<Action(const Belief&, Rng&)>;

struct EvaluationOptions {
  int episodes = 100;          // N ≥ 1
  int horizon = 100;           // H ≥ 1 steps per episode
  std::uint64_t seed = 0;      // episode i uses derive_seed(seed, i)
  double gamma = -1.0;         // [0, 1]; negative: the POMDP's γ
  int threads = 1;             // episodes split over this many threads (same numbers): 1 to 256
  bool keep_episodes = false;  // fill EvaluationResult::episodes
  // Stop an episode once the hidden state is absorbing with reward 0 (every later reward is 0,
  // so the returns are unchanged; only the step counts differ).
  bool stop_when_absorbed = true;
};

// Throws InvalidOption naming the option and its allowed range.
void validate(const EvaluationOptions& options);

struct EpisodeSummary {
  double discounted_return = 0.0;  // Σ γ^t r_t
  double total_reward = 0.0;       // Σ r_t
  int steps = 0;                   // steps taken (< H when the episode was absorbed)
  bool absorbed = false;           // it reached an absorbing zero-reward state
};

struct EvaluationResult {
  double mean = 0.0;            // mean discounted return
  double standard_error = 0.0;  // sample standard deviation / √N (0 when N = 1)
  double mean_total_reward = 0.0;
  int episodes = 0;
  std::vector<EpisodeSummary> per_episode;  // when keep_episodes
};

// With threads > 1 the policy is called from several threads at once: it must be safe to call
// concurrently (a pure function of the belief and the rng it is given, as the ones here are).
EvaluationResult evaluate_policy(const FinitePomdp& pomdp, const BeliefPolicy& policy,
                                 const EvaluationOptions& options = {});

// One step of an episode, for lessons that print it.
struct TraceStep {
  int t = 0;
  Belief belief;                         // b_t, what the policy saw
  State state = -1;                      // s_t, hidden from the policy (a lesson may reveal it)
  Action action = -1;                    // a_t
  double reward = 0.0;                   // r_t = R(s_t, a_t)
  State next_state = -1;                 // s_{t+1}
  Observation observation = -1;          // o_{t+1}
  double observation_probability = 0.0;  // P(o_{t+1} | b_t, a_t)
  Belief next_belief;                    // b_{t+1}
};

struct EpisodeTrace {
  std::vector<TraceStep> steps;
  EpisodeSummary summary;  // the same numbers evaluate_policy gives episode `episode`
};

// Episode `episode` of evaluate_policy with these options (same streams, same numbers), step by
// step. options.episodes, threads and keep_episodes are ignored.
EpisodeTrace trace_episode(const FinitePomdp& pomdp, const BeliefPolicy& policy,
                           const EvaluationOptions& options = {}, std::uint64_t episode = 0);

// Per state: true when the state is absorbing with reward 0 (T(s|s,a) = 1 and R(s,a) = 0 for
// every a), so nothing happens after it: a gridworld's goal, heaven and hell's done.
std::vector<bool> absorbing_zero_reward_states(const FinitePomdp& pomdp);

// Policies to compare against.
// The same action at every belief. Throws InvalidModel for an action out of range.
BeliefPolicy constant_policy(const FinitePomdp& pomdp, Action a);
// A uniformly random action at every step.
BeliefPolicy uniform_random_policy(const FinitePomdp& pomdp);

}  // namespace rl::pomdp
