// lesson-fa's hand-checkable steps of the control environments, against the environments'
// documented equations worked by hand, and the tile ranges of its Mountain Car tiling.
#include "lessons/lesson_fa.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace {

using rl::lessons::ControlStepExample;

ControlStepExample find(const std::vector<ControlStepExample>& all, const std::string& env) {
  for (const ControlStepExample& e : all) {
    if (e.environment == env) return e;
  }
  throw std::runtime_error("no example for " + env);
}

double intermediate(const ControlStepExample& e, const std::string& name) {
  for (const auto& [n, v] : e.intermediates) {
    if (n == name) return v;
  }
  throw std::runtime_error("no " + name + " in " + e.environment);
}

TEST(ControlStepExamples, OneOfEachEnvironment) {
  const std::vector<ControlStepExample> all = rl::lessons::control_step_examples();
  ASSERT_EQ(all.size(), 4U);
  for (const ControlStepExample& e : all) {
    EXPECT_EQ(e.state.size(), e.variables.size()) << e.environment;
    EXPECT_EQ(e.next.size(), e.variables.size()) << e.environment;
    EXPECT_FALSE(e.equations.empty()) << e.environment;
  }
}

TEST(ControlStepExamples, MountainCarByHand) {
  // v' = v + 0.001 (a - 1) - 0.0025 cos(3x), x' = x + v' (Sutton & Barto Example 10.1),
  // from (x, v) = (-0.5, 0) with a = 2: cos(-1.5) = 0.0707372016677029.
  const ControlStepExample e = find(rl::lessons::control_step_examples(), "MountainCar-v0");
  ASSERT_EQ(e.state, (std::vector<double>{-0.5, 0.0}));
  const double v = 0.001 - 0.0025 * 0.0707372016677029;  // 0.000823157
  EXPECT_NEAR(e.next[1], v, 1e-15);
  EXPECT_NEAR(e.next[1], 0.000823157, 1e-9);
  EXPECT_NEAR(e.next[0], -0.499176843, 1e-9);
  EXPECT_EQ(e.reward, -1.0);
  EXPECT_FALSE(e.terminated);
}

TEST(ControlStepExamples, CartPoleByHand) {
  // From (0, 0, 0.1, 0), push right (F = +10), with M = 1, m = 0.1, l = 0.5, g = 9.8, tau = 0.02:
  //   temp = 10 / 1.1 = 9.090909
  //   theta'' = (9.8 sin 0.1 - cos 0.1 * temp) / (0.5 (4/3 - 0.1 cos^2 0.1 / 1.1))
  //           = (0.978367 - 9.045493) / 0.621665 = -12.97664
  //   x'' = temp - 0.1 * 0.5 * theta'' cos 0.1 / 1.1 = 9.677810
  // Euler from the old velocities: x and theta do not move, x_dot = 0.02 x'', theta_dot =
  // 0.02 theta''.
  const ControlStepExample e = find(rl::lessons::control_step_examples(), "CartPole-v1");
  ASSERT_EQ(e.state, (std::vector<double>{0.0, 0.0, 0.1, 0.0}));
  EXPECT_NEAR(intermediate(e, "temp"), 9.090909, 1e-6);
  EXPECT_NEAR(intermediate(e, "theta''"), -12.97664, 1e-5);
  EXPECT_NEAR(intermediate(e, "x''"), 9.677810, 1e-6);
  EXPECT_NEAR(e.next[0], 0.0, 1e-15);
  EXPECT_NEAR(e.next[1], 0.1935561, 1e-6);
  EXPECT_NEAR(e.next[2], 0.1, 1e-15);
  EXPECT_NEAR(e.next[3], -0.2595328, 1e-6);
  EXPECT_EQ(e.reward, 1.0);
  EXPECT_FALSE(e.terminated);
}

TEST(ControlStepExamples, PendulumByHand) {
  // From (theta, theta_dot) = (1, 0) with u = +2, g = 10, m = l = 1, dt = 0.05:
  //   reward = -(1^2 + 0.1 * 0 + 0.001 * 4) = -1.004
  //   theta_dot' = (15 sin 1 + 3 * 2) * 0.05 = (12.622064 + 6) * 0.05 = 0.9311032
  //   theta' = 1 + 0.05 theta_dot' = 1.0465552
  const ControlStepExample e = find(rl::lessons::control_step_examples(), "Pendulum-v1");
  ASSERT_EQ(e.state, (std::vector<double>{1.0, 0.0}));
  EXPECT_NEAR(e.reward, -1.004, 1e-12);
  EXPECT_NEAR(e.next[1], 0.9311032, 1e-6);
  EXPECT_NEAR(e.next[0], 1.0465552, 1e-6);
  EXPECT_FALSE(e.terminated);
}

// Acrobot's "book" equations (Sutton 1996, Gymnasium's acrobot.py) for m = l = 1, lc = 0.5, I = 1,
// g = 9.8: the time derivative of (theta1, theta2, theta1_dot, theta2_dot) under torque tau.
std::array<double, 4> acrobot_rates(const std::array<double, 4>& s, double tau) {
  const double pi = 3.14159265358979323846;
  const double g = 9.8;
  const double t1 = s[0], t2 = s[1], w1 = s[2], w2 = s[3];
  const double d1 = 0.25 + (1.0 + 0.25 + 2.0 * 0.5 * std::cos(t2)) + 2.0;
  const double d2 = (0.25 + 0.5 * std::cos(t2)) + 1.0;
  const double phi2 = 0.5 * g * std::cos(t1 + t2 - pi / 2.0);
  const double phi1 = -0.5 * w2 * w2 * std::sin(t2) - 2.0 * 0.5 * w2 * w1 * std::sin(t2) +
                      (0.5 + 1.0) * g * std::cos(t1 - pi / 2.0) + phi2;
  const double a2 =
      (tau + d2 / d1 * phi1 - 0.5 * w1 * w1 * std::sin(t2) - phi2) / (0.25 + 1.0 - d2 * d2 / d1);
  const double a1 = -(d2 * a2 + phi1) / d1;
  return {w1, w2, a1, a2};
}

TEST(ControlStepExamples, AcrobotByHand) {
  // Hanging at rest, torque +1: d1 = 0.25 + 2.25 + 2 = 4.5, d2 = 0.25 + 0.5 + 1 = 1.75, no gravity
  // terms, theta2'' = 1 / (1.25 - 1.75^2 / 4.5) = 1.756098, theta1'' = -1.75 theta2'' / 4.5 =
  // -0.682927.
  const ControlStepExample e = find(rl::lessons::control_step_examples(), "Acrobot-v1");
  ASSERT_EQ(e.state, (std::vector<double>{0.0, 0.0, 0.0, 0.0}));
  EXPECT_NEAR(intermediate(e, "d1"), 4.5, 1e-12);
  EXPECT_NEAR(intermediate(e, "d2"), 1.75, 1e-12);
  EXPECT_NEAR(intermediate(e, "theta2''"), 1.0 / (1.25 - 1.75 * 1.75 / 4.5), 1e-12);
  EXPECT_NEAR(intermediate(e, "theta2''"), 1.756098, 1e-6);
  EXPECT_NEAR(intermediate(e, "theta1''"), -0.682927, 1e-6);
  // One classical RK4 step of dt = 0.2 with those equations (no wrap or clip needed here).
  const double dt = 0.2;
  const std::array<double, 4> s = {0.0, 0.0, 0.0, 0.0};
  auto plus = [](const std::array<double, 4>& a, const std::array<double, 4>& b, double h) {
    return std::array<double, 4>{a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2],
                                 a[3] + h * b[3]};
  };
  const std::array<double, 4> k1 = acrobot_rates(s, 1.0);
  const std::array<double, 4> k2 = acrobot_rates(plus(s, k1, dt / 2), 1.0);
  const std::array<double, 4> k3 = acrobot_rates(plus(s, k2, dt / 2), 1.0);
  const std::array<double, 4> k4 = acrobot_rates(plus(s, k3, dt), 1.0);
  for (std::size_t i = 0; i < 4; ++i) {
    const double expected = s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    EXPECT_NEAR(e.next[i], expected, 1e-12) << i;
  }
  // Roughly s + dt s' + dt^2/2 s'' at the start: theta2 ~ 0.02 * 1.756, theta2_dot ~ 0.2 * 1.756.
  EXPECT_NEAR(e.next[1], 0.5 * dt * dt * 1.756098, 2e-3);
  EXPECT_NEAR(e.next[3], dt * 1.756098, 2e-2);
  EXPECT_EQ(e.reward, -1.0);
  EXPECT_FALSE(e.terminated);
}

TEST(MountainCarTileRange, TheBooksScalingAndTheFullRange) {
  // Example 10.1: tiles(iht, 8, [8*x/(0.5+1.2), 8*xdot/(0.07+0.07)]): 8 tiles over 1.7 in x.
  const rl::lessons::TileRange book = rl::lessons::mountain_car_tile_range("book");
  EXPECT_DOUBLE_EQ(book.position_low, -1.2);
  EXPECT_DOUBLE_EQ(book.position_high, 0.5);
  EXPECT_NEAR((book.position_high - book.position_low) / 8.0, 1.7 / 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(book.velocity_high - book.velocity_low, 0.14);
  const rl::lessons::TileRange full = rl::lessons::mountain_car_tile_range("full");
  EXPECT_DOUBLE_EQ(full.position_high, 0.6);
  EXPECT_NEAR((full.position_high - full.position_low) / 8.0, 0.225, 1e-12);
  EXPECT_THROW(rl::lessons::mountain_car_tile_range("wide"), rl::InvalidOption);
}

}  // namespace
