// Checks of exercise 16, from Russell & Norvig's Figure 5.5 to every tic-tac-toe position,
// against minimax's values and the toolkit's alpha-beta's node counts.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "exercises/15-minimax/game_tree.hpp"
#include "exercises/16-alpha-beta/alpha_beta_search.hpp"
#include "exercises/support/exercise.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/minimax.hpp"
#include "planning/tic_tac_toe.hpp"

namespace rl::exercises {
namespace {

using planning::play_sequence;
using planning::TicTacToe;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The toolkit's alpha-beta in the form of the exercise: the moves in the order the game lists
// them, no transposition table.
constexpr planning::AlphaBetaOptions kPlain{.transposition_table = false, .move_ordering = false};

// The labels of the leaves the last search reached, in order.
std::vector<std::string> leaves_reached(const GameTree& tree) {
  std::vector<std::string> leaves;
  for (int n : tree.reached()) {
    if (tree.children(n).empty()) leaves.push_back(tree.label(n));
  }
  return leaves;
}

// Figure 5.2's tree with D's leaves in the order 2, 5, 14.
GameTree figure_5_5_better_order() {
  return GameTree(
      {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {}, {}, {}, {}, {}, {}, {}, {}, {}},
      {0, 0, 0, 0, 3, 12, 8, 2, 4, 6, 2, 5, 14},
      {"A", "B", "C", "D", "b1", "b2", "b3", "c1", "c2", "c3", "d3", "d2", "d1"});
}

TEST(Figure5_5, ALeafIsWorthItsUtility) {
  const GameTree tree = GameTree::figure_5_2();
  const AlphaBetaCount r = alpha_beta_count(tree, tree.node(10), -kInf, kInf);  // d1
  EXPECT_EQ(r.value, 14.0) << hint("at the end of the game the value is returns(s, 0)");
  EXPECT_EQ(r.nodes, 1) << hint("a finished game is one position");
  EXPECT_EQ(r.cutoffs, 0) << hint("a leaf has no moves to cut off");
}

TEST(Figure5_5, TheRootIsWorthThreeAsWithMinimax) {
  const GameTree tree = GameTree::figure_5_2();
  EXPECT_EQ(alpha_beta_count(tree, tree.initial_state(), -kInf, kInf).value, 3.0) << hint(
      "with the window (-inf, +inf) alpha-beta returns the minimax value, A = 3: MAX "
      "takes the largest, MIN the smallest child value");
}

TEST(Figure5_5, PrunesTheSecondAndThirdLeavesOfC) {
  // Figure 5.5: B = min(3, 12, 8) = 3, so α = 3 at A. At C the first leaf is 2: C is worth at
  // most 2 < 3, and c2, c3 are skipped. D's leaves 14, 5, 2 are all needed (β = 14, 5, 2).
  // Positions visited: A, B, b1 b2 b3, C, c1, D, d1 d2 d3 = 11 (minimax: 13).
  const GameTree tree = GameTree::figure_5_2();
  tree.forget();
  const AlphaBetaCount r = alpha_beta_count(tree, tree.initial_state(), -kInf, kInf);
  const std::vector<std::string> expected = {"b1", "b2", "b3", "c1", "d1", "d2", "d3"};
  EXPECT_EQ(leaves_reached(tree), expected) << hint(
      "after B, α = 3 at A; pass α down to C: its first leaf makes β = 2 ≤ α, and the loop "
      "stops before c2 and c3 (apply() is how a search reaches a child: call it one child at "
      "a time)");
  EXPECT_EQ(r.nodes, 11) << hint("count 1 for each position searched, the leaves included");
}

TEST(Figure5_5, CountsTheCutOffsAsTheToolkitDoes) {
  // C stops after c1 (β = 2 ≤ α = 3); D reaches β = 2 ≤ α = 3 at its last leaf, which the
  // toolkit counts as a cut-off too: 2.
  const GameTree tree = GameTree::figure_5_2();
  const AlphaBetaCount r = alpha_beta_count(tree, tree.initial_state(), -kInf, kInf);
  const planning::SearchResult ref = planning::alpha_beta(tree, tree.initial_state(), kPlain);
  ASSERT_EQ(ref.stats.cutoffs, 2);
  EXPECT_EQ(r.cutoffs, ref.stats.cutoffs) << hint(
      "count a cut-off each time α ≥ β after a move's value is taken in (then stop the loop), "
      "and add the children's cut-offs");
  EXPECT_EQ(r.nodes, ref.stats.nodes) << hint("the toolkit's alpha-beta visits 11 positions");
}

TEST(Figure5_5, ABetterMoveOrderPrunesMore) {
  // D's leaves in the order 2, 5, 14: D stops after its first leaf as C does. Positions: A, B,
  // b1 b2 b3, C, c1, D, its first leaf = 9; cut-offs at C and D = 2.
  const GameTree tree = figure_5_5_better_order();
  tree.forget();
  const AlphaBetaCount r = alpha_beta_count(tree, tree.initial_state(), -kInf, kInf);
  EXPECT_EQ(r.value, 3.0) << hint("the order of the moves never changes the value");
  const std::vector<std::string> expected = {"b1", "b2", "b3", "c1", "d3"};
  EXPECT_EQ(leaves_reached(tree), expected)
      << hint("at D the first leaf, 2, is already below α = 3: stop there");
  EXPECT_EQ(r.nodes, 9) << hint("A, B and its 3 leaves, C and 1 leaf, D and 1 leaf");
  EXPECT_EQ(r.cutoffs, 2) << hint("one cut-off at C and one at D");
}

TEST(Figure5_5, OutsideTheWindowTheValueIsABound) {
  // A = 3. With the window (5, 10) the search may stop early, but must return a value ≤ 5
  // (fail low); with (-10, 1) one ≥ 1 (fail high); with (2, 4) exactly 3.
  const GameTree tree = GameTree::figure_5_2();
  const GameTree::State root = tree.initial_state();
  EXPECT_LE(alpha_beta_count(tree, root, 5.0, 10.0).value, 5.0)
      << hint("the true value 3 is below α = 5: return something ≤ α (the best found)");
  EXPECT_GE(alpha_beta_count(tree, root, -10.0, 1.0).value, 1.0)
      << hint("the true value 3 is above β = 1: return something ≥ β");
  EXPECT_EQ(alpha_beta_count(tree, root, 2.0, 4.0).value, 3.0)
      << hint("inside the window (2, 4) the value is exact: start from the α and β you are given");
}

TEST(TicTacToe, EqualsMinimaxOnGivenPositions) {
  // Values for X from the toolkit's tests and lessons (exercise 15 has them by hand): a forced
  // win for X with O to move, a forced win with X to move, a loss for X, a draw, two moves from
  // the end (-1), a finished game (+1).
  const TicTacToe game;
  const std::vector<std::pair<std::vector<Action>, double>> cases = {
      {{0, 1, 4}, 1.0}, {{0, 1, 4, 8}, 1.0},           {{0, 2, 1, 5}, -1.0},
      {{0, 4, 8}, 0.0}, {{0, 1, 2, 3, 5, 7, 6}, -1.0}, {{0, 3, 1, 4, 2}, 1.0},
      {{}, 0.0}};
  for (const auto& [moves, value] : cases) {
    const TicTacToe::State s = play_sequence(game, moves);
    EXPECT_EQ(alpha_beta_count(game, s, -kInf, kInf).value, value)
        << game.to_string(s)
        << hint("with the full window alpha-beta returns the minimax value, for X whoever moves");
  }
}

TEST(TicTacToe, TheEmptyBoardWithTheToolkitsNodeCounts) {
  // The toolkit's alpha-beta without table or ordering (lesson-minimax's "alpha-beta" row):
  // value 0 from 18,297 of minimax's 549,946 nodes, with 8,180 cut-offs.
  const TicTacToe game;
  const planning::SearchResult ref = planning::alpha_beta(game, game.initial_state(), kPlain);
  ASSERT_EQ(ref.stats.nodes, 18'297);
  ASSERT_EQ(ref.stats.cutoffs, 8'180);
  const AlphaBetaCount r = alpha_beta_count(game, game.initial_state(), -kInf, kInf);
  EXPECT_EQ(r.value, 0.0) << hint("tic-tac-toe is a draw");
  EXPECT_EQ(r.nodes, ref.stats.nodes) << hint(
      r.nodes > ref.stats.nodes
          ? "you visit more positions than the toolkit: stop as soon as α ≥ β (not only α > β), "
            "and pass the narrowed α and β down to every later child"
          : "you visit fewer positions than the toolkit: cut off only when α ≥ β, and start each "
            "position from the α and β its parent passes down");
  EXPECT_EQ(r.cutoffs, ref.stats.cutoffs)
      << hint("count one cut-off per position whose loop stopped on α ≥ β");
}

TEST(TicTacToe, MatchesTheToolkitOnEveryPosition) {
  // All 5,478 positions from the empty board: the value against the toolkit's minimax, the
  // nodes and cut-offs against its plain alpha-beta (both report values for the player to move).
  const TicTacToe game;
  planning::AlphaBeta<TicTacToe> toolkit(game, kPlain);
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
    const double sign = game.current_player(s) == 0 ? 1.0 : -1.0;
    const double value = sign * planning::minimax(game, s).value;
    const planning::SearchResult ref = toolkit.search(s);
    const AlphaBetaCount r = alpha_beta_count(game, s, -kInf, kInf);
    if (r.value != value || r.nodes != ref.stats.nodes || r.cutoffs != ref.stats.cutoffs) {
      ++wrong;
      ADD_FAILURE() << game.to_string(s) << "\n"
                    << (game.current_player(s) == 0 ? "X" : "O") << " to move: value " << r.value
                    << " (minimax " << value << "), nodes " << r.nodes << " (toolkit "
                    << ref.stats.nodes << "), cut-offs " << r.cutoffs << " (toolkit "
                    << ref.stats.cutoffs << ")"
                    << hint(r.value != value
                                ? "the value must be minimax's, for X even when O is to move"
                                : "search the moves in the order legal_actions lists them and "
                                  "stop on α ≥ β, as the toolkit's AlphaBeta::value does");
    }
    for (Action a : planning::legal_actions(game, s)) stack.push_back(game.apply(s, a));
  }
  if (wrong == 0) {
    EXPECT_EQ(positions, 5478);
  }
}

}  // namespace
}  // namespace rl::exercises
