// lesson-minimax's numbers against published counts and the test's own brute force.
#include "lessons/lesson_minimax.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <gtest/gtest.h>

namespace {

using rl::lessons::GameTreeSize;

TEST(GameTreeSize, TicTacToeMatchesThePublishedCounts) {
  const GameTreeSize t = rl::lessons::tic_tac_toe_tree_size();
  ASSERT_EQ(t.max_ply, 9);
  ASSERT_EQ(t.plies.size(), 10U);
  EXPECT_TRUE(t.complete);
  // The whole tree: 549,946 nodes with the empty board, 549,945 below it.
  EXPECT_EQ(t.total_nodes, 549'946);
  EXPECT_EQ(t.total_nodes - t.plies[0].nodes, 549'945);
  // 255,168 complete games: 131,184 won by X, 77,904 by O, 46,080 drawn.
  EXPECT_EQ(t.total_games, 255'168);
  EXPECT_EQ(t.first_wins, 131'184);
  EXPECT_EQ(t.second_wins, 77'904);
  EXPECT_EQ(t.draws, 46'080);
  // 5,478 distinct positions (the empty board included).
  EXPECT_EQ(t.total_positions, 5'478);

  // Ply by ply (nodes: games stop when they are won; positions: legal boards with d marks).
  const std::vector<long long> nodes = {1, 9, 72, 504, 3024, 15120, 54720, 148176, 200448, 127872};
  const std::vector<long long> positions = {1, 9, 72, 252, 756, 1260, 1520, 1140, 390, 78};
  const std::vector<long long> x_wins = {0, 0, 0, 0, 0, 1440, 0, 47952, 0, 81792};
  const std::vector<long long> o_wins = {0, 0, 0, 0, 0, 0, 5328, 0, 72576, 0};
  for (std::size_t d = 0; d < 10; ++d) {
    SCOPED_TRACE(d);
    EXPECT_EQ(t.plies[d].ply, static_cast<int>(d));
    EXPECT_EQ(t.plies[d].nodes, nodes[d]);
    EXPECT_EQ(t.plies[d].positions, positions[d]);
    EXPECT_EQ(t.plies[d].first_wins, x_wins[d]);
    EXPECT_EQ(t.plies[d].second_wins, o_wins[d]);
    EXPECT_EQ(t.plies[d].draws, d == 9 ? 46'080 : 0);
    EXPECT_EQ(t.plies[d].games, x_wins[d] + o_wins[d] + (d == 9 ? 46'080 : 0));
  }
}

TEST(GameTreeSize, ConnectFourFirstPlies) {
  const GameTreeSize c = rl::lessons::connect_four_tree_size(7);
  ASSERT_EQ(c.plies.size(), 8U);
  EXPECT_FALSE(c.complete);
  // Distinct positions after d plies (OEIS A212693): 1, 7, 49, 238, 1120, 4263, 16422, 54859.
  const std::vector<long long> positions = {1, 7, 49, 238, 1120, 4263, 16422, 54859};
  // Paths (perft): 7^d while every column is open; at ply 7, the 7 paths that filled one column
  // with the first six moves have 6 moves left: 7^7 - 7 = 823,536.
  const std::vector<long long> nodes = {1, 7, 49, 343, 2401, 16807, 117649, 823536};
  for (std::size_t d = 0; d < 8; ++d) {
    SCOPED_TRACE(d);
    EXPECT_EQ(c.plies[d].positions, positions[d]);
    EXPECT_EQ(c.plies[d].nodes, nodes[d]);
    if (d < 7) {
      EXPECT_EQ(c.plies[d].games, 0);  // four in a row needs a seventh ply
    }
  }
  EXPECT_GT(c.plies[7].first_wins, 0);  // red can win on ply 7 (four stones in a column, ...)
  EXPECT_EQ(c.plies[7].second_wins, 0);
  EXPECT_EQ(c.plies[7].draws, 0);
}

// ---------------------------------------------------------------------------------------------
// The test's own tic-tac-toe: cells 0..8 row-major, 0 empty, 1 X, 2 O.

using Board = std::array<int, 9>;

int winner(const Board& b) {
  static constexpr int kLines[8][3] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 3, 6},
                                       {1, 4, 7}, {2, 5, 8}, {0, 4, 8}, {2, 4, 6}};
  for (const auto& l : kLines) {
    if (b[l[0]] != 0 && b[l[0]] == b[l[1]] && b[l[1]] == b[l[2]]) return b[l[0]];
  }
  return 0;
}

int marks(const Board& b) {
  int n = 0;
  for (int c : b) n += c != 0;
  return n;
}

int to_move(const Board& b) {
  return marks(b) % 2 == 0 ? 1 : 2;
}

// Plain negamax by brute force: the value of `b` for the player to move (+1, 0 or -1).
int negamax(const Board& b) {
  if (winner(b) != 0) return -1;  // the player who just moved has won
  if (marks(b) == 9) return 0;
  int best = -1;
  for (std::size_t c = 0; c < 9; ++c) {
    if (b[c] != 0) continue;
    Board next = b;
    next[c] = to_move(b);
    best = std::max(best, -negamax(next));
  }
  return best;
}

// The value of each empty cell for the player to move.
std::vector<rl::planning::ActionValue> move_values(const Board& b) {
  std::vector<rl::planning::ActionValue> values;
  for (std::size_t c = 0; c < 9; ++c) {
    if (b[c] != 0) continue;
    Board next = b;
    next[c] = to_move(b);
    values.push_back({static_cast<rl::Action>(c), static_cast<double>(-negamax(next))});
  }
  return values;
}

Board play(const std::vector<rl::Action>& moves) {
  Board b{};
  for (const rl::Action a : moves) b[static_cast<std::size_t>(a)] = to_move(b);
  return b;
}

// Nodes of the tree below `b` to `depth` plies (b included), and the non-terminal ones at the
// depth limit.
void count_tree(const Board& b, int depth, long long& nodes, long long& leaves) {
  ++nodes;
  if (winner(b) != 0 || marks(b) == 9) return;
  if (depth == 0) {
    ++leaves;
    return;
  }
  for (std::size_t c = 0; c < 9; ++c) {
    if (b[c] != 0) continue;
    Board next = b;
    next[c] = to_move(b);
    count_tree(next, depth - 1, nodes, leaves);
  }
}

// The expected result for X when both sides play uniformly at random from `b`.
double random_play_value(const Board& b) {
  const int w = winner(b);
  if (w != 0) return w == 1 ? 1.0 : -1.0;
  if (marks(b) == 9) return 0.0;
  double total = 0.0;
  for (std::size_t c = 0; c < 9; ++c) {
    if (b[c] != 0) continue;
    Board next = b;
    next[c] = to_move(b);
    total += random_play_value(next);
  }
  return total / (9 - marks(b));
}

void expect_same_values(const std::vector<rl::planning::ActionValue>& got,
                        const std::vector<rl::planning::ActionValue>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].action, want[i].action);
    EXPECT_EQ(got[i].value, want[i].value) << "move " << got[i].action;
  }
}

const rl::lessons::TicTacToeSolution& solution() {
  static const rl::lessons::TicTacToeSolution s = rl::lessons::solve_tic_tac_toe();
  return s;
}

// ---------------------------------------------------------------------------------------------
// Tic-tac-toe solved

TEST(TicTacToeSolved, EveryFirstMoveIsADraw) {
  // Tic-tac-toe is a draw under perfect play, whichever square X takes first.
  const auto& first = solution().first_moves;
  ASSERT_EQ(first.size(), 9U);
  for (const auto& av : first) EXPECT_EQ(av.value, 0.0) << "first move " << av.action;
  expect_same_values(first, move_values(Board{}));
}

TEST(TicTacToeSolved, RepliesToAWeakSecondMoveAsByBruteForce) {
  // After X 0, O 1 the brute force finds X wins with 3, 4 or 6 and draws elsewhere.
  const auto& s = solution();
  const auto want = move_values(play(s.weak_opening));
  expect_same_values(s.replies, want);
  int wins = 0;
  for (const auto& av : want) wins += av.value == 1.0;
  EXPECT_EQ(wins, 3);
}

TEST(TicTacToeSolved, MinimaxAndNegamaxVisitTheWholeTree) {
  const auto& searches = solution().searches;
  ASSERT_GE(searches.size(), 2U);
  EXPECT_EQ(searches[0].name, "minimax");
  EXPECT_EQ(searches[1].name, "negamax");
  // The published size of the tic-tac-toe tree: 549,946 nodes with the empty board.
  EXPECT_EQ(searches[0].result.stats.nodes, 549'946);
  EXPECT_EQ(searches[1].result.stats.nodes, searches[0].result.stats.nodes);
  for (const auto& s : {searches[0], searches[1]}) {
    SCOPED_TRACE(s.name);
    EXPECT_EQ(s.result.value, 0.0);
    EXPECT_TRUE(s.result.exact);
    EXPECT_EQ(s.result.stats.cutoffs, 0);
    EXPECT_EQ(s.tt_entries, 0);
  }
  expect_same_values(searches[1].result.root_values, searches[0].result.root_values);
}

TEST(TicTacToeSolved, AlphaBetaFindsTheSameValueFromFewerNodes) {
  const auto& searches = solution().searches;
  const rl::lessons::TicTacToeSettings defaults;
  ASSERT_EQ(searches.size(), 2 + defaults.alpha_beta.size());
  const long long minimax_nodes = searches[0].result.stats.nodes;
  for (std::size_t i = 2; i < searches.size(); ++i) {
    const auto& s = searches[i];
    SCOPED_TRACE(s.name);
    EXPECT_EQ(s.name, defaults.alpha_beta[i - 2].name);
    EXPECT_EQ(s.result.value, 0.0);
    EXPECT_TRUE(s.result.exact);
    EXPECT_LT(s.result.stats.nodes, minimax_nodes);
    EXPECT_GT(s.result.stats.cutoffs, 0);
    if (defaults.alpha_beta[i - 2].options.transposition_table) {
      // The table holds positions that were searched, never a finished game: at most the 5,478
      // legal positions less the 958 terminal ones (the published counts).
      EXPECT_GT(s.tt_entries, 0);
      EXPECT_LE(s.tt_entries, 5'478 - 958);
      EXPECT_GT(s.result.stats.tt_hits, 0);
    } else {
      EXPECT_EQ(s.tt_entries, 0);
      EXPECT_EQ(s.result.stats.tt_hits, 0);
    }
  }
  // The table and the ordering together cut more than plain alpha-beta.
  EXPECT_LT(searches[5].result.stats.nodes, searches[2].result.stats.nodes);
}

TEST(TicTacToeSolved, TheVariantsAreChosenByTheSettings) {
  const rl::lessons::TicTacToeSolution s = rl::lessons::solve_tic_tac_toe(
      {.alpha_beta = {{"plain", {.transposition_table = false, .move_ordering = false}}}});
  ASSERT_EQ(s.searches.size(), 3U);
  EXPECT_EQ(s.searches[2].name, "plain");
  EXPECT_EQ(s.searches[2].result.stats.nodes, solution().searches[2].result.stats.nodes);
}

// ---------------------------------------------------------------------------------------------
// The principal variation

TEST(PrincipalVariation, EveryMoveIsOptimalAndTheGameIsDrawn) {
  const std::vector<rl::Action>& line = solution().searches.back().result.principal_variation;
  ASSERT_EQ(line.size(), 9U);  // a draw fills the board
  const std::vector<rl::lessons::PvMove> boards = rl::lessons::principal_variation_boards(line);
  ASSERT_EQ(boards.size(), line.size());
  const rl::planning::TicTacToe game;
  Board b{};
  for (std::size_t k = 0; k < line.size(); ++k) {
    SCOPED_TRACE(k);
    const int value_before = negamax(b);  // for the player to move
    ASSERT_EQ(b[static_cast<std::size_t>(line[k])], 0);
    const int mover = to_move(b);
    b[static_cast<std::size_t>(line[k])] = mover;
    // An optimal move keeps the value: the opponent's value afterwards is its negation.
    EXPECT_EQ(-negamax(b), value_before);
    EXPECT_EQ(boards[k].player, mover - 1);
    EXPECT_EQ(boards[k].action, line[k]);
    EXPECT_EQ(game.cells(boards[k].after), b);
  }
  EXPECT_EQ(winner(b), 0);
  EXPECT_EQ(marks(b), 9);
}

// ---------------------------------------------------------------------------------------------
// The complexity ladder

TEST(ComplexityLadder, TheRungsMatchTheirSources) {
  const rl::lessons::ComplexityLadder ladder =
      rl::lessons::complexity_ladder(rl::lessons::tic_tac_toe_tree_size());
  ASSERT_EQ(ladder.games.size(), 4U);
  // Tic-tac-toe, counted: 5,478 positions and 255,168 games (the published counts).
  EXPECT_NEAR(ladder.games[0].state_space_log10, std::log10(5478.0), 1e-12);
  EXPECT_NEAR(ladder.games[0].game_tree_log10, std::log10(255168.0), 1e-12);
  // Connect Four: Tromp's 4,531,985,219,092 positions; Allis (1994): a game tree of 10^21.
  EXPECT_NEAR(ladder.games[1].state_space_log10, std::log10(4531985219092.0), 0.1);
  EXPECT_EQ(ladder.games[1].game_tree_log10, 21.0);
  // Chess (Allis 1994): 10^43 positions, 10^123 games.
  EXPECT_EQ(ladder.games[2].state_space_log10, 43.0);
  EXPECT_EQ(ladder.games[2].game_tree_log10, 123.0);
  // Go: at most 3^361 boards, about 250^150 games.
  EXPECT_NEAR(ladder.games[3].state_space_log10, 361 * std::log10(3.0), 0.5);
  EXPECT_NEAR(ladder.games[3].game_tree_log10, 150 * std::log10(250.0), 0.5);
  // The bars: smallest first, the games at their table values, the yardsticks in whole powers
  // of ten (a century is 3.16e9 s, the universe 13.8e9 years = 4.4e17 s old).
  ASSERT_EQ(ladder.bars.size(), 7U);
  for (std::size_t i = 1; i < ladder.bars.size(); ++i) {
    EXPECT_LT(ladder.bars[i - 1].log10, ladder.bars[i].log10);
  }
  EXPECT_EQ(ladder.bars[0].log10, ladder.games[0].game_tree_log10);
  EXPECT_EQ(ladder.bars[1].log10, std::floor(std::log10(100 * 365.25 * 86400)));
  EXPECT_EQ(ladder.bars[2].log10, std::floor(std::log10(13.8e9 * 365.25 * 86400)));
  EXPECT_EQ(ladder.bars[6].log10, ladder.games[3].game_tree_log10);
}

// ---------------------------------------------------------------------------------------------
// Depth-limited minimax with rollout leaves

TEST(DepthLimited, AtFullDepthItIsExactMinimax) {
  // X 0, O 4, X 8 leaves 6 plies: at depth 6 every leaf is the end of a game.
  const rl::lessons::DepthLimitedSearch s =
      rl::lessons::depth_limited_search({.max_depth = 6, .rollouts = 2, .seed = 5});
  ASSERT_EQ(s.depths.size(), 6U);
  const Board position = play({0, 4, 8});
  const auto exact = move_values(position);  // for O: the corners lose, the edges draw
  expect_same_values(s.exact.root_values, exact);
  const rl::lessons::DepthLimitedRow& full = s.depths.back();
  EXPECT_EQ(full.depth, 6);
  EXPECT_TRUE(full.result.exact);
  EXPECT_EQ(full.result.stats.leaves, 0);
  EXPECT_EQ(full.rollouts, 0);
  EXPECT_EQ(full.result.value, negamax(position));
  expect_same_values(full.result.root_values, exact);
  EXPECT_EQ(full.exact_value_of_choice, 0.0);  // an edge
}

TEST(DepthLimited, CountsAsTheTreeToEachDepth) {
  const rl::lessons::DepthLimitedSearch s =
      rl::lessons::depth_limited_search({.max_depth = 3, .rollouts = 3, .seed = 1});
  ASSERT_EQ(s.depths.size(), 3U);
  for (const rl::lessons::DepthLimitedRow& row : s.depths) {
    SCOPED_TRACE(row.depth);
    long long nodes = 0;
    long long leaves = 0;
    count_tree(play({0, 4, 8}), row.depth, nodes, leaves);
    EXPECT_EQ(row.result.stats.nodes, nodes);
    EXPECT_EQ(row.result.stats.leaves, leaves);
    EXPECT_EQ(row.rollouts, 3 * leaves);
    double exact_of_choice = 2.0;
    for (const auto& av : s.exact.root_values) {
      if (av.action == row.result.best_action) exact_of_choice = av.value;
    }
    EXPECT_EQ(row.exact_value_of_choice, exact_of_choice);
  }
  // The same seed, the same estimates.
  const rl::lessons::DepthLimitedSearch again =
      rl::lessons::depth_limited_search({.max_depth = 3, .rollouts = 3, .seed = 1});
  expect_same_values(again.depths.back().result.root_values, s.depths.back().result.root_values);
}

TEST(DepthLimited, OnePlyEstimatesAreRandomPlayValues) {
  // At depth 1 each move's estimate is the mean of R random games after it; its expectation is
  // the value of uniformly random play, computed here exactly. A result lies in [-1, 1], so with
  // R = 2000 the standard error is at most 1/sqrt(2000) = 0.022: a band of 0.1 is 4.5 of them.
  const rl::lessons::DepthLimitedSearch s =
      rl::lessons::depth_limited_search({.max_depth = 1, .rollouts = 2000, .seed = 7});
  ASSERT_EQ(s.depths.size(), 1U);
  const Board position = play({0, 4, 8});
  const auto& estimates = s.depths[0].result.root_values;
  ASSERT_EQ(estimates.size(), 6U);
  for (const auto& av : estimates) {
    Board next = position;
    next[static_cast<std::size_t>(av.action)] = 2;
    EXPECT_NEAR(av.value, -random_play_value(next), 0.1) << "O plays " << av.action;  // for O
  }
}

// ---------------------------------------------------------------------------------------------
// Connect Four on small boards: the test's own rules, solved by memoized brute force.

class SmallConnectFour {
 public:
  SmallConnectFour(int rows, int cols)
      : rows_(rows),
        cols_(cols),
        cells_(static_cast<std::size_t>(rows * cols), 0),
        height_(static_cast<std::size_t>(cols), 0) {}

  // The value for the player to move (+1, 0, -1), every column tried.
  int value() {
    const std::uint64_t key = code();
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
    int best = -1;
    for (int c = 0; c < cols_ && best < 1; ++c) {
      if (height_[static_cast<std::size_t>(c)] < rows_) best = std::max(best, value_of(c));
    }
    memo_[key] = best;
    return best;
  }

  // The value of dropping a stone in column c, for the player who drops it.
  int value_of(int c) {
    const int r = height_[static_cast<std::size_t>(c)]++;
    at(r, c) = player_;
    ++stones_;
    int v = 0;
    if (wins(r, c)) {
      v = 1;
    } else if (stones_ < rows_ * cols_) {
      player_ = 3 - player_;
      v = -value();
      player_ = 3 - player_;
    }
    --stones_;
    at(r, c) = 0;
    --height_[static_cast<std::size_t>(c)];
    return v;
  }

 private:
  int& at(int r, int c) { return cells_[static_cast<std::size_t>(r * cols_ + c)]; }
  int get(int r, int c) const {
    if (r < 0 || r >= rows_ || c < 0 || c >= cols_) return 0;
    return cells_[static_cast<std::size_t>(r * cols_ + c)];
  }
  bool wins(int r, int c) const {
    const int p = get(r, c);
    for (const auto& [dr, dc] : {std::pair{0, 1}, {1, 0}, {1, 1}, {1, -1}}) {
      int n = 1;
      for (int k = 1; get(r + k * dr, c + k * dc) == p; ++k) ++n;
      for (int k = 1; get(r - k * dr, c - k * dc) == p; ++k) ++n;
      if (n >= 4) return true;
    }
    return false;
  }
  std::uint64_t code() const {
    std::uint64_t k = 0;
    for (const int v : cells_) k = 3 * k + static_cast<std::uint64_t>(v);
    return k;
  }

  int rows_;
  int cols_;
  std::vector<int> cells_;  // 0 empty, 1 first player, 2 second
  std::vector<int> height_;
  int player_ = 1;
  int stones_ = 0;
  std::unordered_map<std::uint64_t, int> memo_;
};

TEST(ConnectFourSolved, SmallBoardsAreDraws) {
  const rl::lessons::ConnectFourSolution s = rl::lessons::solve_connect_four();
  ASSERT_EQ(s.boards.size(), 3U);
  // Tromp's table of solved board sizes: 4 x 4, 5 x 4 and 4 x 5 are all draws.
  for (const rl::lessons::SolvedBoard& b : s.boards) {
    SCOPED_TRACE(testing::Message() << b.rows << " x " << b.cols);
    EXPECT_EQ(b.result.value, 0.0);
    EXPECT_TRUE(b.result.exact);
    EXPECT_GT(b.result.stats.cutoffs, 0);
  }
  EXPECT_EQ(s.boards[0].rows, 4);
  EXPECT_EQ(s.boards[0].cols, 4);
  // The brute force on 4 x 4: a draw, and so is every first column.
  SmallConnectFour brute(4, 4);
  EXPECT_EQ(brute.value(), 0);
  EXPECT_EQ(s.first_moves_board, (std::pair{4, 4}));
  ASSERT_EQ(s.first_moves.size(), 4U);
  for (const auto& av : s.first_moves) {
    EXPECT_EQ(av.value, brute.value_of(av.action)) << "column " << av.action;
  }
}

}  // namespace
