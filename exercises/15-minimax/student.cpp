// Exercise 15: write plain_minimax of minimax_search.hpp. README.md says what it does;
// `exercise check 15` tells you how far you are.
#include "exercises/15-minimax/minimax_search.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

template <planning::Game G>
MinimaxCount plain_minimax(const G& game, const typename G::State& state) {
  // TODO: the value for MAX and the positions visited. Replace the line below by the walk.
  RL_EXERCISE_TODO("15-minimax", "plain_minimax", game, state);
}

// The games the checks and `exercise run 15` search (nothing to edit below).
template MinimaxCount plain_minimax(const planning::TicTacToe&, const planning::TicTacToe::State&);
template MinimaxCount plain_minimax(const GameTree&, const GameTree::State&);

}  // namespace rl::exercises
