// Pendulum-v1: the θ̇ update and the reward by hand, angle normalisation, clipping, the discrete
// torque levels, truncation at 200, seeded resets, option checks, rendering.
#include "deep/pendulum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control_test_util.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

TEST(Pendulum, OneStepByHand) {
  // θ = 0.5, θ̇ = 0.2, u = 1: reward = −(0.25 + 0.1·0.04 + 0.001·1) = −0.255;
  // θ̇' = 0.2 + (3·10/2·sin 0.5 + 3·1)·0.05 = 0.2 + (15·0.4794255386 + 3)·0.05 = 0.70956915;
  // θ' = 0.5 + 0.05·θ̇' = 0.53547846. Observation (cos θ', sin θ', θ̇').
  Pendulum env;
  Rng rng = make_rng(1);
  env.set_state({0.5, 0.2});
  const double u = 1.0;
  const ControlStep s = env.step_continuous({&u, 1}, rng);
  EXPECT_NEAR(s.reward, -0.255, 1e-15);
  const double theta_dot = 0.2 + (15.0 * 0.479425538604203 + 3.0) * 0.05;
  EXPECT_NEAR(theta_dot, 0.70956915, 1e-8);
  EXPECT_NEAR(env.state()[1], theta_dot, 1e-14);
  EXPECT_NEAR(env.state()[0], 0.5 + 0.05 * theta_dot, 1e-14);
  ASSERT_EQ(s.observation.size(), 3u);
  EXPECT_NEAR(s.observation[0], std::cos(0.53547846), 1e-8);
  EXPECT_NEAR(s.observation[1], std::sin(0.53547846), 1e-8);
  EXPECT_NEAR(s.observation[2], theta_dot, 1e-14);
  EXPECT_FALSE(s.terminated);
  EXPECT_FALSE(s.truncated);
}

TEST(Pendulum, RewardUsesTheNormalisedAngleOfTheOldState) {
  Pendulum env;
  // θ = 4 rad is −2.2831853 after normalisation: reward = −(2.2831853² + 0.1·1 + 0.001·4).
  env.set_state({4.0, 1.0});
  const ControlStep s = env.step_torque(-2.0);
  const double theta_n = 4.0 - 2.0 * M_PI;
  EXPECT_NEAR(s.reward, -(theta_n * theta_n + 0.1 + 0.004), 1e-12);
  EXPECT_NEAR(Pendulum::normalize_angle(4.0), -2.283185307, 1e-9);
  EXPECT_NEAR(Pendulum::normalize_angle(-4.0), 2.283185307, 1e-9);
  EXPECT_NEAR(Pendulum::normalize_angle(7.0), 7.0 - 2.0 * M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(Pendulum::normalize_angle(M_PI), -M_PI);  // [−π, π): π maps to −π
  EXPECT_DOUBLE_EQ(Pendulum::normalize_angle(0.0), 0.0);
  // Upright at rest with no torque: reward 0, and it stays (sin 0 = 0).
  env.set_state({0.0, 0.0});
  const ControlStep still = env.step_torque(0.0);
  EXPECT_DOUBLE_EQ(still.reward, 0.0);
  EXPECT_DOUBLE_EQ(env.state()[0], 0.0);
}

TEST(Pendulum, ClipsTorqueAndSpeed) {
  Pendulum env;
  // u = 5 is clipped to 2: the cost has 0.001·4, and θ̇' = 7.9 + (15 + 6)·0.05 = 8.95 → 8.
  env.set_state({M_PI / 2.0, 7.9});
  const ControlStep s = env.step_torque(5.0);
  EXPECT_NEAR(s.reward, -(M_PI * M_PI / 4.0 + 0.1 * 7.9 * 7.9 + 0.004), 1e-12);
  EXPECT_DOUBLE_EQ(env.state()[1], 8.0);
  EXPECT_DOUBLE_EQ(env.state()[0], M_PI / 2.0 + 8.0 * 0.05);
  env.set_state({-M_PI / 2.0, -7.9});
  env.step_torque(-9.0);
  EXPECT_DOUBLE_EQ(env.state()[1], -8.0);
}

TEST(Pendulum, DiscreteTorqueLevels) {
  Pendulum two;  // the course notes' {−2, +2}
  EXPECT_EQ(two.num_actions(), 2);
  EXPECT_DOUBLE_EQ(two.torque(0), -2.0);
  EXPECT_DOUBLE_EQ(two.torque(1), 2.0);
  EXPECT_EQ(two.action_name(0), "-2.00");
  Pendulum five({.num_torques = 5});
  const double want[] = {-2.0, -1.0, 0.0, 1.0, 2.0};
  for (int a = 0; a < 5; ++a) EXPECT_DOUBLE_EQ(five.torque(a), want[a]);
  EXPECT_THROW(five.torque(5), std::out_of_range);
  // step(a) is step_continuous({torque(a)}).
  Rng rng = make_rng(2);
  Pendulum c({.num_torques = 5});
  five.set_state({1.0, -0.5});
  c.set_state({1.0, -0.5});
  const double u = 1.0;
  const double r1 = five.step(3, rng).reward;
  const double r2 = c.step_continuous({&u, 1}, rng).reward;
  EXPECT_DOUBLE_EQ(r1, r2);
  EXPECT_DOUBLE_EQ(five.state()[0], c.state()[0]);
  EXPECT_DOUBLE_EQ(five.state()[1], c.state()[1]);
}

TEST(Pendulum, NeverTerminatesAndTruncatesAt200) {
  Pendulum env;
  Rng rng = make_rng(3);
  env.reset(rng);
  EXPECT_EQ(env.time_limit(), 200);
  for (int t = 1; t <= 200; ++t) {
    const ControlStep s = env.step(t % 2, rng);
    ASSERT_FALSE(s.terminated);
    ASSERT_EQ(s.truncated, t == 200) << t;
  }
  EXPECT_TRUE(env.episode_over());
  EXPECT_THROW(env.step(0, rng), std::logic_error);
  EXPECT_THROW(env.step_torque(0.0), std::logic_error);
}

TEST(Pendulum, SeededResetsCoverTheRanges) {
  Pendulum env;
  Rng rng = make_rng(4);
  double theta_lo = 0, theta_hi = 0, dot_lo = 0, dot_hi = 0;
  for (int k = 0; k < 2000; ++k) {
    env.reset(rng);
    const double theta = env.state()[0], dot = env.state()[1];
    ASSERT_GE(theta, -M_PI);
    ASSERT_LT(theta, M_PI);
    ASSERT_GE(dot, -1.0);
    ASSERT_LT(dot, 1.0);
    // The observation is (cos θ, sin θ, θ̇).
    ASSERT_DOUBLE_EQ(env.observation()[0], std::cos(theta));
    ASSERT_DOUBLE_EQ(env.observation()[1], std::sin(theta));
    ASSERT_DOUBLE_EQ(env.observation()[2], dot);
    theta_lo = std::min(theta_lo, theta);
    theta_hi = std::max(theta_hi, theta);
    dot_lo = std::min(dot_lo, dot);
    dot_hi = std::max(dot_hi, dot);
  }
  // 2000 draws: each end approached within 0.5% of the range except with probability ≈ e^−10.
  EXPECT_LT(theta_lo, -M_PI + 0.0315);
  EXPECT_GT(theta_hi, M_PI - 0.0315);
  EXPECT_LT(dot_lo, -0.99);
  EXPECT_GT(dot_hi, 0.99);
}

TEST(Pendulum, RejectsBadOptionsAndActions) {
  EXPECT_THROW(Pendulum({.gravity = -1.0}), InvalidOption);
  EXPECT_THROW(Pendulum({.dt = 0.0}), InvalidOption);
  EXPECT_THROW(Pendulum({.max_torque = std::nan("")}), InvalidOption);
  EXPECT_THROW(Pendulum({.num_torques = 1}), InvalidOption);
  EXPECT_THROW(Pendulum({.time_limit = -3}), InvalidOption);
  Pendulum env;
  Rng rng = make_rng(5);
  env.reset(rng);
  EXPECT_THROW(env.step(2, rng), std::out_of_range);
  const double two[] = {1.0, 2.0};
  EXPECT_THROW(env.step_continuous({two, 2}, rng), std::invalid_argument);
  const double nan = std::nan("");
  EXPECT_THROW(env.step_continuous({&nan, 1}, rng), std::invalid_argument);
  EXPECT_EQ(env.action_size(), 1);
  EXPECT_DOUBLE_EQ(env.action_low(0), -2.0);
  EXPECT_DOUBLE_EQ(env.action_high(0), 2.0);
  EXPECT_DOUBLE_EQ(env.observation_high(2), 8.0);
  EXPECT_EQ(env.name(), "Pendulum-v1");
}

TEST(Pendulum, RendersTheAngle) {
  Pendulum env;
  // Upright: the bob is straight above the pivot.
  env.set_state({0.0, 0.0});
  const std::string up = env.render(true);
  EXPECT_TRUE(testing::is_ascii(up));
  EXPECT_LE(testing::max_columns(up), 100);
  const std::vector<std::string> lines = testing::lines_of(up);
  std::size_t bob_row = 0, pivot_row = 0, bob_col = 0, pivot_col = 0;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].find('O') != std::string::npos) bob_row = r, bob_col = lines[r].find('O');
    if (lines[r].find('+') != std::string::npos) pivot_row = r, pivot_col = lines[r].find('+');
  }
  EXPECT_LT(bob_row, pivot_row);
  EXPECT_EQ(bob_col, pivot_col);
  EXPECT_NE(up.find("theta +0.0 deg"), std::string::npos);
  // θ = +90° (counterclockwise): the bob is to the left of the pivot on its row.
  env.set_state({M_PI / 2.0, 0.0});
  env.step_torque(1.5);
  const std::string left = env.render(false);
  EXPECT_NE(left.find("●"), std::string::npos);
  EXPECT_NE(left.find("torque +1.50"), std::string::npos);
  EXPECT_LE(testing::max_columns(left), 100);
  for (const std::string& line : testing::lines_of(left)) {
    const std::size_t bob = line.find("●");
    if (bob != std::string::npos) {
      EXPECT_NE(line.find("┼", bob), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace rl::deep
