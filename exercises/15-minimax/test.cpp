// Checks of exercise 15, from a hand-built tree to the whole tic-tac-toe tree.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "exercises/15-minimax/game_tree.hpp"
#include "exercises/15-minimax/minimax_search.hpp"
#include "exercises/support/exercise.hpp"
#include "planning/minimax.hpp"
#include "planning/perft.hpp"
#include "planning/tic_tac_toe.hpp"

namespace rl::exercises {
namespace {

using planning::play_sequence;
using planning::TicTacToe;

TEST(Figure5_2, ALeafIsWorthItsUtility) {
  const GameTree tree = GameTree::figure_5_2();
  const MinimaxCount leaf = plain_minimax(tree, tree.node(5));  // b2, utility 12
  EXPECT_EQ(leaf.value, 12.0) << hint("at the end of the game V(s) = returns(s, 0)");
  EXPECT_EQ(leaf.nodes, 1) << hint("a finished game is one position: the walk stops there");
}

TEST(Figure5_2, EachMinNodeTakesItsSmallestLeaf) {
  // Figure 5.2: B = min(3, 12, 8) = 3, C = min(2, 4, 6) = 2, D = min(14, 5, 2) = 2.
  const GameTree tree = GameTree::figure_5_2();
  const std::map<int, double> expected = {{1, 3.0}, {2, 2.0}, {3, 2.0}};
  for (const auto& [node, value] : expected) {
    const MinimaxCount r = plain_minimax(tree, tree.node(node));
    EXPECT_EQ(r.value, value) << "node " << tree.label(node)
                              << hint(
                                     "MIN (player 1) moves at B, C and D: take the smallest "
                                     "child value (game.current_player(s) says who moves)");
    EXPECT_EQ(r.nodes, 4) << "node " << tree.label(node)
                          << hint("a MIN node and its three leaves are 4 positions");
  }
}

TEST(Figure5_2, TheRootIsWorthThree) {
  // A = max(B, C, D) = max(3, 2, 2) = 3; the walk visits A, B, C, D and the 9 leaves: 13.
  const GameTree tree = GameTree::figure_5_2();
  const MinimaxCount r = plain_minimax(tree, tree.initial_state());
  EXPECT_EQ(r.value, 3.0) << hint("MAX at A takes the largest of the MIN values 3, 2, 2");
  EXPECT_EQ(r.nodes, 13) << hint("count 1 for the position itself plus every child's count");
}

TEST(Figure5_2, TheOrderOfTheMovesDoesNotMatter) {
  // Figure 5.2 with every node's children in reverse order: D (2 5 14), C (6 4 2), B (8 12 3).
  // A is still max(2, 2, 3) = 3, now the value of its last move.
  const GameTree reversed(
      {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {}, {}, {}, {}, {}, {}, {}, {}, {}},
      {0, 0, 0, 0, 2, 5, 14, 6, 4, 2, 8, 12, 3},
      {"A", "D", "C", "B", "d3", "d2", "d1", "c3", "c2", "c1", "b3", "b2", "b1"});
  const MinimaxCount r = plain_minimax(reversed, reversed.initial_state());
  EXPECT_EQ(r.value, 3.0) << hint(
      "the best move is the last one here: look at every move, and start MAX's best at -infinity "
      "(MIN's at +infinity), not at the first child's value of the wrong player");
  EXPECT_EQ(r.nodes, 13) << hint("every position is visited once");
}

TEST(TicTacToe, AFinishedGameIsWorthItsResult) {
  const TicTacToe game;
  // X 0 1 8, O 3 4 5: O has the middle row. X 0 1 2, O 3 4: X has the top row.
  const MinimaxCount o_won = plain_minimax(game, play_sequence(game, {0, 3, 1, 4, 8, 5}));
  const MinimaxCount x_won = plain_minimax(game, play_sequence(game, {0, 3, 1, 4, 2}));
  EXPECT_EQ(o_won.value, -1.0) << hint("the value is for MAX (X): O's win is -1 to X");
  EXPECT_EQ(x_won.value, 1.0) << hint("X's win is +1, whoever would move next");
  EXPECT_EQ(o_won.nodes, 1) << hint(
      "a finished game counts as 1 position (test game.is_terminal(s) first: a won board has no "
      "legal moves)");
  EXPECT_EQ(x_won.nodes, 1) << hint("a finished game counts as 1 position");
}

TEST(TicTacToe, TwoMovesFromTheEndByHand) {
  // X O X / O . X / X O .  (X 0 2 5 6, O 1 3 7), O to move, cells 4 and 8 empty.
  // O 4 completes the column 1-4-7: -1 for X, a finished game (1 node).
  // O 8 leaves 4 to X, which completes the diagonal 2-4-6: +1 (2 nodes).
  // MIN takes min(-1, +1) = -1, and the walk visits 1 + 1 + 2 = 4 positions.
  const TicTacToe game;
  const MinimaxCount r = plain_minimax(game, play_sequence(game, {0, 1, 2, 3, 5, 7, 6}));
  EXPECT_EQ(r.value, -1.0) << hint("O (MIN) moves here and picks the smaller value, -1");
  EXPECT_EQ(r.nodes, 4) << hint("the root, O's two moves and X's one reply: 4 positions");
}

TEST(TicTacToe, ForcedWinsAndDrawsFromGivenPositions) {
  // Values from the toolkit's own tests and lessons, for X:
  //   X 0 4, O 1, O to move: blocking 8 leaves X a fork: X wins (+1);
  //   then O 8, X to move: X forks with 3 or 6 (+1);
  //   X 0 1, O 2 5, X to move: X must block 8 and O forks (-1);
  //   X 0 8, O 4, O to move: an edge draws (0).
  const TicTacToe game;
  const std::vector<std::pair<std::vector<Action>, double>> cases = {
      {{0, 1, 4}, 1.0}, {{0, 1, 4, 8}, 1.0}, {{0, 2, 1, 5}, -1.0}, {{0, 4, 8}, 0.0}};
  for (const auto& [moves, value] : cases) {
    const TicTacToe::State s = play_sequence(game, moves);
    EXPECT_EQ(plain_minimax(game, s).value, value)
        << game.to_string(s)
        << hint(
               "values are for X whoever moves: max where X moves, min where O moves, all the "
               "way to the end of every game");
  }
}

TEST(TicTacToe, TheEmptyBoardIsADraw) {
  const TicTacToe game;
  EXPECT_EQ(plain_minimax(game, game.initial_state()).value, 0.0)
      << hint("tic-tac-toe is a draw with best play on both sides");
}

TEST(TicTacToe, TheWalkVisitsEveryNodeOfTheTree) {
  // Every path from the empty board counted by brute force (planning/perft.hpp) and by the
  // toolkit's minimax: 549,946 positions, the empty board and the 255,168 finished games included.
  const TicTacToe game;
  const long long tree_nodes = planning::perft(game, game.initial_state()).total_nodes();
  ASSERT_EQ(tree_nodes, 549'946);
  ASSERT_EQ(planning::minimax(game, game.initial_state()).stats.nodes, tree_nodes);
  EXPECT_EQ(plain_minimax(game, game.initial_state()).nodes, tree_nodes) << hint(
      "plain minimax visits every node of the game tree once per path: count 1 for each call, "
      "finished games included, and add the children's counts");
}

TEST(TicTacToe, AgreesWithTheToolkitOnEveryPosition) {
  // All 5,478 positions reachable from the empty board, each searched by the toolkit's minimax
  // (planning/minimax.hpp), whose value is for the player to move.
  const TicTacToe game;
  std::vector<TicTacToe::State> stack = {game.initial_state()};
  std::map<int, bool> seen;
  int positions = 0;
  int wrong = 0;
  while (!stack.empty() && wrong < 3) {
    const TicTacToe::State s = stack.back();
    stack.pop_back();
    if (seen[game.encode(s)]) continue;
    seen[game.encode(s)] = true;
    ++positions;
    const planning::SearchResult ref = planning::minimax(game, s);
    const double for_x = game.current_player(s) == 0 ? ref.value : -ref.value;
    const MinimaxCount r = plain_minimax(game, s);
    if (r.value != for_x || r.nodes != ref.stats.nodes) {
      ++wrong;
      ADD_FAILURE() << game.to_string(s) << "\n"
                    << (game.current_player(s) == 0 ? "X" : "O") << " to move: value " << r.value
                    << " (toolkit " << for_x << "), nodes " << r.nodes << " (toolkit "
                    << ref.stats.nodes << ")"
                    << hint(r.value != for_x
                                ? "the value is for X even when O is to move"
                                : "count every position once per path: 1 for this one, plus "
                                  "each child's count (a finished game counts 1)");
    }
    for (Action a : planning::legal_actions(game, s)) stack.push_back(game.apply(s, a));
  }
  if (wrong == 0) {
    EXPECT_EQ(positions, 5478);
  }
}

}  // namespace
}  // namespace rl::exercises
