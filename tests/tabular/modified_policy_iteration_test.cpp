#include "tabular/modified_policy_iteration.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/policy_iteration.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

TEST(ModifiedPolicyIteration, OneSweepIsValueIteration) {
  // k = 1: each round is exactly one optimality backup, so the residuals and values are those
  // of synchronous value iteration.
  const auto mdp = testing::random_test_mdp(50, 3, 11, 3);
  const ModifiedPolicyIterationResult m =
      modified_policy_iteration(mdp, {.gamma = 0.9, .sweeps = 1, .theta = 1e-10});
  const ValueIterationResult v = value_iteration(mdp, {.gamma = 0.9, .theta = 1e-10});
  ASSERT_TRUE(m.converged);
  ASSERT_EQ(m.residuals.size(), v.residuals.size());
  for (std::size_t i = 0; i < v.residuals.size(); ++i) {
    EXPECT_NEAR(m.residuals[i], v.residuals[i], 1e-12) << i;
  }
  EXPECT_LT((m.values - v.values).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(m.sweeps, v.sweeps);
}

TEST(ModifiedPolicyIteration, ConvergesToTheExactOptimumForEveryK) {
  const auto mdp = testing::random_test_mdp(60, 4, 5, 4);
  const PolicyIterationResult exact = policy_iteration(mdp, {.gamma = 0.95});
  int previous_rounds = 1 << 30;
  for (int k : {1, 3, 10, 50}) {
    const ModifiedPolicyIterationResult m =
        modified_policy_iteration(mdp, {.gamma = 0.95, .sweeps = k, .theta = 1e-11});
    ASSERT_TRUE(m.converged) << k;
    // Residual < θ gives ‖v − v*‖ ≤ γθ/(1−γ) ≈ 2e-10 (the same bound as value iteration).
    EXPECT_LT((m.values - exact.values).lpNorm<Eigen::Infinity>(), 1e-8) << k;
    EXPECT_EQ(m.optimal_actions, exact.optimal_actions) << k;
    // More evaluation per round: fewer rounds (improvements).
    EXPECT_LE(m.iterations, previous_rounds) << k;
    previous_rounds = m.iterations;
  }
}

TEST(ModifiedPolicyIteration, SmallGridworldAndObserver) {
  const auto mdp = mdp::small_gridworld_4_1();
  int sweeps_seen = 0;
  const ModifiedPolicyIterationResult m = modified_policy_iteration(
      mdp, {.gamma = 1.0, .sweeps = 3, .theta = 1e-9}, [&](const SweepInfo&) { ++sweeps_seen; });
  ASSERT_TRUE(m.converged);
  EXPECT_EQ(sweeps_seen, m.sweeps);
  EXPECT_DOUBLE_EQ(m.values[3], -3.0);  // (0,3): 3 steps from a corner
  EXPECT_DOUBLE_EQ(m.values[5], -2.0);
}

TEST(ModifiedPolicyIteration, BadOptions) {
  const auto mdp = mdp::small_gridworld_4_1();
  EXPECT_THROW(modified_policy_iteration(mdp, {.sweeps = 0}), InvalidOption);
  EXPECT_THROW(modified_policy_iteration(mdp, {.gamma = 1.01}), InvalidOption);
  EXPECT_THROW(modified_policy_iteration(mdp, {.theta = -1}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
