// Tic-tac-toe rules checked against an independent brute force and the well-known counts.
#include "planning/tic_tac_toe.hpp"

#include <gtest/gtest.h>

#include <array>
#include <set>

#include "core/errors.hpp"
#include "planning/perft.hpp"

namespace rl::planning {
namespace {

// A second, deliberately naive implementation: a board of nine ints and explicit lines.
struct NaiveBoard {
  std::array<int, 9> cell{};  // 0 empty, 1 X, 2 O
  int winner() const {
    static const int lines[8][3] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 3, 6},
                                    {1, 4, 7}, {2, 5, 8}, {0, 4, 8}, {2, 4, 6}};
    for (const auto& l : lines) {
      if (cell[l[0]] != 0 && cell[l[0]] == cell[l[1]] && cell[l[1]] == cell[l[2]])
        return cell[l[0]];
    }
    return 0;
  }
  bool full() const {
    for (int v : cell) {
      if (v == 0) return false;
    }
    return true;
  }
};

struct NaiveCounts {
  std::array<long long, 10> nodes{};
  std::array<long long, 10> games{};
  long long x_wins = 0;
  long long o_wins = 0;
  long long draws = 0;
  std::set<std::array<int, 9>> positions;
};

void naive_walk(NaiveBoard& b, int ply, NaiveCounts& c) {
  ++c.nodes[static_cast<std::size_t>(ply)];
  c.positions.insert(b.cell);
  const int w = b.winner();
  if (w != 0 || b.full()) {
    ++c.games[static_cast<std::size_t>(ply)];
    if (w == 1) ++c.x_wins;
    if (w == 2) ++c.o_wins;
    if (w == 0) ++c.draws;
    return;
  }
  for (int i = 0; i < 9; ++i) {
    if (b.cell[static_cast<std::size_t>(i)] != 0) continue;
    b.cell[static_cast<std::size_t>(i)] = ply % 2 == 0 ? 1 : 2;
    naive_walk(b, ply + 1, c);
    b.cell[static_cast<std::size_t>(i)] = 0;
  }
}

const NaiveCounts& naive() {
  static const NaiveCounts counts = [] {
    NaiveCounts c;
    NaiveBoard b;
    naive_walk(b, 0, c);
    return c;
  }();
  return counts;
}

TEST(TicTacToe, PerftMatchesBruteForceAndTheKnownCounts) {
  const TicTacToe game;
  const PerftCounts p = perft(game, game.initial_state());
  // The well-known game-tree counts per ply.
  const std::vector<long long> nodes = {1, 9, 72, 504, 3024, 15120, 54720, 148176, 200448, 127872};
  const std::vector<long long> games = {0, 0, 0, 0, 0, 1440, 5328, 47952, 72576, 127872};
  EXPECT_EQ(p.nodes, nodes);
  EXPECT_EQ(p.games, games);
  EXPECT_EQ(p.total_nodes(), 549946);
  EXPECT_EQ(p.total_games(), 255168);
  long long x_wins = 0;
  long long o_wins = 0;
  for (long long v : p.first_wins) x_wins += v;
  for (long long v : p.second_wins) o_wins += v;
  EXPECT_EQ(x_wins, 131184);
  EXPECT_EQ(o_wins, 77904);
  EXPECT_EQ(p.total_games() - x_wins - o_wins, 46080);
  // And the independent walk agrees ply by ply.
  for (std::size_t d = 0; d < 10; ++d) {
    EXPECT_EQ(p.nodes[d], naive().nodes[d]) << "ply " << d;
    EXPECT_EQ(p.games[d], naive().games[d]) << "ply " << d;
  }
  EXPECT_EQ(naive().x_wins, x_wins);
  EXPECT_EQ(naive().o_wins, o_wins);
}

TEST(TicTacToe, Has5478ReachablePositions) {
  const TicTacToe game;
  const std::vector<long long> layers = reachable_states(game, game.initial_state());
  const std::vector<long long> expected = {1, 9, 72, 252, 756, 1260, 1520, 1140, 390, 78};
  EXPECT_EQ(layers, expected);
  long long total = 0;
  for (long long n : layers) total += n;
  EXPECT_EQ(total, 5478);
  EXPECT_EQ(static_cast<long long>(naive().positions.size()), 5478);
}

TEST(TicTacToe, EncodingRoundTripsOnEveryReachablePosition) {
  const TicTacToe game;
  std::set<int> codes;
  for (const std::array<int, 9>& cells : naive().positions) {
    const TicTacToe::State s = game.from_cells(cells);
    int expected_code = 0;
    for (int i = 8; i >= 0; --i)
      expected_code = 3 * expected_code + cells[static_cast<std::size_t>(i)];
    EXPECT_EQ(game.encode(s), expected_code);
    EXPECT_EQ(game.decode(expected_code), s);
    EXPECT_EQ(game.cells(s), cells);
    codes.insert(expected_code);
  }
  EXPECT_EQ(codes.size(), 5478u);
  EXPECT_EQ(game.encode(game.initial_state()), 0);
  // X in the centre: 1 · 3^4.
  EXPECT_EQ(game.encode(game.apply(game.initial_state(), 4)), 81);
}

TEST(TicTacToe, TerminalAndReturnsAgreeWithTheNaiveBoard) {
  const TicTacToe game;
  for (const std::array<int, 9>& cells : naive().positions) {
    const TicTacToe::State s = game.from_cells(cells);
    NaiveBoard b{cells};
    const int w = b.winner();
    EXPECT_EQ(game.is_terminal(s), w != 0 || b.full());
    EXPECT_EQ(game.winner(s), w);
    EXPECT_EQ(game.returns(s, 0), w == 1 ? 1.0 : w == 2 ? -1.0 : 0.0);
    EXPECT_EQ(game.returns(s, 1), -game.returns(s, 0));
  }
}

TEST(TicTacToe, HashIsZobristAndIndependentOfMoveOrder) {
  const TicTacToe game;
  const auto a = play_sequence(game, {0, 4, 8});
  const auto b = play_sequence(game, {8, 4, 0});
  EXPECT_EQ(a, b);
  EXPECT_EQ(game.hash(a), game.hash(b));
  EXPECT_NE(game.hash(a), game.hash(play_sequence(game, {0, 4})));
  EXPECT_EQ(game.hash(game.decode(game.encode(a))), game.hash(a));
}

TEST(TicTacToe, RejectsIllegalMovesAndBadCodes) {
  const TicTacToe game;
  const auto s = play_sequence(game, {4});
  EXPECT_THROW(static_cast<void>(game.apply(s, 4)), IllegalMove);
  EXPECT_THROW(static_cast<void>(game.apply(s, 9)), IllegalMove);
  EXPECT_THROW(static_cast<void>(game.apply(s, -1)), IllegalMove);
  const auto won = play_sequence(game, {0, 3, 1, 4, 2});  // X wins the top row
  EXPECT_TRUE(game.is_terminal(won));
  EXPECT_THROW(static_cast<void>(game.apply(won, 8)), IllegalMove);
  EXPECT_THROW(static_cast<void>(game.decode(19683)), InvalidModel);
  EXPECT_THROW(static_cast<void>(game.decode(2)), InvalidModel);  // one O, no X
  EXPECT_TRUE(legal_actions(game, won).empty());
}

TEST(TicTacToe, RendersInAsciiAndUnicode) {
  const TicTacToe game;
  const auto s = play_sequence(game, {4, 0});
  EXPECT_EQ(game.to_string(s), "O . .\n. X .\n. . .\n");
  EXPECT_EQ(game.render(s, {.unicode = false, .color = false, .show_moves = true, .highlight = 0}),
            "[O]| 1 | 2 \n---+---+---\n 3 | X | 5 \n---+---+---\n 6 | 7 | 8 \n");
  const std::string u = game.render(s, {});
  EXPECT_NE(u.find("┼"), std::string::npos);
}

}  // namespace
}  // namespace rl::planning
