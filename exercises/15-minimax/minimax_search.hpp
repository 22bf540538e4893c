// Exercise 15: the minimax value of a game position (Russell & Norvig §5.2; the course lecture
// on games), over the toolkit's game interface (planning/game.hpp).
#pragma once

#include "exercises/15-minimax/game_tree.hpp"
#include "planning/game.hpp"
#include "planning/tic_tac_toe.hpp"

namespace rl::exercises {

struct MinimaxCount {
  double value = 0.0;   // V(s) for MAX (player 0), whoever is to move at s
  long long nodes = 0;  // positions visited: s and every position below it, finished games too
};

// The minimax value of `state` for MAX, by a full walk of the game tree below it:
//
//   V(s) = returns(s, 0)        when s ends the game
//   V(s) = max_a V(apply(s, a)) when MAX (player 0) is to move at s
//   V(s) = min_a V(apply(s, a)) when MIN (player 1) is to move at s
//
// and the number of positions the walk visits: 1 for s itself, plus the counts of the children's
// walks (a finished game counts 1). Each path is walked on its own: a position reached by two
// move orders is visited twice. No depth limit, no pruning.
//
// Written once for every game of the toolkit (the planning::Game concept); student.cpp
// instantiates it for tic-tac-toe and for a hand-built game tree.
template <planning::Game G>
MinimaxCount plain_minimax(const G& game, const typename G::State& state);

}  // namespace rl::exercises
