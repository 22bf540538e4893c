// MCTS: the selection formulas by hand, the four steps, tactics, and play against random.
#include "planning/mcts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/errors.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/bots.hpp"
#include "planning/connect_four.hpp"
#include "planning/nim.hpp"
#include "planning/tic_tac_toe.hpp"
#include "planning/tournament.hpp"

namespace rl::planning {
namespace {

using TttTree = MctsTree<TicTacToe::State>;
using TttNode = MctsNode<TicTacToe::State>;

// A root visited 10 times with three children (W, N) = (3, 5), (1, 2), (−1, 3).
TttTree hand_made_tree() {
  TttTree tree;
  TttNode root;
  root.visits = 10;
  root.first_child = 1;
  root.num_children = 3;
  root.num_expanded = 3;
  tree.nodes.push_back(root);
  const double w[3] = {3, 1, -1};
  const int n[3] = {5, 2, 3};
  for (int k = 0; k < 3; ++k) {
    TttNode c;
    c.parent = 0;
    c.action = k;
    c.visits = n[k];
    c.value_sum = w[k];
    tree.nodes.push_back(c);
  }
  return tree;
}

TEST(Uct, ScoreMatchesTheFormulaByHand) {
  // Q + c·sqrt(ln N / n) with c = √2, N = 10, computed outside the code (Python, 12 digits).
  const double c = std::sqrt(2.0);
  EXPECT_NEAR(uct_score(3, 5, 10, c), 1.559705182438, 1e-11);
  EXPECT_NEAR(uct_score(1, 2, 10, c), 2.017427129385, 1e-11);
  EXPECT_NEAR(uct_score(-1, 3, 10, c), 0.905640729617, 1e-11);
  EXPECT_TRUE(std::isinf(uct_score(0, 0, 10, c)));
  // 0.5 + √2·sqrt(ln 10 / 2) is the largest: the second child (node 2) is selected.
  const TttTree tree = hand_made_tree();
  EXPECT_EQ(select_uct(tree, 0, c), 2);
  // With c = 0 selection is greedy in Q: 0.6 beats 0.5.
  EXPECT_EQ(select_uct(tree, 0, 0.0), 1);
}

TEST(Puct, ExplorationRateAndScoreMatchTheFormulaByHand) {
  // C(s) = log((1 + N + c_base) / c_base) + c_init with N = 10, AlphaZero's c_base and c_init.
  EXPECT_NEAR(puct_exploration_rate(10, 19652.0, 1.25), 1.250559582871, 1e-11);
  EXPECT_NEAR(puct_exploration_rate(0, 19652.0, 1.25), 1.25 + std::log(19653.0 / 19652.0), 1e-15);
  const double rate = 1.250559582871;
  EXPECT_NEAR(puct_score(0.25, 0.5, 2, 10, rate), 0.909102771937, 1e-11);
  EXPECT_NEAR(puct_score(0.0, 0.3, 0, 10, rate), 1.186384989487, 1e-11);
  EXPECT_NEAR(puct_score(-0.5, 0.2, 3, 10, rate), -0.302269168419, 1e-11);
  // On the hand-made tree with those Q, P and N, the unvisited child with prior 0.3 wins.
  TttTree tree = hand_made_tree();
  tree[1].value_sum = 0.5;  // Q = 0.25 over 2 visits
  tree[1].visits = 2;
  tree[1].prior = 0.5;
  tree[2].value_sum = 0.0;
  tree[2].visits = 0;
  tree[2].prior = 0.3;
  tree[3].value_sum = -1.5;  // Q = −0.5
  tree[3].prior = 0.2;
  EXPECT_EQ(select_puct(tree, 0, 19652.0, 1.25), 2);
}

// Priors proportional to (cell + 1): cell 8 has the highest prior.
double skewed_priors(const TicTacToe::State&, std::span<const Action> legal,
                     std::span<double> priors) {
  double total = 0.0;
  for (Action a : legal) total += a + 1;
  for (std::size_t k = 0; k < priors.size(); ++k) priors[k] = (legal[k] + 1) / total;
  return 0.0;
}

TEST(Puct, AVisitedNodeWithUnvisitedChildrenPicksTheHighestPrior) {
  const TicTacToe game;
  Mcts<TicTacToe, FunctionEvaluator<TicTacToe>> mcts(game, {.selection = MctsSelection::Puct},
                                                     FunctionEvaluator<TicTacToe>(skewed_priors));
  mcts.set_root(game.initial_state());
  Rng rng(1);
  mcts.iterate(rng);  // evaluates the root and creates its nine children
  ASSERT_EQ(mcts.tree()[0].visits, 1);
  ASSERT_EQ(mcts.tree()[0].num_children, 9);
  MctsTrace trace;
  mcts.iterate(rng, &trace);
  ASSERT_EQ(trace.selection.size(), 1u);
  // All Q = 0 and N = 0, so PUCT = C(s)·P·sqrt(1): the largest prior, cell 8, is chosen.
  EXPECT_EQ(mcts.tree()[trace.selection[0].chosen].action, 8);
  const double rate = puct_exploration_rate(1, 19652.0, 1.25);
  for (const MctsChildStats& c : trace.selection[0].children) {
    EXPECT_NEAR(c.prior, (c.action + 1) / 45.0, 1e-15);
    EXPECT_NEAR(c.score, rate * c.prior, 1e-15);
  }
}

TEST(Uct, OneIterationFollowsTheFourSteps) {
  const TicTacToe game;
  RolloutEvaluator<> evaluator;
  evaluator.set_recording(true);
  Mcts<TicTacToe> mcts(game, {.iterations = 30}, evaluator);
  const auto root = play_sequence(game, {4, 0});  // X to move
  mcts.set_root(root);
  Rng rng(5);
  for (int i = 0; i < 30; ++i) mcts.iterate(rng);
  MctsTrace trace;
  mcts.iterate(rng, &trace);
  // 7 children, each visited after 7 iterations: now selection runs at the root.
  ASSERT_FALSE(trace.selection.empty());
  EXPECT_EQ(trace.selection[0].node, 0);
  for (const MctsTrace::Selection& step : trace.selection) {
    // The chosen child has the highest UCT score among its siblings.
    double best = -1e300;
    for (const MctsChildStats& c : step.children) best = std::max(best, c.score);
    bool found = false;
    for (const MctsChildStats& c : step.children) {
      if (c.action == mcts.tree()[step.chosen].action) {
        EXPECT_EQ(c.score, best);
        found = true;
      }
    }
    EXPECT_TRUE(found);
  }
  ASSERT_GE(trace.expanded, 0);
  EXPECT_EQ(trace.leaf, trace.expanded);
  // The rollout is a legal continuation from the expanded node to the end of the game.
  auto s = mcts.tree()[trace.leaf].state;
  for (Action a : trace.rollout) s = game.apply(s, a);
  EXPECT_TRUE(game.is_terminal(s));
  // Backup: leaf to root, N + 1 everywhere, ±value with the sign flipping each level.
  ASSERT_EQ(trace.backup.size(), trace.selection.size() + 2);  // path + expanded leaf + root
  for (std::size_t k = 0; k < trace.backup.size(); ++k) {
    const MctsTrace::Backup& b = trace.backup[k];
    EXPECT_EQ(mcts.tree()[b.node].visits, b.visits_before + 1);
    EXPECT_EQ(mcts.tree()[b.node].value_sum, b.value_sum_before + b.delta);
    if (k + 1 < trace.backup.size()) {
      EXPECT_EQ(trace.backup[k + 1].delta, -b.delta);
      EXPECT_NE(trace.backup[k + 1].player, b.player);
    }
  }
  EXPECT_EQ(trace.backup[0].delta, trace.leaf_value);
  EXPECT_EQ(mcts.tree()[0].visits, 31);
  // Every iteration went through exactly one root child.
  int child_visits = 0;
  for (const MctsChildStats& c : mcts.root_children()) child_visits += c.visits;
  EXPECT_EQ(child_visits, 31);
}

TEST(Uct, FindsTheWinInOneAndTheOnlyBlock) {
  const TicTacToe game;
  // X: 0 1, O: 3 4, X to move: 2 wins at once.
  const auto win = play_sequence(game, {0, 3, 1, 4});
  // X: 0 8, O: 4 2, X to move... O threatens 2-4-6, X must block at 6.
  const auto block = play_sequence(game, {0, 4, 8, 2});
  for (std::uint64_t seed : {1, 2, 3}) {
    Rng rng(seed);
    Mcts<TicTacToe> mcts(game, {.iterations = 2000});
    mcts.set_root(win);
    EXPECT_EQ(mcts.search(rng).best_action, 2) << "seed " << seed;
    mcts.set_root(block);
    EXPECT_EQ(mcts.search(rng).best_action, 6) << "seed " << seed;
    // AlphaZero-style search with uniform priors and no rollouts finds them from terminal values.
    Mcts<TicTacToe, UniformEvaluator> puct(game,
                                           {.selection = MctsSelection::Puct, .iterations = 2000});
    puct.set_root(win);
    EXPECT_EQ(puct.search(rng).best_action, 2) << "seed " << seed;
    puct.set_root(block);
    EXPECT_EQ(puct.search(rng).best_action, 6) << "seed " << seed;
  }
}

TEST(Uct, NeverLosesToRandomAtTicTacToe) {
  const TicTacToe game;
  MctsBot<TicTacToe> mcts(game, {.iterations = 1000});
  RandomBot<TicTacToe> random(game);
  const MatchResult m = play_match(game, static_cast<Bot<TicTacToe>&>(mcts),
                                   static_cast<Bot<TicTacToe>&>(random), 40, 2024);
  EXPECT_EQ(m.games, 40);
  EXPECT_EQ(m.losses, 0);
  EXPECT_GE(m.wins, 30);  // random blunders; MCTS wins most games (wins as second player too)
}

TEST(Uct, ChoosesNimsOnlyWinningMove) {
  // Nim 2-3-4 has nim-sum 5; the only move to nim-sum 0 is taking 3 from heap 2 (Bouton). 5000
  // iterations find it for each of 20 seeds tried while writing this test (Nim 3-4-5 needs far
  // more: random rollouts say little about Nim).
  const Nim game({.heaps = {2, 3, 4}});
  for (std::uint64_t seed : {11, 12}) {
    Mcts<Nim> mcts(game, {.iterations = 5000});
    mcts.set_root(game.initial_state());
    Rng rng(seed);
    const Action a = mcts.search(rng).best_action;
    EXPECT_EQ(a, game.action(2, 3));
    EXPECT_EQ(game.nim_sum(game.apply(game.initial_state(), a)), 0);
  }
}

TEST(Mcts, SameSeedSameTree) {
  const ConnectFour game({.rows = 4, .cols = 4});
  auto run = [&](std::uint64_t seed) {
    Mcts<ConnectFour> mcts(game, {.iterations = 3000});
    mcts.set_root(play_sequence(game, {1, 1, 2}));
    Rng rng(seed);
    return mcts.search(rng);
  };
  const MctsResult a = run(9);
  const MctsResult b = run(9);
  ASSERT_EQ(a.children.size(), b.children.size());
  for (std::size_t k = 0; k < a.children.size(); ++k) {
    EXPECT_EQ(a.children[k].action, b.children[k].action);
    EXPECT_EQ(a.children[k].visits, b.children[k].visits);
    EXPECT_EQ(a.children[k].value_sum, b.children[k].value_sum);
  }
  EXPECT_EQ(a.best_action, b.best_action);
  EXPECT_EQ(a.iterations, 3000);
}

TEST(Uct, FindsTheForcedWinOfAnOpenThreeAtConnectFour) {
  // X: 3 2, O: 3 2 (on top). X to move: 1 or 4 makes an open three on the bottom row, which O
  // cannot stop; a depth-5 alpha-beta search proves exactly those two moves win (+1).
  const ConnectFour game;
  const auto s = play_sequence(game, {3, 3, 2, 2});
  const std::vector<ActionValue> values = move_values(game, s, {.depth = 5});
  for (const ActionValue& av : values)
    EXPECT_EQ(av.value, av.action == 1 || av.action == 4 ? 1.0 : 0.0);
  for (std::uint64_t seed : {1, 2, 3}) {
    Mcts<ConnectFour> mcts(game, {.iterations = 3000});
    mcts.set_root(s);
    Rng rng(seed);
    const Action a = mcts.search(rng).best_action;
    EXPECT_TRUE(a == 1 || a == 4) << "seed " << seed << " chose " << a;
  }
}

TEST(Mcts, TreeReuseKeepsTheSubtree) {
  const TicTacToe game;
  Mcts<TicTacToe> mcts(game, {.iterations = 500});
  mcts.set_root(game.initial_state());
  Rng rng(3);
  const MctsResult first = mcts.search(rng);
  const Action move = first.best_action;
  int child_visits = 0;
  for (const MctsChildStats& c : first.children) {
    if (c.action == move) child_visits = c.visits;
  }
  // The opponent replies with its most visited move; the grandchild's statistics survive.
  const auto after_move = game.apply(game.initial_state(), move);
  mcts.set_root(after_move);
  EXPECT_EQ(mcts.tree()[0].visits, child_visits);
  EXPECT_EQ(mcts.tree()[0].state, after_move);
  const Action reply = mcts.best_action();
  const int reply_visits = [&] {
    for (const MctsChildStats& c : mcts.root_children()) {
      if (c.action == reply) return c.visits;
    }
    return -1;
  }();
  mcts.advance(reply);
  EXPECT_EQ(mcts.tree()[0].visits, reply_visits);
  // The kept tree is consistent: every child points back to its parent.
  const auto& tree = mcts.tree();
  for (int i = 0; i < tree.size(); ++i) {
    for (int c = tree[i].first_child; c >= 0 && c < tree[i].first_child + tree[i].num_children;
         ++c) {
      EXPECT_EQ(tree[c].parent, i);
      if (tree[c].visits > 0) {
        EXPECT_EQ(tree[c].state, game.apply(tree[i].state, tree[c].action));
      }
    }
  }
  const MctsResult second = mcts.search(rng);
  EXPECT_EQ(second.root_visits, reply_visits + 500);
  // Without reuse the tree starts afresh.
  Mcts<TicTacToe> fresh(game, {.iterations = 100, .reuse_tree = false});
  fresh.set_root(game.initial_state());
  static_cast<void>(fresh.search(rng));
  fresh.set_root(after_move);
  EXPECT_EQ(fresh.tree()[0].visits, 0);
}

TEST(Mcts, FinalMoveByValueAndVisitPolicy) {
  const TicTacToe game;
  Mcts<TicTacToe> mcts(game, {.iterations = 3000, .final_move = FinalMove::HighestValue});
  mcts.set_root(play_sequence(game, {0, 3, 1, 4}));
  Rng rng(4);
  const MctsResult r = mcts.search(rng);
  EXPECT_EQ(r.best_action, 2);
  EXPECT_EQ(r.value, 1.0);  // the winning move's rollouts all end at once with a win
  const std::vector<double> pi = mcts.visit_policy(1.0);
  EXPECT_NEAR(std::accumulate(pi.begin(), pi.end(), 0.0), 1.0, 1e-12);
  const std::vector<double> greedy = mcts.visit_policy(0.0);
  EXPECT_EQ(std::accumulate(greedy.begin(), greedy.end(), 0.0), 1.0);
}

TEST(Mcts, BudgetsAndNodeLimit) {
  const ConnectFour game;
  Rng rng(8);
  Mcts<ConnectFour> timed_search(game, {.time_budget_seconds = 0.02});
  timed_search.set_root(game.initial_state());
  const MctsResult t = timed_search.search(rng);
  EXPECT_GT(t.iterations, 0);
  EXPECT_GE(t.best_action, 0);
  Mcts<ConnectFour> small(game, {.iterations = 100000, .max_nodes = 500});
  small.set_root(game.initial_state());
  const MctsResult s = small.search(rng);
  EXPECT_TRUE(s.stopped_by_node_limit);
  EXPECT_LT(s.iterations, 100000);
  EXPECT_LE(s.tree_nodes, 500);
}

TEST(Mcts, DirichletNoiseKeepsADistributionAtTheRoot) {
  const TicTacToe game;
  Mcts<TicTacToe, UniformEvaluator> mcts(
      game, {.selection = MctsSelection::Puct, .iterations = 10, .dirichlet_epsilon = 0.25});
  mcts.set_root(game.initial_state());
  Rng rng(6);
  const MctsResult r = mcts.search(rng);
  double total = 0.0;
  bool differs = false;
  for (const MctsChildStats& c : r.children) {
    total += c.prior;
    EXPECT_GE(c.prior, 0.75 / 9 - 1e-12);  // (1 − ε)·(1/9) + ε·η with η ≥ 0
    if (std::abs(c.prior - 1.0 / 9) > 1e-6) differs = true;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_TRUE(differs);
}

TEST(Dirichlet, SamplersHaveTheRightMeans) {
  Rng rng(12);
  // Gamma(k, 1) has mean k and variance k: 20000 draws give a standard error of sqrt(k / 20000),
  // at most 0.016 here; the tolerance is 5 standard errors.
  for (double shape : {0.3, 1.0, 2.5}) {
    double sum = 0.0;
    for (int i = 0; i < 20000; ++i) sum += sample_gamma(shape, rng);
    EXPECT_NEAR(sum / 20000, shape, 5 * std::sqrt(shape / 20000)) << "shape " << shape;
  }
  // Dir(α) components have mean 1/n.
  std::vector<double> mean(4, 0.0);
  for (int i = 0; i < 5000; ++i) {
    const std::vector<double> eta = sample_dirichlet(4, 0.5, rng);
    EXPECT_NEAR(std::accumulate(eta.begin(), eta.end(), 0.0), 1.0, 1e-12);
    for (std::size_t k = 0; k < 4; ++k) mean[k] += eta[k] / 5000;
  }
  // Var = (1/4)(3/4)/(4·0.5 + 1) = 0.0625; standard error over 5000 draws 0.0035; 5 of them.
  for (double m : mean) EXPECT_NEAR(m, 0.25, 0.018);
  EXPECT_THROW(sample_gamma(0.0, rng), InvalidOption);
}

TEST(Mcts, RejectsBadOptions) {
  const TicTacToe game;
  EXPECT_THROW(Mcts<TicTacToe>(game, {.uct_c = -1}), InvalidOption);
  EXPECT_THROW(Mcts<TicTacToe>(game, {.c_base = 0}), InvalidOption);
  EXPECT_THROW(Mcts<TicTacToe>(game, {.iterations = 0}), InvalidOption);
  EXPECT_THROW(Mcts<TicTacToe>(game, {.time_budget_seconds = -1}), InvalidOption);
  EXPECT_THROW(Mcts<TicTacToe>(game, {.dirichlet_alpha = 0}), InvalidOption);
  EXPECT_THROW(Mcts<TicTacToe>(game, {.dirichlet_epsilon = 1.5}), InvalidOption);
  EXPECT_THROW(RolloutEvaluator<>(0), InvalidOption);
  Mcts<TicTacToe> no_root(game);
  Rng rng(1);
  EXPECT_THROW(no_root.search(rng), std::logic_error);
}

}  // namespace
}  // namespace rl::planning
