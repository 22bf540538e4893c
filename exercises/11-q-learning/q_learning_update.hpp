// Exercise 11: the Q-learning update (Sutton & Barto §6.5, eq. 6.8).
#pragma once

#include <span>

#include "core/types.hpp"
#include "mdp/environment.hpp"
#include "mdp/policy.hpp"

namespace rl::exercises {

// One Q-learning backup of Q(S,A) for the transition t = (S, A, R, S′):
//
//   Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − Q(S,A) ]                  (eq. 6.8)
//
// S = t.state, A = t.action, R = t.reward, S′ = t.next; the max runs over next_actions, the
// actions legal in S′ (the table's other entries of S′ are unused). When t.terminated, S′ is
// terminal and the target is R alone (next_actions is then usually empty: do not take a max
// over it). A transition cut by a time limit (t.truncated, not terminated) still bootstraps.
// Changes q(S,A) and nothing else; returns its new value.
double q_learning_update(mdp::ActionValues& q, const mdp::Transition& t,
                         std::span<const Action> next_actions, double alpha, double gamma);

}  // namespace rl::exercises
