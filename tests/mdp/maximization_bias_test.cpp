// The maximization-bias MDP (S&B Example 6.7): the model's structure and expected values, the
// environment's transitions, its N(−0.1, 1) rewards, and the Box–Muller normal.
#include "mdp/maximization_bias.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace rl::mdp {
namespace {

using namespace maximization_bias;

TEST(MaximizationBias, ModelStructureAndExpectedValues) {
  const FiniteMdp mdp = maximization_bias_model();
  EXPECT_EQ(mdp.num_states(), 3);
  EXPECT_EQ(mdp.num_actions(), 12);
  EXPECT_EQ(mdp.state_name(kA), "A");
  EXPECT_EQ(mdp.state_name(kB), "B");
  EXPECT_EQ(mdp.action_name(kLeft), "left");
  EXPECT_EQ(mdp.action_name(kFirstB), "b1");
  EXPECT_EQ(mdp.action_name(kFirstB + 9), "b10");
  EXPECT_TRUE(mdp.is_terminal(kEnd));
  EXPECT_EQ(mdp.legal_actions(kA).size(), 2u);
  EXPECT_EQ(mdp.legal_actions(kB).size(), 10u);
  EXPECT_FALSE(mdp.is_legal(kA, kFirstB));
  EXPECT_FALSE(mdp.is_legal(kB, kLeft));
  EXPECT_EQ(mdp.start_distribution()[kA], 1.0);
  EXPECT_EQ(mdp.outcomes(kA, kLeft)[0].next, kB);
  EXPECT_TRUE(mdp.outcomes(kA, kRight)[0].terminal);
  // q(A, left) = 0 + max_b r(B, b) = −0.1 < q(A, right) = 0.
  double v_b = -1e300;
  for (Action b : mdp.legal_actions(kB)) v_b = std::max(v_b, mdp.expected_reward(kB, b));
  EXPECT_DOUBLE_EQ(v_b, -0.1);
  EXPECT_DOUBLE_EQ(mdp.expected_reward(kA, kLeft) + v_b, -0.1);
  EXPECT_EQ(maximization_bias_model({.b_actions = 3}).num_actions(), 5);
}

TEST(MaximizationBias, EnvironmentTransitions) {
  MaximizationBiasEnv env;
  Rng rng = make_rng(1);
  EXPECT_THROW(env.step(kLeft, rng), std::logic_error);  // before reset
  EXPECT_EQ(env.reset(rng), kA);
  EXPECT_EQ(env.num_states(), 3);
  EXPECT_EQ(env.num_actions(), 12);
  EXPECT_EQ(env.legal_actions(kB).size(), 10u);
  EXPECT_TRUE(env.legal_actions(kEnd).empty());
  EXPECT_EQ(env.action_name(kFirstB + 2), "b3");
  EXPECT_THROW(env.step(kFirstB, rng), InvalidModel);  // a B action in A
  const StepResult to_b = env.step(kLeft, rng);
  EXPECT_EQ(to_b.next, kB);
  EXPECT_EQ(to_b.reward, 0.0);
  EXPECT_FALSE(to_b.terminated);
  EXPECT_THROW(env.step(kRight, rng), InvalidModel);  // A's action in B
  const StepResult end = env.step(kFirstB + 4, rng);
  EXPECT_EQ(end.next, kEnd);
  EXPECT_TRUE(end.terminated);
  EXPECT_THROW(env.step(kFirstB, rng), std::logic_error);  // after the end
  env.reset(rng);
  const StepResult right = env.step(kRight, rng);
  EXPECT_EQ(right.next, kEnd);
  EXPECT_EQ(right.reward, 0.0);
  EXPECT_TRUE(right.terminated);
}

// n = 200000 rewards from B: the sample mean has standard error 1/√n = 0.0022 and the sample
// variance sqrt(2/n) = 0.0032; 4 standard errors make a false failure a < 1e-4 event.
TEST(MaximizationBias, BRewardsAreNormalWithMeanMinusPointOne) {
  MaximizationBiasEnv env;
  Rng rng = make_rng(2024);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    env.reset(rng);
    env.step(kLeft, rng);
    const double r = env.step(kFirstB + i % 10, rng).reward;
    sum += r;
    sum_sq += r * r;
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, -0.1, 4.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 4.0 * std::sqrt(2.0 / n));
}

// P(|Z| < 1.959964) = 0.95; with n = 200000 its estimate has standard error 0.00049.
TEST(MaximizationBias, StandardNormalHasTheRightShape) {
  Rng rng = make_rng(7);
  const int n = 200000;
  int inside = 0;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(rng);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    if (std::abs(z) < 1.959964) ++inside;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(static_cast<double>(inside) / n, 0.95, 4.0 * std::sqrt(0.95 * 0.05 / n));
  Rng a = make_rng(3), b = make_rng(3);
  EXPECT_EQ(standard_normal(a), standard_normal(b));  // deterministic per seed
}

TEST(MaximizationBias, BadOptionsAreRejected) {
  try {
    MaximizationBiasEnv env({.b_actions = 0});
    FAIL() << "expected InvalidOption";
  } catch (const InvalidOption& e) {
    EXPECT_EQ(std::string(e.what()), "maximization bias: b_actions 0 is out of range [1, 10000]");
  }
  EXPECT_THROW(maximization_bias_model({.b_std = -1.0}), InvalidOption);
}

}  // namespace
}  // namespace rl::mdp
