// Exercise 09: the TD(0) update (Sutton & Barto §6.1, eq. 6.2).
#pragma once

#include <vector>

#include "core/types.hpp"

namespace rl::exercises {

// One TD(0) backup of V(s) for the transition s → next with reward R:
//
//   V(s) ← V(s) + α [ R + γ V(next) − V(s) ]                              (eq. 6.2)
//
// When `terminal` is true, `next` is a terminal state and its value counts as 0, whatever
// v[next] holds: the target is R alone. Changes v[s] only, and returns the TD error
// δ = R + γ V(next) − V(s) (computed with V(s) before the update).
double td_zero_update(std::vector<double>& v, State s, double reward, State next, bool terminal,
                      double alpha, double gamma);

}  // namespace rl::exercises
