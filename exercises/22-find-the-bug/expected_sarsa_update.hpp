// Exercise 22: find the bug in an Expected SARSA update (Sutton & Barto §6.6, eq. 6.9).
#pragma once

#include "mdp/environment.hpp"
#include "mdp/policy.hpp"

namespace rl::exercises {

// One Expected SARSA backup of Q(S,A) for the transition t = (S, A, R, S′), with π the
// ε-greedy policy with respect to q and every action of the table legal in every state:
//
//   Q(S,A) ← Q(S,A) + α [ R + γ Σ_a π(a|S′) Q(S′,a) − Q(S,A) ]              (eq. 6.9)
//
// where π(a|S′) = ε/|A| for every action, plus (1 − ε)/k for each of the k greedy actions
// (those with the largest Q(S′,a)). When t.terminated, S′ is terminal: nothing follows it and
// the target is R. A transition cut by a time limit (t.truncated alone) still bootstraps.
// Changes q(S,A) and nothing else; returns its new value.
double expected_sarsa_update(mdp::ActionValues& q, const mdp::Transition& t, double alpha,
                             double gamma, double epsilon);

}  // namespace rl::exercises
