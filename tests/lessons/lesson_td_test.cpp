// lesson-td's numbers against the book: the exact values of the random walks and of the
// gridworld of Example 4.1 solved here as linear systems, hand-computed first updates, and the
// shapes and levels of S&B Example 6.2, Figures 6.2, 7.2 and 12.6.
#include "lessons/lesson_td.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <span>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "mdp/gridworlds.hpp"
#include "mdp/random_walk.hpp"

namespace rl::lessons {
namespace {

// v_π of the equiprobable random policy, (I − γ P_π) v = r_π over the non-terminal states and
// v = 0 on the terminals: a dense solve of its own, independent of the toolkit's evaluation.
Eigen::VectorXd solve_uniform_policy(const mdp::FiniteMdp& mdp, double gamma) {
  const int n = mdp.num_states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (State s = 0; s < n; ++s) {
    if (mdp.is_terminal(s)) continue;
    const std::span<const Action> legal = mdp.legal_actions(s);
    const double pi = 1.0 / static_cast<double>(legal.size());
    for (const Action act : legal) {
      for (const mdp::Outcome& o : mdp.outcomes(s, act)) {
        b(s) += pi * o.prob * o.reward;
        if (!mdp.is_terminal(o.next)) a(s, o.next) -= gamma * pi * o.prob;
      }
    }
  }
  return a.colPivHouseholderQr().solve(b);
}

double mean_of(const std::vector<double>& y, std::size_t from, std::size_t to) {
  return std::accumulate(y.begin() + static_cast<std::ptrdiff_t>(from),
                         y.begin() + static_cast<std::ptrdiff_t>(to), 0.0) /
         static_cast<double>(to - from);
}

// ---------------------------------------------------------------------------------------------
// The true values

TEST(LessonTdRandomWalk, TrueValuesAreOneSixthToFiveSixths) {
  // S&B Example 6.2: v(A..E) = 1/6, 2/6, ..., 5/6 (by hand: v(i) = i/6 solves
  // v(i) = (v(i−1) + v(i+1))/2 with v(0) = 0 and the +1 exit worth v(6) = 1).
  const mdp::FiniteMdp walk = mdp::random_walk();
  const Eigen::VectorXd v = solve_uniform_policy(walk, 1.0);
  const WalkSnapshots w = walk_snapshots({.episodes = 1});
  ASSERT_EQ(w.truth.size(), 7);
  for (State i = 1; i <= 5; ++i) {
    EXPECT_NEAR(v(i), i / 6.0, 1e-12) << walk.state_name(i);
    EXPECT_NEAR(w.truth(i), v(i), 1e-12) << walk.state_name(i);
  }
  // The RMS of V_0 = 0.5 by hand: sqrt((1/9 + 1/36 + 0 + 1/36 + 1/9) / 5) = sqrt(1/18).
  EXPECT_NEAR(rms_error(walk, w.td.front(), w.truth), std::sqrt(1.0 / 18.0), 1e-12);
}

TEST(LessonTdRandomWalk, NineteenStateValuesAndTheirRms) {
  // S&B Figure 7.2: v(i) = i/10 − 1 on the 19-state walk. From V_0 = 0 the RMS is
  // sqrt(Σ_{j=−9..9} (j/10)² / 19) = sqrt(5.7 / 19) = sqrt(0.3); with a step size of 1e-9 the
  // estimates barely move, so Figure 7.2's measure must be that number.
  const Eigen::VectorXd v = solve_uniform_policy(mdp::random_walk_19(), 1.0);
  for (State i = 1; i <= 19; ++i) EXPECT_NEAR(v(i), i / 10.0 - 1.0, 1e-12);
  const AlphaSweep sweep = n_step_figure({.ns = {1}, .alphas = {1e-9}, .runs = 2});
  EXPECT_NEAR(sweep.rms[0][0], std::sqrt(0.3), 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Example 6.2 (left)

TEST(LessonTdExample62, SnapshotsAfterTheBooksEpisodeCounts) {
  EXPECT_EQ(walk_snapshots({}).episodes, (std::vector<int>{0, 1, 10, 100}));
  EXPECT_EQ(walk_snapshots({.episodes = 30}).episodes, (std::vector<int>{0, 1, 10, 30}));
  EXPECT_EQ(walk_snapshots({.episodes = 1}).episodes, (std::vector<int>{0, 1}));
}

TEST(LessonTdExample62, TheFirstEpisodeByHand) {
  // From V = 0.5 everywhere with α = 0.1 and γ = 1, the first episode:
  //   TD(0): every TD error is 0 + 0.5 − 0.5 = 0 except on the exit step, so only A (left exit,
  //          target 0) or E (right exit, target 1) moves, to 0.45 or 0.55.
  //   MC:    every return is the exit reward G, so a state visited k times ends at
  //          G + (0.5 − G)·0.9^k.
  for (const std::uint64_t seed : {1, 2, 3, 4}) {
    mdp::Episode first;
    int td_updates = 0;
    int mc_updates = 0;
    const WalkSnapshots w =
        walk_snapshots({.episodes = 1, .seed = seed},
                       {.on_episode =
                            [&](int, const mdp::Episode& ep, std::span<const tabular::Update> td,
                                std::span<const tabular::Update> mc) {
                              first = ep;
                              td_updates = static_cast<int>(td.size());
                              mc_updates = static_cast<int>(mc.size());
                            },
                        .on_snapshot = {}});
    ASSERT_TRUE(first.terminated);
    EXPECT_EQ(td_updates, first.length());
    EXPECT_EQ(mc_updates, first.length());  // every visit
    const bool right = first.final_state == 6;
    const double g = right ? 1.0 : 0.0;
    for (State x = 1; x <= 5; ++x) {
      EXPECT_EQ(w.td[0](x), 0.5);
      EXPECT_EQ(w.mc[0](x), 0.5);
      const double td = (right && x == 5) ? 0.55 : (!right && x == 1) ? 0.45 : 0.5;
      EXPECT_NEAR(w.td[1](x), td, 1e-12) << "seed " << seed << " state " << x;
      const auto k = std::count(first.states.begin(), first.states.end(), x);
      EXPECT_NEAR(w.mc[1](x), g + (0.5 - g) * std::pow(0.9, static_cast<double>(k)), 1e-12)
          << "seed " << seed << " state " << x;
    }
  }
}

TEST(LessonTdExample62, TdAfterHundredEpisodesIsNearTheTrueValues) {
  // Example 6.2 (left): after 100 episodes TD(0) with α = 0.1 is close to 1/6 ... 5/6 and keeps
  // fluctuating about them. Over 50 seeds each state's estimate has a standard deviation of
  // 0.04-0.07, so the mean over seeds has a standard error below 0.01 and a band of ±0.06 is 6
  // of them. A single run's RMS has a standard deviation of about 0.03; the mean of 50 about
  // 0.004; here it is about 0.05, the level of the α = 0.1 curve of Example 6.2 (right).
  constexpr int kSeeds = 50;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(7);
  double rms = 0.0;
  const mdp::FiniteMdp walk = mdp::random_walk();
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const WalkSnapshots w = walk_snapshots({.seed = seed});
    ASSERT_EQ(w.episodes.back(), 100);
    mean += w.td.back() / kSeeds;
    rms += rms_error(walk, w.td.back(), w.truth) / kSeeds;
  }
  for (State i = 1; i <= 5; ++i) EXPECT_NEAR(mean(i), i / 6.0, 0.06) << walk.state_name(i);
  EXPECT_GT(rms, 0.025);  // constant α: still noisy (S&B Exercise 6.3)
  EXPECT_LT(rms, 0.08);
}

// ---------------------------------------------------------------------------------------------
// Example 6.2 (right)

TEST(LessonTdExample62, TdBelowMcAfterHundredEpisodes) {
  // The book's seven curves, 300 runs: a point of a curve has a standard error of about 0.002,
  // and the gap between the worst TD curve (α = 0.15, about 0.07) and the best MC curve (about
  // 0.085) over episodes 91-100 is several of them.
  const std::vector<RmsCurve> curves = rms_curves({.runs = 300});
  ASSERT_EQ(curves.size(), 7u);
  double worst_td = 0.0;
  double best_mc = 1.0;
  for (const RmsCurve& c : curves) {
    ASSERT_EQ(c.rms.size(), 101u);
    EXPECT_NEAR(c.rms[0], std::sqrt(1.0 / 18.0), 1e-12) << c.name;  // V_0 = 0.5, by hand
    const double late = mean_of(c.rms, 91, 101);
    if (c.learner.method == WalkMethod::Td) {
      worst_td = std::max(worst_td, late);
    } else {
      best_mc = std::min(best_mc, late);
    }
  }
  EXPECT_EQ(curves[0].name, "TD alpha=0.05");
  EXPECT_EQ(curves[3].name, "MC alpha=0.01");
  EXPECT_LT(worst_td, best_mc - 0.005);
  // TD α = 0.05 is the lowest curve after 100 episodes, at 0.035-0.04 here.
  EXPECT_GT(curves[0].rms[100], 0.02);
  EXPECT_LT(curves[0].rms[100], 0.07);
  // MC learns slowly: none is below 0.07 after 100 episodes (0.08-0.11 here).
  EXPECT_GT(best_mc, 0.07);
}

TEST(LessonTdExample62, TdWithTheLargestStepSizeRisesAgain) {
  // Example 6.2 (right): TD α = 0.15 reaches its lowest error early and then rises to the level
  // of its constant-α noise. 1000 runs: each point has a standard error of about 0.001, the
  // rise is about 0.01.
  const RmsCurve c = rms_curves({.learners = {{WalkMethod::Td, 0.15}}, .runs = 1000}).front();
  const auto lowest = std::min_element(c.rms.begin(), c.rms.end());
  EXPECT_LT(lowest - c.rms.begin(), 50);
  EXPECT_LT(*lowest, mean_of(c.rms, 91, 101) - 0.005);
}

// ---------------------------------------------------------------------------------------------
// Figure 6.2

TEST(LessonTdFigure62, BatchTdBelowBatchMc) {
  // Figure 6.2: batch TD stays below batch MC; after 100 episodes they are at about 0.04 and
  // 0.06 here. 50 runs: the means over episodes 91-100 have standard errors of about 0.003, so
  // the bands are wide and still separate the methods.
  const BatchFigure b = batch_figure({.runs = 50});
  ASSERT_EQ(b.td_rms.size(), 100u);
  ASSERT_EQ(b.mc_rms.size(), 100u);
  EXPECT_EQ(b.alpha, 0.001);
  const double td = mean_of(b.td_rms, 90, 100);
  const double mc = mean_of(b.mc_rms, 90, 100);
  EXPECT_LT(td, mc - 0.01);
  EXPECT_GT(td, 0.01);
  EXPECT_LT(td, 0.07);
  EXPECT_GT(mc, 0.03);
  EXPECT_LT(mc, 0.1);
  // The batch is replayed until it converges: many sweeps per episode (1/α is 1000).
  EXPECT_GT(b.td_sweeps, 100.0);
  EXPECT_GT(b.mc_sweeps, 100.0);
}

TEST(LessonTdFigure62, TheStepSizeShrinksForLongBatches) {
  // α·N(s) < 1: with 200 episodes α = 1/(10·200); the figure stops at 250 episodes.
  EXPECT_EQ(batch_figure({.runs = 1, .episodes = 200}).alpha, 1.0 / 2000.0);
  EXPECT_EQ(batch_figure({.runs = 1, .episodes = 300}).td_rms.size(),
            static_cast<std::size_t>(kMaxBatchEpisodes));
}

// ---------------------------------------------------------------------------------------------
// Figures 7.2 and 12.6

TEST(LessonTdFigure72, AnIntermediateNIsBest) {
  // Figure 7.2: an intermediate n is best (here n = 4, about 0.26 at α ≈ 0.4), n = 1 needs a
  // large α and stays near 0.35, n = 512 behaves like MC: only small α work and its best is far
  // higher. 50 runs of 10 episodes: each point's standard error is about 0.01; the gaps seen
  // over seeds (0.08 to n = 1, 0.045 to n = 16, 0.3 to n = 512) exceed the margins asserted by
  // 2.5 standard errors or more.
  const AlphaSweep s =
      n_step_figure({.ns = {1, 4, 8, 16, 512}, .alphas = alpha_grid(10), .runs = 50});
  ASSERT_EQ(s.names, (std::vector<std::string>{"n=1", "n=4", "n=8", "n=16", "n=512"}));
  const double intermediate = std::min(s.best(1).second, s.best(2).second);
  EXPECT_LT(intermediate, s.best(0).second - 0.05);
  EXPECT_LT(intermediate, s.best(3).second - 0.02);
  EXPECT_LT(intermediate, s.best(4).second - 0.15);
  EXPECT_GT(s.best(1).second, 0.22);
  EXPECT_LT(s.best(1).second, 0.31);
  // Larger n, smaller best α.
  EXPECT_GE(s.best(0).first, 0.6);
  EXPECT_LE(s.best(4).first, 0.2);
}

TEST(LessonTdFigure126, AnIntermediateLambdaIsBest) {
  // Figure 12.6: TD(λ) with accumulating traces does best at intermediate λ (here about 0.26 at
  // λ = 0.8, α ≈ 0.3), λ = 0 is TD(0) (≈ 0.35, as n = 1), and λ = 1 only tolerates tiny α. 30
  // runs: each point's standard error is about 0.01; the gaps seen over seeds (0.07 to λ = 0,
  // 0.35 to λ = 1) exceed the margins asserted by 3 standard errors or more.
  const LambdaFigure f =
      td_lambda_figure({.lambdas = {0.0, 0.4, 0.8, 1.0}, .alphas = alpha_grid(20), .runs = 30});
  const AlphaSweep& acc = f.accumulating;
  ASSERT_EQ(acc.names, (std::vector<std::string>{"l=0", "l=0.4", "l=0.8", "l=1"}));
  const double intermediate = std::min(acc.best(1).second, acc.best(2).second);
  EXPECT_LT(intermediate, acc.best(0).second - 0.04);
  EXPECT_LT(intermediate, acc.best(3).second - 0.1);
  EXPECT_EQ(acc.best(3).first, 0.05);  // λ = 1: the smallest α of the grid
  // λ = 0 has one trace, 1 on the current state, either way: the two kinds are the same TD(0).
  EXPECT_EQ(f.accumulating.rms[0], f.replacing.rms[0]);
  // Near λ = 1 replacing traces do better (S&B §12.3).
  EXPECT_LT(f.replacing.best(3).second, acc.best(3).second - 0.1);
}

TEST(LessonTdFigures, BestPicksTheLowestError) {
  const AlphaSweep s{.names = {"a"}, .alphas = {0.1, 0.2, 0.3, 0.4}, .rms = {{0.5, 0.3, 0.3, 0.4}}};
  EXPECT_EQ(s.best(0), (std::pair<double, double>{0.2, 0.3}));
  EXPECT_EQ(alpha_grid(4), (std::vector<double>{0.25, 0.5, 0.75, 1.0}));
}

// ---------------------------------------------------------------------------------------------
// The gridworld of Example 4.1

TEST(LessonTdGridworld, ExactValuesAreFigure41s) {
  // S&B Figure 4.1, k = ∞, row by row.
  const std::vector<double> book = {0,   -14, -20, -22, -14, -18, -20, -20,
                                    -20, -20, -18, -14, -22, -20, -14, 0};
  const GridProblem p = grid_problem(mdp::small_gridworld_4_1(), 1.0, 1.0);
  const Eigen::VectorXd v = solve_uniform_policy(p.mdp, 1.0);
  const mdp::GridLayout& grid = *p.mdp.grid();
  for (int cell = 0; cell < 16; ++cell) {
    const State s = grid.cell_state[static_cast<std::size_t>(cell)];
    ASSERT_GE(s, 0);
    EXPECT_NEAR(v(s), book[static_cast<std::size_t>(cell)], 1e-9) << "cell " << cell;
    EXPECT_NEAR(p.truth(s), v(s), 1e-9) << "cell " << cell;
  }
  EXPECT_EQ(p.policy_name, "The equiprobable random policy");
}

TEST(LessonTdGridworld, TheGreedyPolicyOnQStarTakesTheShortestWay) {
  // ε = 0: v(s) = −(steps to the nearer corner G), counted by hand on the 4×4 grid.
  const GridProblem p = grid_problem(mdp::small_gridworld_4_1(), 1.0, 0.0);
  const mdp::GridLayout& grid = *p.mdp.grid();
  for (int cell = 0; cell < 16; ++cell) {
    const int r = cell / 4;
    const int c = cell % 4;
    const int steps = std::min(r + c, (3 - r) + (3 - c));
    EXPECT_NEAR(p.truth(grid.cell_state[static_cast<std::size_t>(cell)]), -steps, 1e-9);
  }
}

TEST(LessonTdGridworld, TdAndMcApproachTheExactValues) {
  // The lesson's 5000 episodes of the random policy from V_0 = 0 (errors up to 22 at the
  // start). Over seeds 1-5 the largest error of a state is 0.7-1.6 for TD(0) (α = 0.01 keeps a
  // noise of that size) and 0.7-1.2 for MC (first visits of about 20 steps' returns, thousands of
  // them per state); the mean error is below 1 for both. The bands leave a margin of about 1.
  const GridProblem p = grid_problem(mdp::small_gridworld_4_1(), 1.0, 1.0);
  const Eigen::VectorXd truth = solve_uniform_policy(p.mdp, 1.0);
  const GridPrediction g = grid_prediction(p, {});
  EXPECT_EQ(g.truncated, 0);
  double td_max = 0.0;
  double mc_max = 0.0;
  double td_sum = 0.0;
  double mc_sum = 0.0;
  int states = 0;
  for (State s = 0; s < p.mdp.num_states(); ++s) {
    if (p.mdp.is_terminal(s)) continue;
    EXPECT_TRUE(g.visited[static_cast<std::size_t>(s)]);
    td_max = std::max(td_max, std::abs(g.td(s) - truth(s)));
    mc_max = std::max(mc_max, std::abs(g.mc(s) - truth(s)));
    td_sum += std::abs(g.td(s) - truth(s));
    mc_sum += std::abs(g.mc(s) - truth(s));
    ++states;
  }
  ASSERT_EQ(states, 14);
  EXPECT_LT(td_max, 2.5);
  EXPECT_LT(mc_max, 2.5);
  EXPECT_LT(td_sum / states, 1.5);
  EXPECT_LT(mc_sum / states, 1.5);
}

// ---------------------------------------------------------------------------------------------
// Threads

TEST(LessonTdThreads, TheSameOnOneAndTwoThreads) {
  const RmsCurveSettings curves{
      .learners = {{WalkMethod::Td, 0.1}, {WalkMethod::Mc, 0.02}}, .runs = 5, .episodes = 20};
  RmsCurveSettings curves1 = curves;
  curves1.threads = 1;
  const std::vector<RmsCurve> a = rms_curves(curves);
  const std::vector<RmsCurve> b = rms_curves(curves1);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].rms, b[i].rms);

  const BatchSettings batch{.runs = 3, .episodes = 10};
  BatchSettings batch1 = batch;
  batch1.threads = 1;
  const BatchFigure x = batch_figure(batch);
  const BatchFigure y = batch_figure(batch1);
  EXPECT_EQ(x.td_rms, y.td_rms);
  EXPECT_EQ(x.mc_rms, y.mc_rms);
  EXPECT_EQ(x.td_sweeps, y.td_sweeps);

  const NStepSettings n_step{.ns = {1, 8}, .alphas = alpha_grid(4), .runs = 5};
  NStepSettings n_step1 = n_step;
  n_step1.threads = 1;
  EXPECT_EQ(n_step_figure(n_step).rms, n_step_figure(n_step1).rms);

  const LambdaSettings lambda{.lambdas = {0.4}, .alphas = alpha_grid(4), .runs = 5};
  LambdaSettings lambda1 = lambda;
  lambda1.threads = 1;
  const LambdaFigure l2 = td_lambda_figure(lambda);
  const LambdaFigure l1 = td_lambda_figure(lambda1);
  EXPECT_EQ(l2.accumulating.rms, l1.accumulating.rms);
  EXPECT_EQ(l2.replacing.rms, l1.replacing.rms);
}

}  // namespace
}  // namespace rl::lessons
