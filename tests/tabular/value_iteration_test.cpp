#include "tabular/value_iteration.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/random_mdp.hpp"
#include "tabular/policy_evaluation.hpp"

namespace rl::tabular {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(ValueIteration, Gridworld35OptimalValuesOfFigure35) {
  const auto mdp = mdp::sutton_barto_gridworld_3_5();
  const ValueIterationResult r = value_iteration(mdp, {.gamma = 0.9, .theta = 1e-12});
  ASSERT_TRUE(r.converged);
  // PROBLEMS.md: v*(A) = 10 / (1 − 0.9⁵) = 24.4194 (A: +10, then 4 steps back up to A);
  // v*(0,0) = 21.9775 (4 decimals in the book).
  EXPECT_NEAR(r.values[1], 10.0 / (1.0 - std::pow(0.9, 5)), 1e-9);
  EXPECT_NEAR(r.values[0], 21.9775, 5e-5);
  // Fig 3.5's π*: in A and B every action is optimal; from (0,0) only "right" (towards A).
  EXPECT_THAT(r.optimal_actions[1], ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(r.optimal_actions[3], ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(r.optimal_actions[0], ElementsAre(3));
  // Bottom-left (4,0): up and right both lead back towards A in 4 steps (Fig 3.5 shows ↑→).
  EXPECT_THAT(r.optimal_actions[20], ElementsAre(0, 3));
}

TEST(ValueIteration, MatchesBruteForceOverAllDeterministicPolicies) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto mdp = testing::random_test_mdp(6, 2, seed, 1);  // 2^5 = 32 policies
    const Eigen::VectorXd best = testing::brute_force_optimal_values(mdp, 0.8);
    for (SweepMode mode : {SweepMode::Synchronous, SweepMode::InPlace}) {
      const ValueIterationResult r =
          value_iteration(mdp, {.gamma = 0.8, .theta = 1e-13, .mode = mode});
      // ‖v − v*‖ ≤ γθ/(1−γ) = 4e-13.
      EXPECT_LT((r.values - best).lpNorm<Eigen::Infinity>(), 1e-11) << seed;
    }
  }
}

TEST(ValueIteration, BellmanBackupIsAGammaContraction) {
  // ‖Bu − Bv‖∞ ≤ γ ‖u − v‖∞ for any u, v: random models (the catalogue's generator and ours),
  // random vectors, several γ.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto mdp = seed % 2 == 0 ? testing::random_test_mdp(40, 3, seed, 3)
                                   : mdp::random_mdp({.states = 50,
                                                      .actions = 3,
                                                      .branching = 4,
                                                      .seed = seed,
                                                      .terminal_fraction = 0.1});
    Rng rng = make_rng(seed, 99);
    Values u(mdp.num_states()), v(mdp.num_states());
    for (State s = 0; s < mdp.num_states(); ++s) {
      u[s] = mdp.is_terminal(s) ? 0.0 : 20.0 * uniform01(rng) - 10.0;
      v[s] = mdp.is_terminal(s) ? 0.0 : 20.0 * uniform01(rng) - 10.0;
    }
    for (double gamma : {0.0, 0.5, 0.9, 0.99}) {
      const double lhs =
          (bellman_optimality_backup(mdp, u, gamma) - bellman_optimality_backup(mdp, v, gamma))
              .lpNorm<Eigen::Infinity>();
      EXPECT_LE(lhs, gamma * (u - v).lpNorm<Eigen::Infinity>() + 1e-12) << seed << " " << gamma;
    }
  }
}

TEST(ValueIteration, BellmanBackupByHand) {
  // (Bv)(0) = max(1 + 0.5·4, 2 + 0.5·0) = 3: the terminal successor counts 0, whatever v holds.
  const auto mdp = testing::two_state_model();
  Values v(2);
  v << 4.0, 100.0;
  const Values bv = bellman_optimality_backup(mdp, v, 0.5);
  EXPECT_DOUBLE_EQ(bv[0], 3.0);
  EXPECT_DOUBLE_EQ(bv[1], 0.0);
  // The same on a deterministic model packed without probabilities (Example 4.1): from v = −1
  // everywhere but at the corners, (1,1) gets −1 + (−1) = −2 and (0,1) gets −1 + 0 = −1.
  const auto grid = mdp::small_gridworld_4_1();
  Values u = Values::Constant(16, -1.0);
  const Values bu = bellman_optimality_backup(grid, u, 1.0);
  EXPECT_DOUBLE_EQ(bu[5], -2.0);
  EXPECT_DOUBLE_EQ(bu[1], -1.0);
  EXPECT_DOUBLE_EQ(bu[0], 0.0);
}

TEST(ValueIteration, EpsilonBoundGivesAnEpsilonOptimalPolicy) {
  EXPECT_DOUBLE_EQ(theta_for_epsilon(0.01, 0.9), 0.01 * 0.1 / 1.8);
  EXPECT_TRUE(std::isinf(theta_for_epsilon(0.01, 0.0)));
  EXPECT_THROW(theta_for_epsilon(0.01, 1.0), InvalidOption);
  EXPECT_THROW(theta_for_epsilon(0.0, 0.9), InvalidOption);
  // Stop at θ = ε(1−γ)/2γ: the values are within ε/2 of v* and the greedy policy is ε-optimal
  // (v* from a very tight run; v of the greedy policy by the exact solve).
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto mdp = testing::random_test_mdp(40, 3, seed);
    const double gamma = 0.95;
    const double epsilon = 0.05;
    const ValueIterationResult loose =
        value_iteration(mdp, {.gamma = gamma, .theta = theta_for_epsilon(epsilon, gamma)});
    const ValueIterationResult tight = value_iteration(mdp, {.gamma = gamma, .theta = 1e-13});
    EXPECT_LT((loose.values - tight.values).lpNorm<Eigen::Infinity>(), epsilon / 2);
    const Values greedy_values = evaluate_policy_exact(mdp, loose.policy, gamma);
    EXPECT_GT((greedy_values - tight.values).minCoeff(), -epsilon);
  }
}

TEST(ValueIteration, TwoThreadsGiveIdenticalResults) {
  const auto mdp = mdp::random_mdp({.states = 2000, .actions = 4, .branching = 5, .seed = 3});
  const ValueIterationResult one = value_iteration(mdp, {.gamma = 0.9, .theta = 1e-8});
  const ValueIterationResult two =
      value_iteration(mdp, {.gamma = 0.9, .theta = 1e-8, .threads = 2});
  EXPECT_EQ(one.sweeps, two.sweeps);
  EXPECT_EQ(one.residuals, two.residuals);
  EXPECT_TRUE(one.values == two.values);  // bit for bit
  EXPECT_EQ(one.optimal_actions, two.optimal_actions);
}

TEST(ValueIteration, OpenGridworldSynchronousSweepCount) {
  // Deterministic shortest path with −1 a step: after k synchronous sweeps from 0 a state at
  // distance d has its final value once k ≥ d, so with the farthest state at 2(N−1) the last
  // change happens in sweep 2(N−1) and sweep 2N−1 is the first with Δ = 0 (199 sweeps for
  // N = 100, as AI-Toolbox's ValueIteration also takes).
  const auto mdp = mdp::open_gridworld(20);
  const ValueIterationResult r = value_iteration(mdp, {.gamma = 0.99, .theta = 1e-6});
  EXPECT_EQ(r.sweeps, 39);
  EXPECT_EQ(r.delta, 0.0);
  // v(r,c) = −(1 − γ^d)/(1 − γ), d = |19 − r| + |19 − c|.
  for (int row = 0; row < 20; ++row) {
    for (int col = 0; col < 20; ++col) {
      const int d = (19 - row) + (19 - col);
      EXPECT_NEAR(r.values[20 * row + col], -(1.0 - std::pow(0.99, d)) / 0.01, 1e-9);
    }
  }
}

TEST(ValueIteration, InPlaceBackwardsFromTheGoalSolvesAShortestPathInOneSweep) {
  const auto mdp = mdp::open_gridworld(30);
  EXPECT_NEAR(lower_bound_values(mdp, 0.99)[0], -100.0, 1e-12);  // −1 / (1 − 0.99)
  const ValueIterationResult r = value_iteration(mdp, {.gamma = 0.99,
                                                       .theta = 1e-9,
                                                       .mode = SweepMode::InPlace,
                                                       .order = StateOrder::BackwardFromTerminals,
                                                       .initial = InitialValues::LowerBound});
  EXPECT_EQ(r.sweeps, 2);  // one sweep to solve, one to see that nothing changes
  EXPECT_EQ(r.residuals[1], 0.0);
  for (int row = 0; row < 30; ++row) {
    for (int col = 0; col < 30; ++col) {
      const int d = (29 - row) + (29 - col);
      EXPECT_NEAR(r.values[30 * row + col], -(1.0 - std::pow(0.99, d)) / 0.01, 1e-9);
    }
  }
  // From V₀ = 0 (optimistic: 0 > v*) the same order does not help: unsolved neighbours look
  // better than the solved one, and the values fall by one step a sweep as in the synchronous
  // case (2N − 1 sweeps).
  const ValueIterationResult zero =
      value_iteration(mdp, {.gamma = 0.99,
                            .theta = 1e-9,
                            .mode = SweepMode::InPlace,
                            .order = StateOrder::BackwardFromTerminals});
  EXPECT_EQ(zero.sweeps, 59);
  EXPECT_THROW(value_iteration(mdp, {.gamma = 1.0, .initial = InitialValues::LowerBound}),
               InvalidOption);
  // The corner (0,0) may go down or right; both are optimal.
  EXPECT_THAT(r.optimal_actions[0], ElementsAre(1, 3));
}

TEST(ValueIteration, MaxRewardStartAndObserver) {
  // V₀(s) = max_a r(s,a): 2 in state 0 of the two-state model (go: +2 vs stay: +1).
  const auto mdp = testing::two_state_model();
  EXPECT_DOUBLE_EQ(max_reward_values(mdp)[0], 2.0);
  std::vector<double> seen;
  const ValueIterationResult r =
      value_iteration(mdp, {.gamma = 0.5, .theta = 1e-12, .initial = InitialValues::MaxReward},
                      [&](const SweepInfo& info) { seen.push_back(info.values[0]); });
  // v* = max(1 + 0.5 v, 2) = 2 (staying is worth 1/(1−0.5) = 2 too): a tie. From V₀ = 2 the
  // first sweep already changes nothing.
  EXPECT_EQ(r.sweeps, 1);
  EXPECT_THAT(seen, ElementsAre(2.0));
  EXPECT_THAT(r.optimal_actions[0], ElementsAre(0, 1));
  // From V₀ = 0: v₁ = 2, v₂ = max(1 + 1, 2) = 2.
  const ValueIterationResult z = value_iteration(mdp, {.gamma = 0.5, .theta = 1e-12});
  EXPECT_EQ(z.sweeps, 2);
}

TEST(ValueIteration, DivergenceIsReportedNotAnEndlessLoop) {
  // Example 3.5 with γ = 1 is continuing with positive rewards: v grows without bound.
  const auto mdp = mdp::sutton_barto_gridworld_3_5();
  const ValueIterationResult r = value_iteration(mdp, {.gamma = 1.0, .max_sweeps = 500});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.sweeps, 500);
  EXPECT_GT(r.values[1], 900.0);  // +10 every 5 steps: about 2 a sweep
}

TEST(ValueIteration, StepByStepClassMatchesTheFunction) {
  const auto mdp = mdp::small_gridworld_4_1();
  ValueIteration vi(mdp, {.gamma = 1.0});
  EXPECT_EQ(vi.backups_per_sweep(), 14 * 4);
  EXPECT_DOUBLE_EQ(vi.sweep(), 1.0);  // 0 → −1 everywhere
  EXPECT_DOUBLE_EQ(vi.sweep(), 1.0);  // → −2 away from the corners
  EXPECT_DOUBLE_EQ(vi.sweep(), 1.0);  // → −3 at (0,3) (1,2) (2,1) (3,0), the farthest cells
  EXPECT_DOUBLE_EQ(vi.sweep(), 0.0);
  EXPECT_EQ(vi.sweeps(), 4);
  EXPECT_DOUBLE_EQ(vi.values()[3], -3.0);  // (0,3): 3 steps to a corner
  EXPECT_DOUBLE_EQ(vi.values()[5], -2.0);
}

TEST(ValueIteration, BadOptionsNameTheOptionAndRange) {
  const auto mdp = mdp::small_gridworld_4_1();
  try {
    value_iteration(mdp, {.threads = 300});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(), HasSubstr("ValueIterationOptions.threads = 300"));
    EXPECT_THAT(e.what(), HasSubstr("[1, 256]"));
  }
  EXPECT_THROW(value_iteration(mdp, {.gamma = -0.5}), InvalidOption);
  EXPECT_THROW(value_iteration(mdp, {.theta = std::nan("")}), InvalidOption);
  EXPECT_THROW(value_iteration(mdp, {.max_sweeps = -3}), InvalidOption);
  EXPECT_THROW(value_iteration(mdp, {.tie_tolerance = -1}), InvalidOption);
  EXPECT_THROW(value_iteration(mdp, {.mode = SweepMode::InPlace, .threads = 2}), InvalidOption);
  EXPECT_THROW(value_iteration(mdp, {}, Values(Values::Zero(5))), InvalidModel);
}

}  // namespace
}  // namespace rl::tabular
