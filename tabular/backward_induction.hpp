// Finite-horizon dynamic programming by backward induction (Bellman 1957; S&B §4 with a horizon;
// the course lecture "Deep RL Part II", background planning on the road map L, M, R).
//
// With H steps left and v_H = 0, for t = H−1 down to 0:
//   v_t(s) = max_a [ r(s,a) + γ Σ_s' p(s'|s,a) v_{t+1}(s') ]
// v_t is the best expected return of the remaining H − t steps; the optimal policy is
// non-stationary: π_t(s) = argmax_a of that bracket.
//
// solve_acyclic is the lecture's procedure for a model without cycles: start from the terminal
// states and give each state its value as soon as every state it can reach has one, so each
// state is backed up exactly once and the values are exact for any horizon.
#pragma once

#include <vector>

#include "tabular/dp_types.hpp"

namespace rl::tabular {

struct BackwardInductionResult {
  int horizon = 0;
  std::vector<Values> values;               // values[t], t = 0..H; values[H] = 0
  std::vector<ActionSets> optimal_actions;  // [t], t = 0..H−1: the optimal actions at stage t
  std::vector<TabularPolicy> policies;      // [t]: uniform over those actions
};

// Throws InvalidOption for a horizon outside [0, 1e6], γ outside [0, 1] or a bad tolerance.
BackwardInductionResult backward_induction(const FiniteMdp& mdp, int horizon, double gamma = 1.0,
                                           double tie_tolerance = 1e-9);

struct AcyclicSolution {
  Values values;               // exact v*, 0 in terminal states
  ActionSets optimal_actions;  // the optimal actions of each state
  std::vector<State> order;    // the states in the order they were solved (terminals first)
};

// Throws InvalidModel naming a state on a cycle when the model has one (use value iteration).
AcyclicSolution solve_acyclic(const FiniteMdp& mdp, double gamma = 1.0,
                              double tie_tolerance = 1e-9);

}  // namespace rl::tabular
