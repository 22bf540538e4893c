// Exercise 16: write alpha_beta_count of alpha_beta_search.hpp. README.md says what it does;
// `exercise check 16` tells you how far you are.
#include "exercises/16-alpha-beta/alpha_beta_search.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

template <planning::Game G>
AlphaBetaCount alpha_beta_count(const G& game, const typename G::State& state, double alpha,
                                double beta) {
  // TODO: minimax with the window (alpha, beta), counting nodes and cut-offs.
  RL_EXERCISE_TODO("16-alpha-beta", "alpha_beta_count", game, state, alpha, beta);
}

// The games the checks and `exercise run 16` search (nothing to edit below).
template AlphaBetaCount alpha_beta_count(const planning::TicTacToe&,
                                         const planning::TicTacToe::State&, double, double);
template AlphaBetaCount alpha_beta_count(const GameTree&, const GameTree::State&, double, double);

}  // namespace rl::exercises
