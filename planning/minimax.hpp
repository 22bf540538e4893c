// Minimax search (von Neumann 1928; Shannon 1950), as in the lectures: X is MAX, O is MIN.
//
//   V(s) = returns(s) for MAX                 when s ends the game
//   V(s) = eval(s) for MAX                    when the depth limit is reached (the "leaf")
//   V(s) = max_a V(s·a)                       when MAX (player 0) is to move
//   V(s) = min_a V(s·a)                       when MIN (player 1) is to move
//
// Every node of the tree is visited: from the empty tic-tac-toe board that is all 549,946 of them.
// With a depth limit the leaves are scored by a LeafEvaluation: ZeroEvaluation, a heuristic, or
// RolloutEvaluation (the lectures' "fixed-depth minimax with Monte Carlo rollout leaves").
#pragma once

#include <fmt/format.h>

#include <limits>
#include <vector>

#include "core/errors.hpp"
#include "planning/search.hpp"

namespace rl::planning {

struct MinimaxOptions {
  int depth = -1;  // plies to look ahead; -1: to the end of the game
};

namespace detail {

// The triangular principal-variation table: row `ply` holds the best line found from ply on.
class PvTable {
 public:
  explicit PvTable(int max_ply)
      : size_(max_ply + 1),
        moves_(static_cast<std::size_t>(size_) * static_cast<std::size_t>(size_)),
        length_(static_cast<std::size_t>(size_)) {}
  void clear(int ply) { length(ply) = ply; }
  // A new best move at `ply`: its line becomes `a` followed by the line found from ply + 1.
  void update(int ply, Action a) {
    at(ply, ply) = a;
    const int end = ply + 1 < size_ ? length(ply + 1) : ply + 1;
    for (int k = ply + 1; k < end; ++k) at(ply, k) = at(ply + 1, k);
    length(ply) = end;
  }
  std::vector<Action> line() const { return {moves_.begin(), moves_.begin() + length_[0]}; }

 private:
  Action& at(int row, int col) { return moves_[static_cast<std::size_t>(row * size_ + col)]; }
  int& length(int ply) { return length_[static_cast<std::size_t>(ply)]; }

  int size_;
  std::vector<Action> moves_;
  std::vector<int> length_;
};

inline int search_depth(int depth, const char* option) {
  if (depth != -1 && depth < 1) {
    throw InvalidOption(
        fmt::format("{} = {}: allowed -1 (to the end of the game) or >= 1", option, depth));
  }
  return depth;
}

template <Game G, class Eval>
class MinimaxSearch {
 public:
  using State = typename G::State;
  MinimaxSearch(const G& game, Eval& eval)
      : game_(game),
        eval_(eval),
        pv_(game.max_game_length() + 1),
        buffers_(static_cast<std::size_t>(game.max_game_length() + 1)) {}

  // V(s) for MAX (player 0); `depth` plies are left before the leaves.
  double value(const State& s, int depth, int ply) {
    ++stats.nodes;
    pv_.clear(ply);
    if (game_.is_terminal(s)) return game_.returns(s, 0);
    if (depth == 0) {
      ++stats.leaves;
      return eval_(s, 0);
    }
    std::vector<Action>& moves = buffers_[static_cast<std::size_t>(ply)];
    game_.legal_actions(s, moves);
    const bool max_to_move = game_.current_player(s) == 0;
    double best = max_to_move ? -std::numeric_limits<double>::infinity()
                              : std::numeric_limits<double>::infinity();
    for (Action a : moves) {
      const State child = game_.apply(s, a);
      // Finished games are scored right here instead of in a call of their own: about half the
      // nodes of a game tree are such leaves, and the walk gets a third faster.
      const double v =
          game_.is_terminal(child) ? end_of_game(child, ply + 1) : value(child, depth - 1, ply + 1);
      if (ply == 0) root_values.push_back({a, v});
      if (max_to_move ? v > best : v < best) {  // the first best move is kept on ties
        best = v;
        pv_.update(ply, a);
      }
    }
    return best;
  }

  // A terminal node: counted and scored for MAX, with an empty line from it.
  double end_of_game(const State& s, int ply) {
    ++stats.nodes;
    pv_.clear(ply);
    return game_.returns(s, 0);
  }

  SearchStats stats;
  std::vector<ActionValue> root_values;  // for MAX
  const PvTable& pv() const { return pv_; }

 private:
  const G& game_;
  Eval& eval_;
  PvTable pv_;
  std::vector<std::vector<Action>> buffers_;  // legal actions, one vector per ply
};

}  // namespace detail

template <Game G, class Eval = ZeroEvaluation>
requires LeafEvaluation<Eval, G> SearchResult minimax(const G& game, const typename G::State& root,
                                                      MinimaxOptions options = {}, Eval eval = {}) {
  const int depth = detail::search_depth(options.depth, "MinimaxOptions.depth");
  // Beyond the longest game the depth limit never bites.
  const int plies = depth < 0 ? game.max_game_length() + 1 : depth;
  detail::MinimaxSearch<G, Eval> search(game, eval);
  const double v_max = search.value(root, plies, 0);
  // Report values for the player to move at the root (MAX's values negated when MIN moves).
  const double sign = game.current_player(root) == 0 ? 1.0 : -1.0;
  SearchResult result;
  result.value = sign * v_max;
  result.principal_variation = search.pv().line();
  if (!result.principal_variation.empty()) result.best_action = result.principal_variation[0];
  for (ActionValue av : search.root_values)
    result.root_values.push_back({av.action, sign * av.value});
  result.exact = search.stats.leaves == 0;
  result.stats = search.stats;
  result.stats.depth = plies;
  return result;
}

}  // namespace rl::planning
