// Exercise 08: the first-visit returns of one episode (Sutton & Barto §5.1, the box "First-visit
// MC prediction").
#pragma once

#include <vector>

#include "core/types.hpp"

namespace rl::exercises {

// The return that follows the first visit of one state in an episode.
struct FirstVisitReturn {
  State state = -1;
  double g = 0.0;  // G_t for the first t with S_t = state
};

// One episode S_0, R_1, S_1, R_2, ..., S_{T−1}, R_T (then a terminal state): states[t] = S_t and
// rewards[t] = R_{t+1}, both of length T. The returns, computed backwards from G_T = 0:
//
//   G_t = R_{t+1} + γ G_{t+1}                                            (eq. 3.9, G ← γG + R)
//
// Returns one entry per distinct state of the episode, in the order of their first visits, each
// with G_t of that first visit (a later visit of the same state is not averaged in: that would be
// every-visit MC). An empty episode has no entries.
std::vector<FirstVisitReturn> first_visit_returns(const std::vector<State>& states,
                                                  const std::vector<double>& rewards, double gamma);

}  // namespace rl::exercises
