// Exercise 12: Double Q-learning's update (Sutton & Barto §6.7, the Double Q-learning box).
#pragma once

#include <span>

#include "core/rng.hpp"
#include "core/types.hpp"
#include "mdp/environment.hpp"
#include "mdp/policy.hpp"

namespace rl::exercises {

// One Double Q-learning backup for the transition t = (S, A, R, S′). Flip a fair coin,
// `rl::uniform01(rng) < 0.5`; on heads update Q1, on tails Q2:
//
//   Q1(S,A) ← Q1(S,A) + α [ R + γ Q2(S′, argmax_a Q1(S′,a)) − Q1(S,A) ]       (eq. 6.10)
//   Q2(S,A) ← Q2(S,A) + α [ R + γ Q1(S′, argmax_a Q2(S′,a)) − Q2(S,A) ]
//
// The table updated picks the action A* = argmax over next_actions (the actions legal in S′;
// ties broken at random with rng), and the other table values it. When t.terminated the target
// is R alone (next_actions is then usually empty). A transition cut by a time limit
// (t.truncated, not terminated) still bootstraps. Changes the one entry Q1(S,A) or Q2(S,A) and
// nothing else; returns which table it updated: 1 or 2.
int double_q_update(mdp::ActionValues& q1, mdp::ActionValues& q2, const mdp::Transition& t,
                    std::span<const Action> next_actions, double alpha, double gamma, Rng& rng);

}  // namespace rl::exercises
