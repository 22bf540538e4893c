// Exercise 15, solved by the toolkit: rl::planning::minimax (planning/minimax.hpp) walks the
// whole tree and counts every node it visits; it reports the value for the player to move at the
// root, so MIN's value is negated back to MAX's.
#include "exercises/15-minimax/minimax_search.hpp"

#include "planning/minimax.hpp"

namespace rl::exercises {

template <planning::Game G>
MinimaxCount plain_minimax(const G& game, const typename G::State& state) {
  const planning::SearchResult r = planning::minimax(game, state);
  const double for_max = game.current_player(state) == 0 ? r.value : -r.value;
  return {.value = for_max, .nodes = r.stats.nodes};
}

template MinimaxCount plain_minimax(const planning::TicTacToe&, const planning::TicTacToe::State&);
template MinimaxCount plain_minimax(const GameTree&, const GameTree::State&);

}  // namespace rl::exercises
