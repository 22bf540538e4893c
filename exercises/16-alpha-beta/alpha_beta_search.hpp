// Exercise 16: alpha-beta pruning (Russell & Norvig §5.3, Figure 5.5; the course lecture on
// games), over the toolkit's game interface (planning/game.hpp).
#pragma once

#include "exercises/15-minimax/game_tree.hpp"
#include "planning/game.hpp"
#include "planning/tic_tac_toe.hpp"

namespace rl::exercises {

struct AlphaBetaCount {
  double value = 0.0;     // for MAX (player 0): V(s) if α < V(s) < β, else a bound (see below)
  long long nodes = 0;    // positions visited: s and every position searched below it
  long long cutoffs = 0;  // positions where the loop stopped because α ≥ β
};

// Alpha-beta search of `state` with the window (alpha, beta), for MAX:
//   α: the value MAX is already assured of higher up the tree; β: the same for MIN.
//
//   at the end of the game:  return returns(s, 0)
//   MAX to move:  best = −∞; for each move a, in the order legal_actions lists them:
//                   best = max(best, αβ(apply(s, a), α, β));  α = max(α, best);
//                   if α ≥ β: stop (a cut-off: MIN above will never let the game come here)
//   MIN to move:  best = +∞; ... best = min(best, ...);  β = min(β, best);  the same stop
//   return best
//
// The value equals the minimax value whenever it lies strictly inside (alpha, beta); otherwise
// it is ≤ alpha (fail low) or ≥ beta (fail high). `nodes` counts 1 for `state` plus the counts
// of the children searched (a finished game counts 1); `cutoffs` counts the positions, this one
// and those below it, where α ≥ β after a move's value was taken in (the loop stops there; the
// toolkit counts it even after the last move). Call it with (−∞, +∞) for the exact value.
//
// Written once for every game of the toolkit; student.cpp instantiates it for tic-tac-toe and
// for a hand-built game tree.
template <planning::Game G>
AlphaBetaCount alpha_beta_count(const G& game, const typename G::State& state, double alpha,
                                double beta);

}  // namespace rl::exercises
