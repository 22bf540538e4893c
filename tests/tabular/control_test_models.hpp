// Small models shared by the TD control tests (not a test file itself).
#pragma once

#include <cmath>
#include <vector>

#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular::testing {

// A small deterministic MDP with cycles, a self-loop and two ways to the terminal state 4.
//   s0: a0 → s1 (r 0),   a1 → s2 (r −3)
//   s1: a0 → s0 (r −2),  a1 → s3 (r 1)
//   s2: a0 → s3 (r 2),   a1 → s2 (r −0.5)  (self-loop)
//   s3: a0 → s4 (r 5, terminal),  a1 → s0 (r −1)
// Episodes start uniformly in s0..s3. With γ = 0.9, by hand: q*(3,·) = (5, −1 + 0.9·4.95),
// q*(2,·) = (2 + 0.9·5, −0.5 + 0.9·6.5), q*(1,·) = (−2 + 0.9·4.95, 1 + 0.9·5),
// q*(0,·) = (0.9·5.5, −3 + 0.9·6.5): every optimal action leads by at least 1.15.
inline mdp::FiniteMdp small_deterministic_mdp() {
  mdp::MdpBuilder b(5, 2);
  b.set_name("small deterministic");
  b.add_transition(0, 0, 1.0, 1, 0.0).add_transition(0, 1, 1.0, 2, -3.0);
  b.add_transition(1, 0, 1.0, 0, -2.0).add_transition(1, 1, 1.0, 3, 1.0);
  b.add_transition(2, 0, 1.0, 3, 2.0).add_transition(2, 1, 1.0, 2, -0.5);
  b.add_transition(3, 0, 1.0, 4, 5.0).add_transition(3, 1, 1.0, 0, -1.0);
  b.set_terminal(4);
  return b.build();
}

// Largest |Q(s,a) − Q*(s,a)| over the legal pairs of non-terminal states.
inline double max_error(const mdp::FiniteMdp& mdp, const ActionValues& q,
                        const ActionValues& q_star) {
  double worst = 0.0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (const Action a : mdp.legal_actions(s)) {
      worst = std::max(worst, std::abs(q(s, a) - q_star(s, a)));
    }
  }
  return worst;
}

// Largest error over the optimal pairs only (those in q*'s greedy sets `optimal`).
template <class OptimalSets>
double max_error_on_optimal_pairs(const mdp::FiniteMdp& mdp, const ActionValues& q,
                                  const ActionValues& q_star, const OptimalSets& optimal) {
  double worst = 0.0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (const Action a : mdp.legal_actions(s)) {
      if (optimal.contains(s, a)) worst = std::max(worst, std::abs(q(s, a) - q_star(s, a)));
    }
  }
  return worst;
}

// Is every greedy action of q (the maximum over legal actions) optimal?
template <class OptimalSets>
bool greedy_is_optimal(const mdp::FiniteMdp& mdp, const ActionValues& q,
                       const OptimalSets& optimal) {
  for (State s = 0; s < mdp.num_states(); ++s) {
    const auto legal = mdp.legal_actions(s);
    if (legal.empty()) continue;
    Action best = legal.front();
    for (const Action a : legal) {
      if (q(s, a) > q(s, best)) best = a;
    }
    if (!optimal.contains(s, best)) return false;
  }
  return true;
}

}  // namespace rl::tabular::testing
