// lesson-pg's sections against the book (S&B Example 13.1, Figures 13.1 and 13.2), the PPO
// paper's clipped objective, and hand-computed summaries of training runs.
#include "lessons/lesson_pg.hpp"

#include <array>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace rl::lessons {
namespace {

// v(start) of the short corridor from its three Bellman equations, solved as a linear system:
// the start S (right → M, left → S), the middle M with switched actions (right → S, left → R),
// R (right → the goal, left → M), reward −1 a step, p = π(right) everywhere.
double corridor_by_linear_solve(double p) {
  Eigen::Matrix3d a;
  a << p, -p, 0.0,           // v_S = −1 + p v_M + (1 − p) v_S
      -p, 1.0, -(1.0 - p),   // v_M = −1 + p v_S + (1 − p) v_R
      0.0, -(1.0 - p), 1.0;  // v_R = −1 + (1 − p) v_M
  return a.colPivHouseholderQr().solve(Eigen::Vector3d::Constant(-1.0))(0);
}

TEST(LessonPgCorridor, StartValueSolvesTheBellmanEquations) {
  const CorridorFigure f = corridor_figure(50, 2, 1);
  ASSERT_EQ(f.p.size(), 99U);
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    EXPECT_NEAR(f.v[i], corridor_by_linear_solve(f.p[i]), 1e-9) << "p = " << f.p[i];
  }
  // Example 13.1: the ε-greedy policies (ε = 0.1) are worth about −82 and −44; the best
  // stochastic policy, about 0.59 right, is worth about −11.6.
  ASSERT_EQ(f.policies.size(), 3U);
  EXPECT_NEAR(f.policies[0].v, -82.1, 0.05);
  EXPECT_NEAR(f.policies[1].v, -44.2, 0.05);
  // The optimum by a search over p in steps of 10⁻⁵ on the linear solve.
  double best_p = 0.0;
  double best_v = -1e300;
  for (int i = 1; i < 100'000; ++i) {
    const double v = corridor_by_linear_solve(i / 100'000.0);
    if (v > best_v) {
      best_v = v;
      best_p = i / 100'000.0;
    }
  }
  EXPECT_NEAR(f.policies[2].p, best_p, 2e-5);
  EXPECT_NEAR(f.policies[2].v, best_v, 1e-6);
  EXPECT_NEAR(f.policies[2].v, -11.66, 0.01);
  ASSERT_EQ(f.optimum.size(), 50U);
  EXPECT_DOUBLE_EQ(f.optimum.front(), f.policies[2].v);
}

TEST(LessonPgCorridor, BaselineLearnsFasterAsInFigure132) {
  // 20 runs of 300 episodes. Both start at π(right) = 0.05 (v = −82); the baseline's larger step
  // size brings it close to v* within a few dozen episodes, REINFORCE at 2^-13 needs hundreds
  // (Figure 13.2). The gap between the two means over all episodes is tens of units, far above
  // the ~2 units of standard error of a mean over 20 runs × 300 episodes.
  const CorridorFigure f = corridor_figure(300, 20, 3);
  ASSERT_EQ(f.figure_13_1.size(), 3U);
  for (const deep::LearningCurve& c : f.figure_13_1) EXPECT_EQ(c.mean_return.size(), 300U);
  ASSERT_EQ(f.figure_13_2.size(), 2U);
  const auto mean = [](const std::vector<double>& y) {
    return std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  };
  const double with = mean(f.figure_13_2[0].mean_return);
  const double without = mean(f.figure_13_2[1].mean_return);
  EXPECT_GT(with, without + 10.0);
  // No policy does better than v* on average: a mean of 6,000 returns with a standard deviation
  // of about 10 near the optimum lies within 1 of its expectation.
  EXPECT_LT(with, f.policies[2].v + 1.0);
}

TEST(LessonPgClip, ObjectiveAndGradientAreThePaperHandValues) {
  // L^CLIP(r) = min(r A, clip(r, 1 − ε, 1 + ε) A), ε = 0.2 (PPO paper, eq. 7 and Figure 1).
  const ClipFigure f = clip_figure(0.2);
  ASSERT_EQ(f.ratio.size(), 201U);
  EXPECT_DOUBLE_EQ(f.plus[150], 1.2);    // r = 1.5, A = +1: clipped at 1 + ε
  EXPECT_DOUBLE_EQ(f.plus[50], 0.5);     // r = 0.5, A = +1: the unclipped r A
  EXPECT_DOUBLE_EQ(f.minus[50], -0.8);   // r = 0.5, A = −1: clipped at (1 − ε) A
  EXPECT_DOUBLE_EQ(f.minus[150], -1.5);  // r = 1.5, A = −1: the unclipped r A
  // The table: (r, A) → (L, dL/dr).
  const std::vector<std::array<double, 4>> expected = {
      {1.5, 1.0, 1.2, 0.0},   {1.1, 1.0, 1.1, 1.0},    {0.5, 1.0, 0.5, 1.0},
      {0.5, -1.0, -0.8, 0.0}, {0.9, -1.0, -0.9, -1.0}, {1.5, -1.0, -1.5, -1.0}};
  ASSERT_EQ(f.rows.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_DOUBLE_EQ(f.rows[i].ratio, expected[i][0]);
    EXPECT_DOUBLE_EQ(f.rows[i].advantage, expected[i][1]);
    EXPECT_NEAR(f.rows[i].objective, expected[i][2], 1e-12) << "row " << i;
    EXPECT_DOUBLE_EQ(f.rows[i].gradient, expected[i][3]) << "row " << i;
  }
}

// A run with the given test means, each epoch ending `episodes` training episodes.
cli::PolicyRun run_with_tests(const std::string& name, const std::vector<double>& tests,
                              int episodes, std::vector<double> returns) {
  cli::PolicyRun run;
  run.name = name;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    deep::EpochRecord e;
    e.epoch = static_cast<int>(i) + 1;
    e.train_episodes = episodes;
    e.test.mean_return = tests[i];
    run.result.epochs.push_back(e);
  }
  run.result.episode_returns = std::move(returns);
  return run;
}

TEST(LessonPgCartPole, EpisodesToSolveAndSpreadByHand) {
  // Tests of 100, 300, 480, 400 after 10 episodes each: first ≥ 475 at the third, 30 episodes.
  const cli::PolicyRun solved = run_with_tests("a", {100, 300, 480, 400}, 10, {1, 2, 3, 4, 6});
  EXPECT_EQ(episodes_to_solve(solved, 475.0), 30);
  EXPECT_EQ(episodes_to_solve(solved, 500.0), -1);
  // The last 4 returns 2, 3, 4, 6: mean 3.75, squared deviations 3.0625 + 0.5625 + 0.0625 +
  // 5.0625 = 8.75, population std √(8.75 / 4).
  EXPECT_DOUBLE_EQ(recent_spread(solved.result.episode_returns, 4), std::sqrt(8.75 / 4.0));
  EXPECT_TRUE(std::isnan(recent_spread({}, 4)));
  const BaselineRow row = baseline_row(solved, 475.0, 4);
  EXPECT_EQ(row.episodes_to_solve, 30);
  EXPECT_DOUBLE_EQ(row.mean, 3.75);

  // Over seeds: seed 1 solves and falls back (400 < 475 at the end), seed 2 never solves, seed 3
  // solves and stays.
  const std::vector<std::vector<cli::PolicyRun>> per_seed = {
      {solved},
      {run_with_tests("a", {100, 200}, 10, {1, 1})},
      {run_with_tests("a", {500, 490}, 10, {5, 7})}};
  const SeedSummary summary = summary_over_seeds(per_seed, 0, 475.0, 2);
  EXPECT_EQ(summary.name, "a");
  EXPECT_EQ(summary.solved, 2);
  EXPECT_EQ(summary.fell_back, 1);
  // The std of the last two returns: 1 (of 4, 6), 0 (of 1, 1), 1 (of 5, 7); mean 2/3.
  EXPECT_DOUBLE_EQ(summary.mean_spread, 2.0 / 3.0);
}

}  // namespace
}  // namespace rl::lessons
