// Negamax (Knuth & Moore 1975): minimax written once for both players. In a zero-sum game what is
// good for one player is bad for the other, so with values taken for the player to move,
//
//   V(s) = returns(s) for the player to move     at the end of the game
//   V(s) = eval(s) for the player to move        at the depth limit
//   V(s) = max_a −V(s·a)                         otherwise
//
// It visits exactly the nodes minimax visits and returns the same values.
#pragma once

#include <limits>
#include <vector>

#include "planning/minimax.hpp"
#include "planning/search.hpp"

namespace rl::planning {

struct NegamaxOptions {
  int depth = -1;  // plies to look ahead; -1: to the end of the game
};

namespace detail {

template <Game G, class Eval>
class NegamaxSearch {
 public:
  using State = typename G::State;
  NegamaxSearch(const G& game, Eval& eval)
      : game_(game),
        eval_(eval),
        pv_(game.max_game_length() + 1),
        buffers_(static_cast<std::size_t>(game.max_game_length() + 1)) {}

  // V(s) for the player to move at s.
  double value(const State& s, int depth, int ply) {
    ++stats.nodes;
    pv_.clear(ply);
    const int player = game_.current_player(s);
    if (game_.is_terminal(s)) return game_.returns(s, player);
    if (depth == 0) {
      ++stats.leaves;
      return eval_(s, player);
    }
    std::vector<Action>& moves = buffers_[static_cast<std::size_t>(ply)];
    game_.legal_actions(s, moves);
    double best = -std::numeric_limits<double>::infinity();
    for (Action a : moves) {
      const State child = game_.apply(s, a);
      // Players alternate, so the child's value for its player is negated. (Finished games are
      // scored here, without a call of their own, as in minimax.)
      const double v = game_.is_terminal(child) ? -end_of_game(child, ply + 1)
                                                : -value(child, depth - 1, ply + 1);
      if (ply == 0) root_values.push_back({a, v});
      if (v > best) {
        best = v;
        pv_.update(ply, a);
      }
    }
    return best;
  }

  // A terminal node: counted and scored for the player to move there.
  double end_of_game(const State& s, int ply) {
    ++stats.nodes;
    pv_.clear(ply);
    return game_.returns(s, game_.current_player(s));
  }

  SearchStats stats;
  std::vector<ActionValue> root_values;
  const PvTable& pv() const { return pv_; }

 private:
  const G& game_;
  Eval& eval_;
  PvTable pv_;
  std::vector<std::vector<Action>> buffers_;
};

}  // namespace detail

template <Game G, class Eval = ZeroEvaluation>
requires LeafEvaluation<Eval, G> SearchResult negamax(const G& game, const typename G::State& root,
                                                      NegamaxOptions options = {}, Eval eval = {}) {
  const int depth = detail::search_depth(options.depth, "NegamaxOptions.depth");
  const int plies = depth < 0 ? game.max_game_length() + 1 : depth;
  detail::NegamaxSearch<G, Eval> search(game, eval);
  SearchResult result;
  result.value = search.value(root, plies, 0);
  result.principal_variation = search.pv().line();
  if (!result.principal_variation.empty()) result.best_action = result.principal_variation[0];
  result.root_values = search.root_values;
  result.exact = search.stats.leaves == 0;
  result.stats = search.stats;
  result.stats.depth = plies;
  return result;
}

}  // namespace rl::planning
