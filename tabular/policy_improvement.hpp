// Policy improvement (Sutton & Barto §4.2): action values from state values, and the greedy
// policy with respect to them.
//
//   q(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v(s')                  (S&B eq. 4.6)
//   π'(s) = argmax_a q(s,a)                                    (S&B eq. 4.9)
//
// Ties are kept: every action within the tie tolerance of the best one is greedy, and the
// improved policy spreads its probability uniformly over them (S&B §4.2: "each maximizing action
// can be given a portion of the probability"). Because the policy-stable test asks only that the
// old policy's actions be among the greedy ones, policy iteration never oscillates between
// equally good actions (S&B Exercise 4.4).
#pragma once

#include "tabular/dp_types.hpp"

namespace rl::tabular {

// q(s,a) for every legal pair (eq. 4.6); −∞ for illegal actions and in terminal states.
ActionValues action_values(const FiniteMdp& mdp, const Values& v, double gamma);

struct GreedyPolicy {
  TabularPolicy policy{0, 0};  // uniform over the greedy actions of each state
  ActionSets actions;          // the greedy actions of each state (empty for terminal states)
};

// a is greedy in s when q(s,a) ≥ max_b q(s,b) − tie_tolerance · max(1, |max_b q(s,b)|), i.e. the
// tolerance is absolute for values below 1 in size and relative above.
GreedyPolicy greedy_policy(const FiniteMdp& mdp, const ActionValues& q,
                           double tie_tolerance = 1e-9);

// The greedy policy with respect to v: greedy_policy(action_values(v)).
GreedyPolicy improve_policy(const FiniteMdp& mdp, const Values& v, double gamma,
                            double tie_tolerance = 1e-9);

// Policy stable (S&B §4.3): in every state, every action the old policy takes (π(a|s) > 0) is
// greedy. Moving between tied actions therefore does not count as a change.
bool is_policy_stable(const FiniteMdp& mdp, const TabularPolicy& old_policy,
                      const ActionSets& greedy_actions);

// The number of states where the old policy takes an action that is not greedy.
int count_changed_states(const FiniteMdp& mdp, const TabularPolicy& old_policy,
                         const ActionSets& greedy_actions);

// Whether every action π takes is greedy for v (eq. 4.9 with the tie tolerance of
// greedy_policy): the same answer as
//   count_changed_states(mdp, π, improve_policy(mdp, v, γ, tie_tolerance).actions) == 0
// but computed state by state without building q or the greedy policy, and stopping at the first
// state where π takes a non-greedy action (modified policy iteration asks this often).
bool is_greedy_for(const FiniteMdp& mdp, const TabularPolicy& policy, const Values& v,
                   double gamma, double tie_tolerance = 1e-9);

}  // namespace rl::tabular
