// Connect Four rules against a naive grid implementation, perft counts, and small boards solved.
#include "planning/connect_four.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <unordered_map>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/minimax.hpp"
#include "planning/perft.hpp"

namespace rl::planning {
namespace {

// The naive version: a rows × cols grid of ints and a scan of every cell in four directions.
struct NaiveC4 {
  int rows;
  int cols;
  std::vector<int> grid;  // row 0 at the bottom; 0 empty, 1 X, 2 O
  int moves = 0;
  int winner = 0;
  NaiveC4(int r, int c) : rows(r), cols(c), grid(static_cast<std::size_t>(r * c), 0) {}
  int& at(int r, int c) { return grid[static_cast<std::size_t>(r * cols + c)]; }
  bool four_of(int player) {
    const int dirs[4][2] = {{0, 1}, {1, 0}, {1, 1}, {1, -1}};
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        for (const auto& d : dirs) {
          int k = 0;
          while (k < 4) {
            const int rr = r + k * d[0];
            const int cc = c + k * d[1];
            if (rr < 0 || rr >= rows || cc < 0 || cc >= cols || at(rr, cc) != player) break;
            ++k;
          }
          if (k == 4) return true;
        }
      }
    }
    return false;
  }
  bool terminal() const { return winner != 0 || moves == rows * cols; }
  std::vector<int> legal() {
    std::vector<int> out;
    if (terminal()) return out;
    for (int c = 0; c < cols; ++c) {
      if (at(rows - 1, c) == 0) out.push_back(c);
    }
    return out;
  }
  void play(int c) {
    int r = 0;
    while (at(r, c) != 0) ++r;
    const int player = moves % 2 + 1;
    at(r, c) = player;
    ++moves;
    if (four_of(player)) winner = player;
  }
};

const std::vector<std::pair<int, int>> kSizes = {{4, 4},  {4, 5},  {5, 4},  {6, 7}, {7, 6},
                                                 {4, 12}, {12, 4}, {15, 4}, {6, 9}};

TEST(ConnectFour, RandomGamesAgreeWithTheNaiveGridOnEveryBoardSize) {
  Rng rng(7);
  for (const auto& [rows, cols] : kSizes) {
    const ConnectFour game({.rows = rows, .cols = cols});
    for (int g = 0; g < 300; ++g) {
      NaiveC4 naive(rows, cols);
      auto s = game.initial_state();
      while (true) {
        const std::vector<int> expected = naive.legal();
        const std::vector<Action> legal = legal_actions(game, s);
        ASSERT_EQ(legal, expected) << rows << "x" << cols;
        ASSERT_EQ(game.is_terminal(s), naive.terminal());
        if (naive.terminal()) break;
        const int c =
            expected[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(expected.size())))];
        naive.play(c);
        s = game.apply(s, c);
        ASSERT_EQ(s.winner + 1, naive.winner) << rows << "x" << cols << "\n" << game.to_string(s);
      }
      const double r0 = naive.winner == 1 ? 1.0 : naive.winner == 2 ? -1.0 : 0.0;
      EXPECT_EQ(game.returns(s, 0), r0);
      EXPECT_EQ(game.returns(s, 1), -r0);
    }
  }
}

TEST(ConnectFour, EveryLineInEveryDirectionAtEveryEdgeIsAWin) {
  for (const auto& [rows, cols] : kSizes) {
    const ConnectFour game({.rows = rows, .cols = cols});
    const int h = rows + 1;
    auto bit = [h](int r, int c) { return std::uint64_t{1} << (c * h + r); };
    const int dirs[4][2] = {{0, 1}, {1, 0}, {1, 1}, {1, -1}};
    int lines = 0;
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        for (const auto& d : dirs) {
          const int r3 = r + 3 * d[0];
          const int c3 = c + 3 * d[1];
          if (r3 < 0 || r3 >= rows || c3 < 0 || c3 >= cols) continue;
          std::uint64_t line = 0;
          for (int k = 0; k < 4; ++k) line |= bit(r + k * d[0], c + k * d[1]);
          EXPECT_TRUE(game.has_four(line)) << rows << "x" << cols << " at " << r << "," << c;
          // Any three of the four are not a win.
          for (int k = 0; k < 4; ++k) {
            EXPECT_FALSE(game.has_four(line & ~bit(r + k * d[0], c + k * d[1])));
          }
          ++lines;
        }
      }
    }
    // Lines of four on a rows × cols board: horizontal, vertical and the two diagonals.
    const int expected = rows * (cols - 3) + (rows - 3) * cols + 2 * (rows - 3) * (cols - 3);
    EXPECT_EQ(lines, expected);
  }
}

TEST(ConnectFour, NoWinWrapsAroundTheBoardEdges) {
  // Random stone sets compared with the naive scan: wrapped "lines" (top of one column and bottom
  // of the next, or the last column and the first) must not count.
  Rng rng(3);
  for (const auto& [rows, cols] : kSizes) {
    const ConnectFour game({.rows = rows, .cols = cols});
    for (int t = 0; t < 2000; ++t) {
      NaiveC4 naive(rows, cols);
      std::uint64_t stones = 0;
      for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
          if (uniform01(rng) < 0.35) {
            naive.at(r, c) = 1;
            stones |= std::uint64_t{1} << (c * (rows + 1) + r);
          }
        }
      }
      ASSERT_EQ(game.has_four(stones), naive.four_of(1)) << rows << "x" << cols;
    }
  }
}

TEST(ConnectFour, PerftOfTheStandardBoard) {
  const ConnectFour game;
  const PerftCounts p = perft(game, game.initial_state(), 7);
  // 7^d until a column can fill up: after 6 moves in one column the 7th has only 6 choices.
  const std::vector<long long> expected = {1, 7, 49, 343, 2401, 16807, 117649, 823536};
  EXPECT_EQ(p.nodes, expected);
}

TEST(ConnectFour, PerftAgreesWithTheNaiveGridOnSmallBoards) {
  // Nodes and finished games per ply: full columns and wins occur within these depths.
  for (const auto& [rows, cols, depth] : {std::tuple{4, 4, 8}, {5, 4, 8}, {4, 5, 7}}) {
    const ConnectFour game({.rows = rows, .cols = cols});
    const PerftCounts p = perft(game, game.initial_state(), depth);
    std::vector<long long> nodes(static_cast<std::size_t>(depth + 1), 0);
    std::vector<long long> games(static_cast<std::size_t>(depth + 1), 0);
    std::function<void(const NaiveC4&, int)> walk = [&, depth = depth](const NaiveC4& b, int d) {
      ++nodes[static_cast<std::size_t>(d)];
      if (b.terminal()) {
        ++games[static_cast<std::size_t>(d)];
        return;
      }
      if (d == depth) return;
      for (int c : NaiveC4(b).legal()) {
        NaiveC4 next = b;
        next.play(c);
        walk(next, d + 1);
      }
    };
    walk(NaiveC4(rows, cols), 0);
    EXPECT_EQ(p.nodes, nodes) << rows << "x" << cols;
    EXPECT_EQ(p.games, games) << rows << "x" << cols;
    EXPECT_GT(games[7], 0);  // the first wins, at ply 7
  }
}

TEST(ConnectFour, RejectsBadSizesAndMoves) {
  EXPECT_THROW(ConnectFour({.rows = 3, .cols = 7}), InvalidOption);
  EXPECT_THROW(ConnectFour({.rows = 6, .cols = 3}), InvalidOption);
  EXPECT_THROW(ConnectFour({.rows = 7, .cols = 9}), InvalidOption);  // 8 · 9 = 72 bits
  EXPECT_NO_THROW(ConnectFour({.rows = 15, .cols = 4}));             // 16 · 4 = 64 bits
  const ConnectFour game({.rows = 4, .cols = 4});
  const auto full = play_sequence(game, {0, 0, 0, 0});
  EXPECT_THROW(static_cast<void>(game.apply(full, 0)), IllegalMove);
  EXPECT_THROW(static_cast<void>(game.apply(full, 4)), IllegalMove);
  EXPECT_THROW(static_cast<void>(game.apply(full, -1)), IllegalMove);
  const auto won = play_sequence(game, {0, 1, 0, 1, 0, 1, 0});  // X: four in column 0
  EXPECT_TRUE(game.is_terminal(won));
  EXPECT_EQ(won.winner, 0);
  EXPECT_THROW(static_cast<void>(game.apply(won, 2)), IllegalMove);
}

// The test's own solver: memoised negamax on the naive grid, value for the player to move.
int naive_solve(NaiveC4& b, std::unordered_map<std::uint64_t, int>& memo) {
  if (b.winner != 0) return -1;  // the previous player just won
  if (b.moves == b.rows * b.cols) return 0;
  std::uint64_t key = 0;  // the grid in base 3
  for (int v : b.grid) key = 3 * key + static_cast<std::uint64_t>(v);
  auto it = memo.find(key);
  if (it != memo.end()) return it->second;
  int best = -2;
  for (int c : b.legal()) {
    NaiveC4 next = b;
    next.play(c);
    best = std::max(best, -naive_solve(next, memo));
  }
  memo[key] = best;
  return best;
}

TEST(ConnectFour, FourByFourSolvedTheSameByBruteForceAndAlphaBeta) {
  const ConnectFour game({.rows = 4, .cols = 4});
  NaiveC4 start(4, 4);
  std::unordered_map<std::uint64_t, int> memo;
  const int naive = naive_solve(start, memo);
  const SearchResult ab = alpha_beta(game, game.initial_state(), {.tt_log2_size = 16});
  const SearchResult id =
      alpha_beta(game, game.initial_state(), {.tt_log2_size = 16, .iterative_deepening = true});
  EXPECT_EQ(ab.value, naive);
  EXPECT_EQ(id.value, naive);
  EXPECT_TRUE(ab.exact);
  EXPECT_EQ(naive, 0);  // 4×4 Connect Four is a draw
}

TEST(ConnectFour, SmallBoardsMinimaxAndAlphaBetaAgreeOnRandomPositions) {
  Rng rng(17);
  for (const auto& [rows, cols, stones] : {std::tuple{4, 4, 7}, {5, 4, 11}, {4, 5, 11}}) {
    const ConnectFour game({.rows = rows, .cols = cols});
    AlphaBeta<ConnectFour> plain(game, {.transposition_table = false, .move_ordering = false});
    AlphaBeta<ConnectFour> best(game, {.tt_log2_size = 16});
    for (int t = 0; t < 12; ++t) {
      auto s = game.initial_state();
      for (int k = 0; k < stones && !game.is_terminal(s); ++k) {
        const std::vector<Action> legal = legal_actions(game, s);
        s = game.apply(
            s, legal[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(legal.size())))]);
      }
      const SearchResult m = minimax(game, s);
      const SearchResult a = plain.search(s);
      EXPECT_EQ(a.value, m.value) << game.to_string(s);
      EXPECT_EQ(best.search(s).value, m.value) << game.to_string(s);
      EXPECT_LE(a.stats.nodes, m.stats.nodes);
    }
  }
}

TEST(ConnectFour, RendersWithColumnNumbersAndHighlight) {
  const ConnectFour game({.rows = 4, .cols = 4});
  const auto s = play_sequence(game, {1, 2});
  EXPECT_EQ(game.to_string(s), ". . . .\n. . . .\n. . . .\n. X O .\n");
  const std::string r =
      game.render(s, {.unicode = false, .color = false, .show_moves = true, .highlight = 2});
  EXPECT_EQ(r,
            "  0  1  2  3 \n"
            "| .  .  .  . |\n"
            "| .  .  .  . |\n"
            "| .  .  .  . |\n"
            "| .  X [O] . |\n"
            "+------------+\n");
  // On the standard board, X with two central stones against O's corner stone is better off.
  const ConnectFour standard;
  const auto t = play_sequence(standard, {3, 6, 2});
  EXPECT_GT(standard.heuristic(t, 0), 0.0);
  EXPECT_EQ(standard.heuristic(t, 1), -standard.heuristic(t, 0));
}

}  // namespace
}  // namespace rl::planning
