// Helpers shared by the prediction tests (not a test file itself): sampled episodes of the
// equiprobable random policy, feeding an episode step by step, and the largest error.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/policy.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular::testing {

// `count` episodes of the equiprobable random policy, each at most max_steps long.
inline std::vector<mdp::Episode> random_policy_episodes(const mdp::FiniteMdp& mdp, int count,
                                                        std::uint64_t seed,
                                                        int max_steps = 100000) {
  const mdp::TabularPolicy pi = mdp::TabularPolicy::uniform(mdp);
  mdp::MdpEnvironment env(mdp);
  Rng rng = make_rng(seed);
  std::vector<mdp::Episode> episodes;
  for (int e = 0; e < count; ++e) {
    episodes.push_back(mdp::run_episode(
        env, [&](State s, Rng& r) { return pi.sample(s, r); }, rng, max_steps));
  }
  return episodes;
}

// The transition of step t of an episode, as the episode loop would pass it.
inline Transition step_of(const mdp::Episode& ep, int t) {
  const bool last = t == ep.length() - 1;
  const std::size_t i = static_cast<std::size_t>(t);
  return Transition{ep.states[i],          ep.actions[i],
                    ep.rewards[i],         last ? ep.final_state : ep.states[i + 1],
                    last && ep.terminated, last && ep.truncated};
}

// Largest |v(s) − exact(s)| over the non-terminal states.
inline double max_error(const mdp::FiniteMdp& mdp, const mdp::Values& v, const mdp::Values& exact) {
  double worst = 0.0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (!mdp.is_terminal(s)) worst = std::max(worst, std::abs(v(s) - exact(s)));
  }
  return worst;
}

}  // namespace rl::tabular::testing
