// Exercise 16, solved the way the toolkit does it: rl::planning::AlphaBeta::value
// (planning/alpha_beta.hpp) with the transposition table and the move ordering off (the checks
// compare with that search). AlphaBeta keeps its window private, so its lines are written out
// here, for MAX, with a window given by the caller.
#include <algorithm>
#include <limits>
#include <vector>

#include "exercises/16-alpha-beta/alpha_beta_search.hpp"

namespace rl::exercises {

template <planning::Game G>
AlphaBetaCount alpha_beta_count(const G& game, const typename G::State& state, double alpha,
                                double beta) {
  AlphaBetaCount r{.value = 0.0, .nodes = 1, .cutoffs = 0};
  if (game.is_terminal(state)) {
    r.value = game.returns(state, 0);
    return r;
  }
  const int player = game.current_player(state);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double best = player == 0 ? -kInf : kInf;
  for (Action a : planning::legal_actions(game, state)) {
    const AlphaBetaCount child = alpha_beta_count(game, game.apply(state, a), alpha, beta);
    r.nodes += child.nodes;
    r.cutoffs += child.cutoffs;
    if (player == 0) {  // MAX raises α
      best = std::max(best, child.value);
      alpha = std::max(alpha, best);
    } else {  // MIN lowers β
      best = std::min(best, child.value);
      beta = std::min(beta, best);
    }
    if (alpha >= beta) {  // the opponent already has something better: prune the rest
      ++r.cutoffs;
      break;
    }
  }
  r.value = best;
  return r;
}

template AlphaBetaCount alpha_beta_count(const planning::TicTacToe&,
                                         const planning::TicTacToe::State&, double, double);
template AlphaBetaCount alpha_beta_count(const GameTree&, const GameTree::State&, double, double);

}  // namespace rl::exercises
