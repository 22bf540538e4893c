// Exercise 10: the SARSA update (Sutton & Barto §6.4, eq. 6.7).
#pragma once

#include "core/types.hpp"
#include "mdp/environment.hpp"
#include "mdp/policy.hpp"

namespace rl::exercises {

// One SARSA backup of Q(S,A) for the transition t = (S, A, R, S′) and the action A′ = next_action
// that the agent will take in S′:
//
//   Q(S,A) ← Q(S,A) + α [ R + γ Q(S′,A′) − Q(S,A) ]                      (eq. 6.7)
//
// S = t.state, A = t.action, R = t.reward, S′ = t.next. When t.terminated, S′ is terminal: no
// action follows (next_action is -1) and the target is R alone. A transition cut by a time
// limit (t.truncated, not terminated) still bootstraps on Q(S′,A′). Changes q(S,A) and nothing
// else; returns its new value.
double sarsa_update(mdp::ActionValues& q, const mdp::Transition& t, Action next_action,
                    double alpha, double gamma);

}  // namespace rl::exercises
