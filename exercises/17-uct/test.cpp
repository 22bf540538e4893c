// Checks of exercise 17, from one UCT score by hand to UCT finding a forced win, against the
// toolkit's MCTS (planning/mcts.hpp) step by step and tree for tree.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/rng.hpp"
#include "exercises/17-uct/student_uct.hpp"
#include "exercises/17-uct/uct.hpp"
#include "exercises/support/exercise.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/connect_four.hpp"
#include "planning/mcts.hpp"
#include "planning/tic_tac_toe.hpp"

namespace rl::exercises {
namespace {

using planning::play_sequence;
using planning::TicTacToe;

constexpr double kC = std::numbers::sqrt2;

TEST(Ucb1, ByHand) {
  // W = 3, N = 5, N(s) = 20, c = sqrt 2:  3/5 + 1.41421·sqrt(ln 20 / 5)
  //   = 0.6 + 1.41421·sqrt(2.99573 / 5) = 0.6 + 1.41421·0.77404 = 1.69467.
  EXPECT_NEAR(ucb1_score(3.0, 5, 20, kC), 1.6946656610, 1e-9)
      << hint("Q = W/N plus c·sqrt(ln N(s) / N(s,a)), with the natural log (std::log)");
  EXPECT_NEAR(ucb1_score(3.0, 5, 20, 0.0), 0.6, 1e-12) << hint("with c = 0 the score is Q = W/N");
}

TEST(Ucb1, AnUnvisitedEdgeScoresInfinity) {
  EXPECT_EQ(ucb1_score(0.0, 0, 7, kC), std::numeric_limits<double>::infinity()) << hint(
      "N(s,a) = 0: return +infinity (std::numeric_limits<double>::infinity()) before "
      "dividing by it");
}

// Three children of a node visited 10 times: (W, N) = (4, 6), (1, 3), (−1, 1). With c = sqrt 2
// and ln 10 = 2.302585:
//   child 0: 0.6667 + 1.41421·sqrt(2.302585/6) = 0.6667 + 0.8761 = 1.5428
//   child 1: 0.3333 + 1.41421·sqrt(2.302585/3) = 0.3333 + 1.2390 = 1.5723   <- the largest
//   child 2: −1     + 1.41421·sqrt(2.302585/1) = −1     + 2.1460 = 1.1460
// Neither the best Q (child 0) nor the least visited (child 2).
std::vector<UctEdge> three_children() {
  return {{.action = 0, .player = 1, .visits = 6, .value_sum = 4.0},
          {.action = 3, .player = 1, .visits = 3, .value_sum = 1.0},
          {.action = 5, .player = 1, .visits = 1, .value_sum = -1.0}};
}

TEST(UctSelect, AmongThreeChildrenByHand) {
  EXPECT_EQ(uct_select(three_children(), 10, kC), 1) << hint(
      "scores 1.5428, 1.5723, 1.1460: take the child with the largest Q + exploration term, and "
      "return its index in the list (not its action)");
}

TEST(UctSelect, IsGreedyWhenCIsZero) {
  EXPECT_EQ(uct_select(three_children(), 10, 0.0), 0)
      << hint("with c = 0 only Q = W/N counts: 4/6 is the largest");
}

TEST(UctSelect, TriesAnUnvisitedChildFirst) {
  const std::vector<UctEdge> children = {{.action = 0, .visits = 5, .value_sum = 5.0},
                                         {.action = 1, .visits = 0, .value_sum = 0.0},
                                         {.action = 2, .visits = 0, .value_sum = 0.0}};
  EXPECT_EQ(uct_select(children, 5, kC), 1)
      << hint("an unvisited child scores +infinity; of two, the first one is taken");
}

TEST(UctSelect, BreaksTiesForTheFirst) {
  const std::vector<UctEdge> children = {{.action = 2, .visits = 2, .value_sum = 1.0},
                                         {.action = 4, .visits = 2, .value_sum = 1.0}};
  EXPECT_EQ(uct_select(children, 4, kC), 0) << hint(
      "on equal scores keep the first child: replace the best only on a strictly larger "
      "score (as the toolkit's select_uct does)");
}

TEST(UctBackup, AlongAPathByHand) {
  // A path of tic-tac-toe edges, leaf first: O's move into the new leaf, X's move above it, O's
  // move below the root, and the root (moved into by X). O won the rollout: +1 for O's edges,
  // -1 for X's; every N grows by 1.
  //   leaf  O  N 0 -> 1,  W  0   -> 0 + 1  =  1
  //         X  N 3 -> 4,  W  1   -> 1 - 1  =  0
  //         O  N 5 -> 6,  W -2   -> -2 + 1 = -1
  //   root  X  N 9 -> 10, W  0.5 -> 0.5 - 1 = -0.5
  std::vector<UctEdge> path = {{.action = 7, .player = 1, .visits = 0, .value_sum = 0.0},
                               {.action = 2, .player = 0, .visits = 3, .value_sum = 1.0},
                               {.action = 1, .player = 1, .visits = 5, .value_sum = -2.0},
                               {.action = -1, .player = 0, .visits = 9, .value_sum = 0.5}};
  uct_backup(path, 1.0);
  const std::vector<int> visits = {1, 4, 6, 10};
  const std::vector<double> sums = {1.0, 0.0, -1.0, -0.5};
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_EQ(path[k].visits, visits[k])
        << "edge " << k << hint("every edge on the path, the root too, gets N + 1");
    EXPECT_DOUBLE_EQ(path[k].value_sum, sums[k])
        << "edge " << k
        << hint(
               "W counts for the player who made the edge: + the result on the winner's edges, "
               "- on the loser's (the sign flips at each level)");
  }
  EXPECT_EQ(path[1].action, 2) << hint("change only N and W");
}

TEST(UctBackup, ADrawAddsAVisitAndNoValue) {
  std::vector<UctEdge> path = {{.action = 4, .player = 0, .visits = 2, .value_sum = 1.0},
                               {.action = -1, .player = 1, .visits = 7, .value_sum = -3.0}};
  uct_backup(path, 0.0);
  EXPECT_EQ(path[0].visits, 3) << hint("a draw is still a visit");
  EXPECT_EQ(path[1].visits, 8) << hint("a draw is still a visit");
  EXPECT_DOUBLE_EQ(path[0].value_sum, 1.0) << hint("a draw adds 0 to W");
  EXPECT_DOUBLE_EQ(path[1].value_sum, -3.0) << hint("a draw adds 0 to W");
}

// The toolkit's edge as the exercise's.
template <class State>
UctEdge edge_of(const planning::MctsNode<State>& n) {
  return {n.action, n.player, n.visits, n.value_sum};
}

TEST(AgainstTheToolkit, EverySelectionAndBackupOfTracedIterations) {
  // 300 iterations of the toolkit's UCT from lesson-mcts' position (X 0 8, O 4, O to move), each
  // traced (MctsTrace): at every selection step your uct_select must choose the toolkit's child
  // from the same statistics, and your uct_backup must turn the path's N and W before the
  // backup into the toolkit's after it.
  const TicTacToe game;
  planning::Mcts<TicTacToe> mcts(game, {.uct_c = kC});
  mcts.set_root(play_sequence(game, {0, 4, 8}));
  Rng rng = make_rng(17, 1);
  int wrong = 0;
  for (int it = 0; it < 300 && wrong < 3; ++it) {
    const planning::MctsTree<TicTacToe::State> before = mcts.tree();
    planning::MctsTrace trace;
    mcts.iterate(rng, &trace);
    const planning::MctsTree<TicTacToe::State>& after = mcts.tree();
    for (const planning::MctsTrace::Selection& step : trace.selection) {
      const auto& parent = before[step.node];
      std::vector<UctEdge> children;
      for (int i = parent.first_child; i < parent.first_child + parent.num_children; ++i) {
        children.push_back(edge_of(before[i]));
      }
      const int k = uct_select(children, parent.visits, kC);
      if (k != step.chosen - parent.first_child) {
        ++wrong;
        ADD_FAILURE() << "iteration " << it + 1 << ": at a node visited " << parent.visits
                      << " times you chose child " << k << ", the toolkit child "
                      << step.chosen - parent.first_child
                      << hint("the largest Q + c·sqrt(ln N(s) / N(s,a)), the first on ties");
      }
    }
    std::vector<UctEdge> path;
    for (const planning::MctsTrace::Backup& b : trace.backup) {
      path.push_back({b.action, b.player, b.visits_before, b.value_sum_before});
    }
    uct_backup(path, trace.leaf_value);  // the result for the player who moved into the leaf
    for (std::size_t k = 0; k < path.size(); ++k) {
      const auto& n = after[trace.backup[k].node];
      if (path[k].visits != n.visits || path[k].value_sum != n.value_sum) {
        ++wrong;
        ADD_FAILURE() << "iteration " << it + 1 << ", edge " << k << " of the path (made by "
                      << (path[k].player == 0 ? "X" : "O") << "): N " << path[k].visits << " W "
                      << path[k].value_sum << ", the toolkit N " << n.visits << " W " << n.value_sum
                      << hint("N + 1 on every edge; W + the result for the edge's player");
        break;
      }
    }
  }
}

TEST(AgainstTheToolkit, GrowsTheSameTreeWithTheSameSeed) {
  // Your selection and backup inside the four steps (student_uct.hpp) and the toolkit's Mcts,
  // 2000 iterations each from the same position with the same random numbers: the same visits
  // and values at the root's children.
  const TicTacToe game;
  const TicTacToe::State root = play_sequence(game, {0, 4, 8});
  StudentUct<TicTacToe> yours(game, kC);
  planning::Mcts<TicTacToe> toolkit(game, {.uct_c = kC});
  yours.set_root(root);
  toolkit.set_root(root);
  Rng rng_yours = make_rng(5, 2);
  Rng rng_toolkit = make_rng(5, 2);
  for (int i = 0; i < 2000; ++i) {
    yours.iterate(rng_yours);
    toolkit.iterate(rng_toolkit);
  }
  const std::vector<planning::MctsChildStats> a = yours.root_children();
  const std::vector<planning::MctsChildStats> b = toolkit.root_children();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].action, b[k].action);
    EXPECT_EQ(a[k].visits, b[k].visits)
        << "O " << a[k].action
        << hint(
               "with the same random numbers your UCT must visit the same moves as the "
               "toolkit's: check the selection rule and the sign of the backup");
    EXPECT_DOUBLE_EQ(a[k].value_sum, b[k].value_sum) << "O " << a[k].action;
  }
  EXPECT_EQ(yours.best_action(), toolkit.best_action());
}

TEST(ForcedWin, TicTacToeFork) {
  // X 0 4, O 1 8, X to move: X wins by force with a fork (3 or 6; alpha-beta below), though no
  // move wins at once. 3000 iterations of your UCT find a winning move, the toolkit's choice
  // with the same seed.
  const TicTacToe game;
  const TicTacToe::State root = play_sequence(game, {0, 1, 4, 8});
  StudentUct<TicTacToe> yours(game, kC);
  planning::Mcts<TicTacToe> toolkit(game, {.uct_c = kC});
  yours.set_root(root);
  toolkit.set_root(root);
  Rng rng_yours = make_rng(3, 2);
  Rng rng_toolkit = make_rng(3, 2);
  for (int i = 0; i < 3000; ++i) {
    yours.iterate(rng_yours);
    toolkit.iterate(rng_toolkit);
  }
  const Action move = yours.best_action();
  double value = -2.0;
  for (const planning::ActionValue& av : planning::move_values(game, root)) {
    if (av.action == move) value = av.value;
  }
  EXPECT_EQ(value, 1.0) << "X plays " << move
                        << hint(
                               "the most visited move must win by force (a fork); if it does "
                               "not, W is probably counted for the wrong player");
  EXPECT_EQ(move, toolkit.best_action()) << hint("the toolkit's MCTS with the same seed");
}

TEST(ForcedWin, ConnectFourInOne) {
  // Red 0 1 2 along the bottom row, yellow 6 6 5; red to move: column 3 wins at once (the rules
  // say so below). 2000 iterations of your UCT must choose it, as the toolkit's MCTS does.
  const planning::ConnectFour game;
  const planning::ConnectFour::State root = play_sequence(game, {0, 6, 1, 6, 2, 5});
  const planning::ConnectFour::State after = game.apply(root, 3);
  ASSERT_TRUE(game.is_terminal(after));
  ASSERT_EQ(game.returns(after, 0), 1.0);
  StudentUct<planning::ConnectFour> yours(game, kC);
  planning::Mcts<planning::ConnectFour> toolkit(game, {.uct_c = kC});
  yours.set_root(root);
  toolkit.set_root(root);
  Rng rng_yours = make_rng(4, 2);
  Rng rng_toolkit = make_rng(4, 2);
  for (int i = 0; i < 2000; ++i) {
    yours.iterate(rng_yours);
    toolkit.iterate(rng_toolkit);
  }
  EXPECT_EQ(yours.best_action(), 3) << hint(
      "the winning column's edge collects +1 for red at every visit: if UCT does not settle on "
      "it, check that W is added for the player who made the move");
  EXPECT_EQ(toolkit.best_action(), 3);
}

}  // namespace
}  // namespace rl::exercises
