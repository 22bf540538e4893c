// The game-tree sizes lesson-minimax prints, against published counts.
#include "lessons/lesson_minimax.hpp"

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

}  // namespace
