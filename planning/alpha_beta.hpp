// Alpha-beta pruning (Knuth & Moore 1975), in the lectures' form with an explicit window (α, β):
//   α = the value MAX is already assured of, β = the value MIN is already assured of.
// A MAX node raises α, a MIN node lowers β, and as soon as α ≥ β the remaining moves cannot
// change the result and are skipped (a cut-off). The value is the minimax value whenever it lies
// inside (α, β); otherwise it is a bound ("fail-soft").
//
// Three classic additions, each an option:
//   - a transposition table (Zobrist keys): a position reached again is looked up, not searched;
//   - move ordering: the table's best move first, then by the game's own hint (tic-tac-toe and
//     Connect Four: central squares first), then moves that caused cut-offs before (the history
//     heuristic, Schaeffer 1989);
//     the better the order, the more is cut off (best case ~ b^(d/2) nodes instead of b^d);
//   - iterative deepening: search to depth 1, 2, 3, ..., each iteration filling the table that
//     orders the next one, stopping early once a search is exact (the game is solved).
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/errors.hpp"
#include "planning/minimax.hpp"
#include "planning/search.hpp"
#include "planning/transposition_table.hpp"

namespace rl::planning {

struct AlphaBetaOptions {
  int depth = -1;  // plies to look ahead; -1: to the end of the game
  bool transposition_table = true;
  int tt_log2_size = 18;  // 2^k entries of 24 bytes (18: 6 MB); allowed 1 .. 30
  bool move_ordering = true;
  bool iterative_deepening = false;
};

template <Game G, class Eval = ZeroEvaluation>
requires LeafEvaluation<Eval, G>
class AlphaBeta {
 public:
  using State = typename G::State;

  // Validates the options (InvalidOption names the one at fault).
  AlphaBeta(const G& game, AlphaBetaOptions options = {}, Eval eval = {})
      : game_(game), options_(options), eval_(std::move(eval)), pv_(game.max_game_length() + 1) {
    detail::search_depth(options.depth, "AlphaBetaOptions.depth");
    if (options.transposition_table) {
      tt_ = std::make_unique<TranspositionTable>(options.tt_log2_size);
    }
    const auto plies = static_cast<std::size_t>(game.max_game_length() + 1);
    buffers_.resize(plies);
    history_.assign(static_cast<std::size_t>(kNumPlayers * game.num_distinct_actions()), 0);
  }

  // Searches `root`; with iterative deepening, calls on_iteration after each completed depth.
  // The table and the history are kept between calls (clear() forgets them).
  SearchResult search(const State& root,
                      const std::function<void(const SearchResult&)>& on_iteration = {}) {
    if (!options_.iterative_deepening) {
      return search_to(root, options_.depth < 0 ? kToTheEnd : options_.depth);
    }
    const int last = options_.depth < 0 ? game_.max_game_length() : options_.depth;
    SearchResult result;
    SearchStats total;
    for (int d = 1; d <= last; ++d) {
      result = search_to(root, d);
      total.nodes += result.stats.nodes;
      total.leaves += result.stats.leaves;
      total.cutoffs += result.stats.cutoffs;
      total.tt_hits += result.stats.tt_hits;
      if (on_iteration) on_iteration(result);
      if (result.exact) break;
    }
    total.depth = result.stats.depth;
    result.stats = total;
    return result;
  }

  void clear() {
    if (tt_) tt_->clear();
    std::fill(history_.begin(), history_.end(), 0);
  }
  const AlphaBetaOptions& options() const { return options_; }
  const TranspositionTable* table() const { return tt_.get(); }

 private:
  // "No depth limit": never decremented, and stored for results that no evaluation touched, so
  // that a proven value is reused at any depth.
  static constexpr int kToTheEnd = std::numeric_limits<int>::max();
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  SearchResult search_to(const State& root, int depth) {
    stats_ = {};
    taint_ = 0;
    const double v_max = value(root, depth, -kInf, kInf, 0);
    const double sign = game_.current_player(root) == 0 ? 1.0 : -1.0;
    SearchResult result;
    result.value = sign * v_max;
    result.principal_variation = principal_variation(root);
    if (!result.principal_variation.empty()) result.best_action = result.principal_variation[0];
    result.exact = taint_ == 0;
    result.stats = stats_;
    result.stats.depth = depth == kToTheEnd ? game_.max_game_length() : depth;
    return result;
  }

  // αβ(s): V(s) for MAX if α < V(s) < β; else a bound: ≤ α (fail low) or ≥ β (fail high).
  double value(const State& s, int depth, double alpha, double beta, int ply) {
    ++stats_.nodes;
    pv_.clear(ply);
    if (game_.is_terminal(s)) return game_.returns(s, 0);
    if (depth == 0) {
      ++stats_.leaves;
      ++taint_;
      return eval_(s, 0);
    }
    const double alpha0 = alpha;
    const double beta0 = beta;
    const long long taint0 = taint_;
    const std::uint64_t key = game_.hash(s);
    Action tt_move = -1;
    if (tt_) {
      if (const TTEntry* e = tt_->probe(key)) {
        tt_move = e->best;
        // A stored result ends the search here when it is deep enough and settles the window
        // (never at the root, which must report its best move).
        const bool settles = e->bound == Bound::Exact ||
                             (e->bound == Bound::Lower && e->value >= beta) ||
                             (e->bound == Bound::Upper && e->value <= alpha);
        if (ply > 0 && e->depth >= depth && settles) {
          ++stats_.tt_hits;
          if (e->depth != kToTheEnd) ++taint_;
          return e->value;
        }
      }
    }
    std::vector<Action>& moves = buffers_[static_cast<std::size_t>(ply)];
    game_.legal_actions(s, moves);
    const int player = game_.current_player(s);
    if (options_.move_ordering) order_moves(s, moves, tt_move, player);
    const int next_depth = depth == kToTheEnd ? kToTheEnd : depth - 1;
    double best = player == 0 ? -kInf : kInf;
    Action best_move = -1;
    for (Action a : moves) {
      const double v = value(game_.apply(s, a), next_depth, alpha, beta, ply + 1);
      if (player == 0) {  // MAX raises α
        if (v > best) {
          best = v;
          best_move = a;
          pv_.update(ply, a);
        }
        alpha = std::max(alpha, best);
      } else {  // MIN lowers β
        if (v < best) {
          best = v;
          best_move = a;
          pv_.update(ply, a);
        }
        beta = std::min(beta, best);
      }
      if (alpha >= beta) {  // the opponent already has something better: prune the rest
        ++stats_.cutoffs;
        const int remaining = depth == kToTheEnd ? game_.max_game_length() - ply : depth;
        history_[history_index(player, a)] += static_cast<long long>(remaining) * remaining;
        break;
      }
    }
    if (tt_) {
      const Bound bound = best <= alpha0  ? Bound::Upper
                          : best >= beta0 ? Bound::Lower
                                          : Bound::Exact;
      tt_->store(key, best, taint_ == taint0 ? kToTheEnd : depth, best_move, bound);
    }
    return best;
  }

  // Table move first, then by the game's hint, then by history score; otherwise as listed.
  void order_moves(const State& s, std::vector<Action>& moves, Action tt_move, int player) const {
    auto better = [&](Action a, Action b) {
      if ((a == tt_move) != (b == tt_move)) return a == tt_move;
      if constexpr (HasMovePriority<G>) {
        const int pa = game_.move_priority(s, a);
        const int pb = game_.move_priority(s, b);
        if (pa != pb) return pa > pb;
      }
      return history_[history_index(player, a)] > history_[history_index(player, b)];
    };
    // Insertion sort: stable, allocation-free, and the lists are short.
    for (std::size_t i = 1; i < moves.size(); ++i) {
      const Action a = moves[i];
      std::size_t j = i;
      for (; j > 0 && better(a, moves[j - 1]); --j) moves[j] = moves[j - 1];
      moves[j] = a;
    }
  }

  std::size_t history_index(int player, Action a) const {
    return static_cast<std::size_t>(player * game_.num_distinct_actions() + a);
  }

  // The line found by the search, continued with the table's best moves where it was cut short.
  std::vector<Action> principal_variation(const State& root) const {
    std::vector<Action> line = pv_.line();
    State s = root;
    for (Action a : line) s = game_.apply(s, a);
    std::vector<Action> legal;
    while (tt_ && !game_.is_terminal(s) &&
           static_cast<int>(line.size()) < game_.max_game_length()) {
      const TTEntry* e = tt_->probe(game_.hash(s));
      if (!e || e->best < 0) break;
      game_.legal_actions(s, legal);
      if (std::find(legal.begin(), legal.end(), e->best) == legal.end()) break;
      line.push_back(e->best);
      s = game_.apply(s, e->best);
    }
    return line;
  }

  const G& game_;
  AlphaBetaOptions options_;
  Eval eval_;
  std::unique_ptr<TranspositionTable> tt_;
  detail::PvTable pv_;
  std::vector<std::vector<Action>> buffers_;
  std::vector<long long> history_;  // per (player, action): Σ depth² of the cut-offs it caused
  SearchStats stats_;
  long long taint_ = 0;  // evaluations and non-proven table values used so far
};

// One search with a fresh table.
template <Game G, class Eval = ZeroEvaluation>
requires LeafEvaluation<Eval, G> SearchResult alpha_beta(const G& game,
                                                         const typename G::State& root,
                                                         AlphaBetaOptions options = {},
                                                         Eval eval = {}) {
  AlphaBeta<G, Eval> search(game, options, std::move(eval));
  return search.search(root);
}

// The exact value of every legal move at `state`, for the player to move there (alpha-beta only
// bounds the moves it refutes, so each move gets a full-window search of its own).
template <Game G, class Eval = ZeroEvaluation>
requires LeafEvaluation<Eval, G> std::vector<ActionValue> move_values(
    const G& game, const typename G::State& state, AlphaBetaOptions options = {}, Eval eval = {}) {
  AlphaBeta<G, Eval> search(game, options, std::move(eval));
  const int player = game.current_player(state);
  std::vector<ActionValue> values;
  for (Action a : legal_actions(game, state)) {
    const typename G::State child = game.apply(state, a);
    double v = 0.0;
    if (game.is_terminal(child)) {
      v = game.returns(child, player);
    } else {
      const double w = search.search(child).value;
      v = game.current_player(child) == player ? w : -w;
    }
    values.push_back({a, v});
  }
  return values;
}

}  // namespace rl::planning
