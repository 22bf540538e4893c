// Minimax, negamax and alpha-beta against an independent brute force and against each other.
#include "planning/minimax.hpp"

#include <gtest/gtest.h>

#include <array>
#include <map>

#include "core/errors.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/negamax.hpp"
#include "planning/perft.hpp"
#include "planning/tic_tac_toe.hpp"

namespace rl::planning {
namespace {

// The test's own solver: plain recursion on nine ints, value for X.
int naive_value(std::array<int, 9>& cell, int to_move) {
  static const int lines[8][3] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 3, 6},
                                  {1, 4, 7}, {2, 5, 8}, {0, 4, 8}, {2, 4, 6}};
  for (const auto& l : lines) {
    const int v = cell[static_cast<std::size_t>(l[0])];
    if (v != 0 && v == cell[static_cast<std::size_t>(l[1])] &&
        v == cell[static_cast<std::size_t>(l[2])]) {
      return v == 1 ? 1 : -1;
    }
  }
  int best = to_move == 1 ? -2 : 2;
  bool any = false;
  for (std::size_t i = 0; i < 9; ++i) {
    if (cell[i] != 0) continue;
    any = true;
    cell[i] = to_move;
    const int v = naive_value(cell, 3 - to_move);
    cell[i] = 0;
    best = to_move == 1 ? std::max(best, v) : std::min(best, v);
  }
  return any ? best : 0;
}

std::vector<TicTacToe::State> all_positions(const TicTacToe& game) {
  std::vector<TicTacToe::State> out;
  std::map<int, bool> seen;
  std::vector<TicTacToe::State> stack = {game.initial_state()};
  while (!stack.empty()) {
    const TicTacToe::State s = stack.back();
    stack.pop_back();
    if (seen[game.encode(s)]) continue;
    seen[game.encode(s)] = true;
    out.push_back(s);
    for (Action a : legal_actions(game, s)) stack.push_back(game.apply(s, a));
  }
  return out;
}

TEST(Minimax, TicTacToeIsADrawAndTheWalkVisitsEveryNode) {
  const TicTacToe game;
  const SearchResult r = minimax(game, game.initial_state());
  EXPECT_EQ(r.value, 0.0);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.stats.nodes, perft(game, game.initial_state()).total_nodes());
  EXPECT_EQ(r.stats.nodes, 549946);
  // Every first move draws with best play.
  ASSERT_EQ(r.root_values.size(), 9u);
  for (const ActionValue& av : r.root_values) EXPECT_EQ(av.value, 0.0) << "move " << av.action;
  // The principal variation is a whole game that ends in a draw.
  ASSERT_EQ(r.principal_variation.size(), 9u);
  const auto end = play_sequence(game, r.principal_variation);
  EXPECT_TRUE(game.is_terminal(end));
  EXPECT_EQ(game.returns(end, 0), 0.0);
}

TEST(Minimax, AllAlgorithmsAgreeWithBruteForceOnEveryPosition) {
  const TicTacToe game;
  AlphaBeta<TicTacToe> plain(game, {.transposition_table = false, .move_ordering = false});
  AlphaBeta<TicTacToe> full(game, {});
  AlphaBeta<TicTacToe> deepening(game, {.iterative_deepening = true});
  long long minimax_nodes = 0;
  long long alpha_beta_nodes = 0;
  int positions = 0;
  for (const TicTacToe::State& s : all_positions(game)) {
    std::array<int, 9> cells = game.cells(s);
    const int to_move = game.current_player(s);
    const int v_x = naive_value(cells, to_move == 0 ? 1 : 2);
    const double expected = to_move == 0 ? v_x : -v_x;  // for the player to move
    const SearchResult m = minimax(game, s);
    const SearchResult n = negamax(game, s);
    const SearchResult ab = plain.search(s);
    ASSERT_EQ(m.value, expected) << game.to_string(s);
    ASSERT_EQ(n.value, expected) << game.to_string(s);
    ASSERT_EQ(ab.value, expected) << game.to_string(s);
    ASSERT_EQ(full.search(s).value, expected) << game.to_string(s);
    ASSERT_EQ(deepening.search(s).value, expected) << game.to_string(s);
    EXPECT_EQ(n.stats.nodes, m.stats.nodes);
    EXPECT_LE(ab.stats.nodes, m.stats.nodes);
    minimax_nodes += m.stats.nodes;
    alpha_beta_nodes += ab.stats.nodes;
    ++positions;
  }
  EXPECT_EQ(positions, 5478);
  EXPECT_LT(alpha_beta_nodes, minimax_nodes / 4);
}

TEST(AlphaBeta, PrunesTheEmptyBoardAndTheTableAndOrderingPruneMore) {
  const TicTacToe game;
  const SearchResult m = minimax(game, game.initial_state());
  const SearchResult ab = alpha_beta(game, game.initial_state(),
                                     {.transposition_table = false, .move_ordering = false});
  const SearchResult tt = alpha_beta(game, game.initial_state(), {.move_ordering = false});
  const SearchResult best = alpha_beta(game, game.initial_state(), {});
  EXPECT_EQ(ab.value, 0.0);
  EXPECT_EQ(tt.value, 0.0);
  EXPECT_EQ(best.value, 0.0);
  EXPECT_TRUE(best.exact);
  EXPECT_GT(ab.stats.cutoffs, 0);
  EXPECT_LT(ab.stats.nodes, m.stats.nodes);
  EXPECT_LT(tt.stats.nodes, ab.stats.nodes);
  EXPECT_GT(tt.stats.tt_hits, 0);
  EXPECT_LE(best.stats.nodes, tt.stats.nodes);
  EXPECT_EQ(ab.stats.tt_hits, 0);
  // The principal variation is a drawn game.
  const auto end = play_sequence(game, best.principal_variation);
  EXPECT_TRUE(game.is_terminal(end));
  EXPECT_EQ(game.returns(end, 0), 0.0);
}

TEST(AlphaBeta, FindsTheForcedWinsAndLosses) {
  const TicTacToe game;
  // X: 0, 4; O: 1. X to move threatens 8; any move wins or keeps a forced win.
  const auto s = play_sequence(game, {0, 1, 4});  // O to move, X threatens 0-4-8
  const SearchResult r = alpha_beta(game, s);
  EXPECT_EQ(r.value, -1.0);                          // O is lost: blocking 8 leaves another threat
  const auto t = play_sequence(game, {0, 1, 4, 8});  // O blocked; X to move
  const SearchResult w = alpha_beta(game, t);
  EXPECT_EQ(w.value, 1.0);
  const std::vector<ActionValue> values = move_values(game, t);
  const std::vector<ActionValue> exact = minimax(game, t).root_values;
  ASSERT_EQ(values.size(), exact.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(values[i].action, exact[i].action);
    EXPECT_EQ(values[i].value, exact[i].value) << "move " << values[i].action;
  }
}

TEST(DepthLimited, MinimaxAndAlphaBetaAgreeAtEveryDepth) {
  const TicTacToe game;
  // A heuristic leaf value that is not ±1/0, so pruning errors would show: (cells of X − O) / 10.
  auto eval = [&game](const TicTacToe::State& s, int player) {
    const double v =
        (std::popcount(unsigned{s.x} & 0x155u) - std::popcount(unsigned{s.o} & 0x155u)) / 10.0;
    return player == 0 ? v : -v;
  };
  for (int depth = 1; depth <= 4; ++depth) {
    for (const std::vector<Action>& moves :
         {std::vector<Action>{}, {4}, {0, 4}, {1, 3, 5}, {0, 8, 2, 6}}) {
      const auto s = play_sequence(game, moves);
      const SearchResult m = minimax(game, s, {.depth = depth}, eval);
      const SearchResult n = negamax(game, s, {.depth = depth}, eval);
      const SearchResult ab = alpha_beta(game, s, {.depth = depth, .tt_log2_size = 12}, eval);
      const SearchResult id = alpha_beta(
          game, s, {.depth = depth, .tt_log2_size = 12, .iterative_deepening = true}, eval);
      EXPECT_DOUBLE_EQ(n.value, m.value);
      EXPECT_DOUBLE_EQ(ab.value, m.value) << "depth " << depth;
      EXPECT_DOUBLE_EQ(id.value, m.value) << "depth " << depth;
      EXPECT_EQ(m.stats.depth, depth);
      if (m.stats.leaves > 0) {
        EXPECT_FALSE(m.exact);
      }
    }
  }
}

TEST(DepthLimited, RolloutLeavesAreDeterministicUnderASeed) {
  const TicTacToe game;
  auto run = [&](std::uint64_t seed) {
    Rng rng(seed);
    return minimax(game, game.initial_state(), {.depth = 2},
                   RolloutEvaluation<TicTacToe>(game, 8, rng));
  };
  const SearchResult a = run(3);
  const SearchResult b = run(3);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.best_action, b.best_action);
  EXPECT_EQ(a.stats.leaves, 72);  // every position two plies deep
  // 8 rollouts of ±1/0 each: leaf values are multiples of 1/8.
  EXPECT_DOUBLE_EQ(a.value * 8, std::round(a.value * 8));
}

TEST(Search, RejectsBadOptions) {
  const TicTacToe game;
  EXPECT_THROW(static_cast<void>(minimax(game, game.initial_state(), {.depth = 0})), InvalidOption);
  EXPECT_THROW(static_cast<void>(negamax(game, game.initial_state(), {.depth = -2})),
               InvalidOption);
  EXPECT_THROW(AlphaBeta<TicTacToe>(game, {.tt_log2_size = 0}), InvalidOption);
  EXPECT_THROW(AlphaBeta<TicTacToe>(game, {.tt_log2_size = 31}), InvalidOption);
}

TEST(Search, TerminalRootHasNoMove) {
  const TicTacToe game;
  const auto won = play_sequence(game, {0, 3, 1, 4, 2});
  const SearchResult r = alpha_beta(game, won);
  EXPECT_EQ(r.best_action, -1);
  EXPECT_EQ(r.value, -1.0);  // O to move, X has won
  EXPECT_EQ(minimax(game, won).value, -1.0);
}

}  // namespace
}  // namespace rl::planning
