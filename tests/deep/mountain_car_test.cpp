// MountainCar-v0: single steps by hand from Gymnasium's equations, the left wall, the goal,
// truncation at 200, seeded resets, option checks, rendering.
#include "deep/mountain_car.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control_test_util.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

TEST(MountainCar, OneStepByHand) {
  MountainCar env;
  Rng rng = make_rng(1);
  // From (−0.5, 0), push right: v = 0.001 − 0.0025 cos(−1.5) = 0.001 − 0.0025·0.0707372017
  // = 0.000823157, x = −0.5 + v = −0.499176843.
  env.set_state({-0.5, 0.0});
  ControlStep s = env.step(2, rng);
  EXPECT_NEAR(s.observation[1], 0.001 - 0.0025 * 0.0707372016677029, 1e-15);
  EXPECT_NEAR(s.observation[1], 0.000823157, 1e-9);
  EXPECT_NEAR(s.observation[0], -0.499176843, 1e-9);
  EXPECT_DOUBLE_EQ(s.reward, -1.0);
  EXPECT_FALSE(s.terminated);
  EXPECT_FALSE(s.truncated);
  // From (0.2, 0.01), coast: v = 0.01 − 0.0025 cos(0.6) = 0.01 − 0.0025·0.8253356149
  // = 0.007936661, x = 0.207936661.
  env.set_state({0.2, 0.01});
  s = env.step(1, rng);
  EXPECT_NEAR(s.observation[1], 0.007936661, 1e-9);
  EXPECT_NEAR(s.observation[0], 0.207936661, 1e-9);
  // From (−0.9, −0.03), push left: v = −0.03 − 0.001 − 0.0025 cos(−2.7) = −0.031 + 0.0025·0.9040
  // = −0.028739794 (cos 2.7 = −0.9040721), x = −0.928739794.
  env.set_state({-0.9, -0.03});
  s = env.step(0, rng);
  EXPECT_NEAR(s.observation[1], -0.031 + 0.0025 * 0.904072142017061, 1e-15);
  EXPECT_NEAR(s.observation[0], -0.9 + s.observation[1], 1e-15);
}

TEST(MountainCar, ClipsSpeedAndStopsAtTheLeftWall) {
  MountainCar env;
  Rng rng = make_rng(2);
  // v = 0.0699 + 0.001 − 0.0025 cos(−1.56) ≈ 0.0709 > 0.07: clipped, then x = −0.52 + 0.07.
  env.set_state({-0.52, 0.0699});
  ControlStep s = env.step(2, rng);
  EXPECT_DOUBLE_EQ(s.observation[1], 0.07);
  EXPECT_DOUBLE_EQ(s.observation[0], -0.52 + 0.07);
  // From (−1.19, −0.02), push left: v ≈ −0.0187, x ≈ −1.2087 → x = −1.2 and v = 0.
  env.set_state({-1.19, -0.02});
  s = env.step(0, rng);
  EXPECT_DOUBLE_EQ(s.observation[0], -1.2);
  EXPECT_DOUBLE_EQ(s.observation[1], 0.0);
  // At the wall with a rightward push the car leaves it: v = 0.001 − 0.0025 cos(−3.6) > 0.
  s = env.step(2, rng);
  EXPECT_NEAR(s.observation[1], 0.001 - 0.0025 * std::cos(-3.6), 1e-15);
  EXPECT_GT(s.observation[0], -1.2);
}

TEST(MountainCar, TerminatesAtTheGoalAndTruncatesAt200) {
  MountainCar env;
  Rng rng = make_rng(3);
  // From (0.49, 0.02), coast: v = 0.02 − 0.0025 cos(1.47) = 0.0197502, x = 0.5097502 ≥ 0.5.
  env.set_state({0.49, 0.02});
  ControlStep s = env.step(1, rng);
  EXPECT_NEAR(s.observation[0], 0.49 + 0.02 - 0.0025 * std::cos(1.47), 1e-15);
  EXPECT_TRUE(s.terminated);
  EXPECT_DOUBLE_EQ(s.reward, -1.0);
  EXPECT_TRUE(env.episode_over());
  EXPECT_THROW(env.step(1, rng), std::logic_error);
  // Just short: (0.48, 0.015) → x = 0.48 + 0.015 − 0.0025 cos(1.44) = 0.4950... < 0.5.
  env.set_state({0.48, 0.015});
  EXPECT_FALSE(env.step(1, rng).terminated);
  // Coasting from the bottom never reaches the goal: 200 steps, the last truncated.
  EXPECT_EQ(env.time_limit(), 200);
  env.set_state({-0.5, 0.0});
  for (int t = 1; t <= 200; ++t) {
    s = env.step(1, rng);
    ASSERT_FALSE(s.terminated);
    ASSERT_EQ(s.truncated, t == 200) << t;
  }
  EXPECT_TRUE(env.episode_over());
}

TEST(MountainCar, SeededResetsAreUniformInTheValley) {
  MountainCar env;
  Rng rng = make_rng(4);
  double lo = 0.0, hi = -1.0;
  for (int k = 0; k < 2000; ++k) {
    const std::span<const double> obs = env.reset(rng);
    ASSERT_GE(obs[0], -0.6);
    ASSERT_LT(obs[0], -0.4);
    ASSERT_EQ(obs[1], 0.0);
    lo = std::min(lo, obs[0]);
    hi = std::max(hi, obs[0]);
  }
  // 2000 draws: each end is approached within 0.002 except with probability (0.99)^2000 ≈ 2e−9.
  EXPECT_LT(lo, -0.598);
  EXPECT_GT(hi, -0.402);
  Rng a = make_rng(8), b = make_rng(8);
  MountainCar e2;
  EXPECT_EQ(env.reset(a)[0], e2.reset(b)[0]);
}

TEST(MountainCar, RejectsBadOptionsAndActions) {
  EXPECT_THROW(MountainCar({.force = 0.0}), InvalidOption);
  EXPECT_THROW(MountainCar({.max_speed = -0.1}), InvalidOption);
  EXPECT_THROW(MountainCar({.goal_position = 0.7}), InvalidOption);
  EXPECT_THROW(MountainCar({.reset_low = -0.3, .reset_high = -0.4}), InvalidOption);
  EXPECT_THROW(MountainCar({.time_limit = 0}), InvalidOption);
  MountainCar env;
  Rng rng = make_rng(5);
  EXPECT_THROW(env.step(1, rng), std::logic_error);
  env.reset(rng);
  EXPECT_THROW(env.step(3, rng), std::out_of_range);
  EXPECT_THROW(env.set_state({-1.3, 0.0}), std::invalid_argument);
  EXPECT_THROW(env.set_state({0.0, 0.08}), std::invalid_argument);
  EXPECT_EQ(env.num_actions(), 3);
  EXPECT_EQ(env.action_name(0), "left");
  EXPECT_EQ(env.action_name(2), "right");
  EXPECT_DOUBLE_EQ(env.observation_low(0), -1.2);
  EXPECT_DOUBLE_EQ(env.observation_high(1), 0.07);
  EXPECT_EQ(env.name(), "MountainCar-v0");
}

TEST(MountainCar, RendersTheCarOnTheHill) {
  MountainCar env;
  Rng rng = make_rng(6);
  env.set_state({-0.5, 0.0});
  env.step(2, rng);
  const std::string u = env.render(false);
  EXPECT_NE(u.find("●"), std::string::npos);
  EXPECT_NE(u.find("⚑"), std::string::npos);
  EXPECT_NE(u.find("╱"), std::string::npos);
  EXPECT_NE(u.find("action right"), std::string::npos);
  EXPECT_LE(testing::max_columns(u), 100);
  const std::string a = env.render(true);
  EXPECT_TRUE(testing::is_ascii(a));
  EXPECT_NE(a.find('O'), std::string::npos);
  EXPECT_NE(a.find('F'), std::string::npos);
  EXPECT_LE(testing::max_columns(a), 100);
  // Near the bottom of the valley (x = −0.5 ≈ −π/6) the car is in the lowest rows; near the goal
  // it is in the top rows.
  auto car_row = [](const std::string& text) {
    const std::vector<std::string> lines = testing::lines_of(text);
    for (std::size_t r = 1; r < lines.size(); ++r) {
      if (lines[r].find('O') != std::string::npos) return static_cast<int>(r);
    }
    return -1;
  };
  const int low = car_row(a);
  env.set_state({0.45, 0.0});
  const int high = car_row(env.render(true));
  EXPECT_GT(low, 8);
  EXPECT_LT(high, 4);
  EXPECT_GT(high, 0);
}

}  // namespace
}  // namespace rl::deep
