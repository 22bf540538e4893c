// Exercise 14: Dyna-Q's planning step (Sutton & Barto §8.2, the box "Tabular Dyna-Q", step (f)).
#pragma once

#include "core/rng.hpp"
#include "tabular/dyna_q.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

// Step (f) of Tabular Dyna-Q, n times:
//
//   S ← a random previously observed state             model.random_observed_state(rng)
//   A ← a random action previously taken in S          model.random_tried_action(S, rng)
//   R, S′ ← Model(S, A)                                model.predict(S, A)
//   Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − Q(S,A) ]                           (eq. 6.8)
//
// The max runs over legal(S′), the legal actions of S′; when the model says S′ is terminal
// (prediction.terminal), nothing follows and the target is R alone. Draw the state, then the
// action, in that order, from `rng` only. n = 0 does nothing; the model holds at least one pair.
void dyna_q_planning(tabular::ActionValues& q, const tabular::DeterministicModel& model,
                     const tabular::LegalActions& legal, int n, double alpha, double gamma,
                     Rng& rng);

}  // namespace rl::exercises
