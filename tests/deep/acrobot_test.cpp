// Acrobot-v1: the equations of motion by hand at two states, one RK4 step against an independent
// RK4 over an independent transcription of Gymnasium's _dsdt, angle wrapping, velocity clipping,
// termination, truncation, seeded resets, option checks, rendering.
#include "deep/acrobot.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "control_test_util.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

using Vec5 = std::array<double, 5>;  // Gymnasium's augmented state (θ1, θ2, θ̇1, θ̇2, torque)

// Gymnasium's AcrobotEnv._dsdt, book variant, default constants, written out again here.
Vec5 gym_dsdt(const Vec5& s) {
  const double m1 = 1, m2 = 1, l1 = 1, lc1 = 0.5, lc2 = 0.5, I1 = 1, I2 = 1, g = 9.8;
  const double a = s[4], theta1 = s[0], theta2 = s[1], dtheta1 = s[2], dtheta2 = s[3];
  const double d1 = m1 * std::pow(lc1, 2) +
                    m2 * (std::pow(l1, 2) + std::pow(lc2, 2) + 2 * l1 * lc2 * std::cos(theta2)) +
                    I1 + I2;
  const double d2 = m2 * (std::pow(lc2, 2) + l1 * lc2 * std::cos(theta2)) + I2;
  const double phi2 = m2 * lc2 * g * std::cos(theta1 + theta2 - M_PI / 2.0);
  const double phi1 = -m2 * l1 * lc2 * std::pow(dtheta2, 2) * std::sin(theta2) -
                      2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * std::sin(theta2) +
                      (m1 * lc1 + m2 * l1) * g * std::cos(theta1 - M_PI / 2) + phi2;
  const double ddtheta2 =
      (a + d2 / d1 * phi1 - m2 * l1 * lc2 * std::pow(dtheta1, 2) * std::sin(theta2) - phi2) /
      (m2 * std::pow(lc2, 2) + I2 - std::pow(d2, 2) / d1);
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  return {dtheta1, dtheta2, ddtheta1, ddtheta2, 0.0};
}

// Gymnasium's rk4(derivs, y0, [0, dt]) followed by wrap and bound, as in AcrobotEnv.step.
Acrobot::State gym_step(const Acrobot::State& s, double torque) {
  const double dt = 0.2;
  Vec5 y0 = {s[0], s[1], s[2], s[3], torque};
  auto axpy = [](const Vec5& y, double c, const Vec5& k) {
    Vec5 r;
    for (int i = 0; i < 5; ++i) r[i] = y[i] + c * k[i];
    return r;
  };
  const Vec5 k1 = gym_dsdt(y0);
  const Vec5 k2 = gym_dsdt(axpy(y0, dt / 2, k1));
  const Vec5 k3 = gym_dsdt(axpy(y0, dt / 2, k2));
  const Vec5 k4 = gym_dsdt(axpy(y0, dt, k3));
  Vec5 y1;
  for (int i = 0; i < 5; ++i) y1[i] = y0[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  auto wrap = [](double x) {
    while (x > M_PI) x -= 2 * M_PI;
    while (x < -M_PI) x += 2 * M_PI;
    return x;
  };
  return {wrap(y1[0]), wrap(y1[1]), std::clamp(y1[2], -4 * M_PI, 4 * M_PI),
          std::clamp(y1[3], -9 * M_PI, 9 * M_PI)};
}

TEST(Acrobot, EquationsOfMotionByHand) {
  const AcrobotOptions o;
  // At rest hanging down with torque +1: d1 = 0.25 + 2.25 + 2 = 4.5, d2 = 0.75 + 1 = 1.75,
  // φ1 = φ2 = 0 (cos(−π/2) = 0); θ̈2 = 1 / (0.25 + 1 − 1.75²/4.5) = 72/41, θ̈1 = −1.75 θ̈2 / 4.5
  // = −28/41.
  Acrobot::State d = Acrobot::derivatives({0, 0, 0, 0}, 1.0, o);
  EXPECT_DOUBLE_EQ(d[0], 0.0);
  EXPECT_DOUBLE_EQ(d[1], 0.0);
  EXPECT_NEAR(d[2], -28.0 / 41.0, 1e-14);
  EXPECT_NEAR(d[3], 72.0 / 41.0, 1e-14);
  // First link horizontal (θ1 = π/2), no torque: φ2 = 0.5·9.8 = 4.9, φ1 = 1.5·9.8 + 4.9 = 19.6;
  // θ̈2 = (1.75/4.5·19.6 − 4.9)·72/41 = 196/41, θ̈1 = −(1.75·196/41 + 19.6)/4.5 = −6.2146341.
  d = Acrobot::derivatives({M_PI / 2, 0, 0, 0}, 0.0, o);
  EXPECT_NEAR(d[3], 196.0 / 41.0, 1e-12);
  EXPECT_NEAR(d[2], -(1.75 * 196.0 / 41.0 + 19.6) / 4.5, 1e-12);
  EXPECT_NEAR(d[2], -6.2146341, 1e-7);
  // The velocity-dependent terms, and the "nips" variant dropping −m2 l1 lc2 θ̇1² sin θ2.
  const Acrobot::State s = {0.3, -0.7, 1.2, -2.0};
  d = Acrobot::derivatives(s, -1.0, o);
  const Vec5 g = gym_dsdt({s[0], s[1], s[2], s[3], -1.0});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(d[i], g[i], 1e-13) << i;
  AcrobotOptions nips;
  nips.book_dynamics = false;
  const Acrobot::State dn = Acrobot::derivatives(s, -1.0, nips);
  const double d1 = 0.25 + (1 + 0.25 + std::cos(s[1])) + 2, d2 = (0.25 + 0.5 * std::cos(s[1])) + 1;
  EXPECT_NEAR(dn[3] - d[3], 0.5 * 1.2 * 1.2 * std::sin(-0.7) / (0.25 + 1 - d2 * d2 / d1), 1e-12);
}

TEST(Acrobot, OneRk4StepMatchesAnIndependentRk4) {
  Acrobot env;
  Rng rng = make_rng(1);
  const Acrobot::State starts[] = {
      {0.05, -0.03, 0.02, 0.08}, {1.0, 2.0, -3.0, 4.0}, {-2.5, 0.4, 6.0, -12.0}};
  for (const Acrobot::State& start : starts) {
    for (int a = 0; a < 3; ++a) {
      env.set_state(start);
      env.step(a, rng);
      const Acrobot::State want = gym_step(start, a - 1.0);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(env.state()[i], want[i], 1e-12) << i;
      const std::span<const double> obs = env.observation();
      EXPECT_NEAR(obs[0], std::cos(want[0]), 1e-12);
      EXPECT_NEAR(obs[1], std::sin(want[0]), 1e-12);
      EXPECT_NEAR(obs[2], std::cos(want[1]), 1e-12);
      EXPECT_NEAR(obs[3], std::sin(want[1]), 1e-12);
      EXPECT_NEAR(obs[4], want[2], 1e-12);
      EXPECT_NEAR(obs[5], want[3], 1e-12);
    }
  }
  // RK4 is 4th order: halving the step size cuts the one-step error ~32×. Against a fine
  // reference (100 RK4 substeps), dt = 0.2 and 0.1 must show a ratio of at least 16.
  auto integrate = [](Acrobot::State s, double dt, int n) {
    AcrobotOptions o;
    o.dt = dt;
    o.max_vel_1 = o.max_vel_2 = 1e9;
    for (int k = 0; k < n; ++k) s = Acrobot::dynamics(s, 0.0, o);
    return s;
  };
  const Acrobot::State s0 = {0.4, 0.3, 0.0, 0.0};
  const Acrobot::State fine = integrate(s0, 0.002, 100);
  const double e1 = std::abs(integrate(s0, 0.2, 1)[2] - fine[2]);
  const double e2 = std::abs(integrate(s0, 0.1, 2)[2] - fine[2]);
  EXPECT_GT(e1 / e2, 16.0);
}

TEST(Acrobot, WrapsAnglesAndClipsVelocities) {
  Acrobot env;
  Rng rng = make_rng(2);
  // Spinning fast near π: θ1 passes π and comes back near −π.
  env.set_state({3.0, 0.0, 5.0, 0.0});
  env.step(1, rng);
  EXPECT_LE(env.state()[0], M_PI);
  EXPECT_GE(env.state()[0], -M_PI);
  EXPECT_LT(env.state()[0], 0.0);
  const Acrobot::State want = gym_step({3.0, 0.0, 5.0, 0.0}, 0.0);
  EXPECT_NEAR(env.state()[0], want[0], 1e-12);
  // θ̇2 at its limit 9π with a push: clipped to exactly 9π or below.
  env.set_state({0.0, 0.0, 0.0, 9 * M_PI});
  env.step(2, rng);
  EXPECT_LE(env.state()[3], 9 * M_PI);
  EXPECT_GE(env.state()[3], -9 * M_PI);
  EXPECT_NEAR(env.state()[3], gym_step({0.0, 0.0, 0.0, 9 * M_PI}, 1.0)[3], 1e-12);
}

TEST(Acrobot, TerminatesWithTheTipAboveTheGoalAndTruncatesAt500) {
  Acrobot env;
  Rng rng = make_rng(3);
  // Both links straight up (θ1 = π): height 2 > 1; after one step still above: terminated, 0.
  env.set_state({M_PI, 0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(env.tip_height(), 2.0);
  ControlStep s = env.step(1, rng);
  EXPECT_TRUE(s.terminated);
  EXPECT_DOUBLE_EQ(s.reward, 0.0);
  EXPECT_THROW(env.step(1, rng), std::logic_error);
  // Hanging at rest with no torque: an equilibrium (up to rounding), −1 per step, truncated at step
  // 500.
  EXPECT_EQ(env.time_limit(), 500);
  env.set_state({0.0, 0.0, 0.0, 0.0});
  for (int t = 1; t <= 500; ++t) {
    s = env.step(1, rng);
    ASSERT_FALSE(s.terminated);
    ASSERT_DOUBLE_EQ(s.reward, -1.0);
    ASSERT_EQ(s.truncated, t == 500) << t;
  }
  // (Not exactly at rest: cos(0 − π/2) is 6e−17 in floating point, in Gymnasium too.)
  EXPECT_NEAR(env.state()[0], 0.0, 1e-12);
  EXPECT_NEAR(env.tip_height(), -2.0, 1e-12);
}

TEST(Acrobot, SeededResetsAreSmall) {
  Acrobot env;
  Rng rng = make_rng(4);
  double lo = 0, hi = 0;
  for (int k = 0; k < 1000; ++k) {
    env.reset(rng);
    for (double v : env.state()) {
      ASSERT_GE(v, -0.1);
      ASSERT_LT(v, 0.1);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  EXPECT_LT(lo, -0.099);  // 4000 draws: a miss of 0.5% of the range has probability ≈ e^−20
  EXPECT_GT(hi, 0.099);
}

TEST(Acrobot, RejectsBadOptionsAndActions) {
  EXPECT_THROW(Acrobot({.link_length_1 = 0.0}), InvalidOption);
  EXPECT_THROW(Acrobot({.dt = -0.2}), InvalidOption);
  EXPECT_THROW(Acrobot({.torque_noise_max = -1.0}), InvalidOption);
  EXPECT_THROW(Acrobot({.time_limit = 0}), InvalidOption);
  Acrobot env;
  Rng rng = make_rng(5);
  EXPECT_THROW(env.step(0, rng), std::logic_error);
  env.reset(rng);
  EXPECT_THROW(env.step(3, rng), std::out_of_range);
  EXPECT_EQ(env.observation_size(), 6);
  EXPECT_EQ(env.num_actions(), 3);
  EXPECT_EQ(env.action_name(0), "-1");
  EXPECT_DOUBLE_EQ(env.observation_high(4), 4 * M_PI);
  EXPECT_DOUBLE_EQ(env.observation_high(5), 9 * M_PI);
  EXPECT_DOUBLE_EQ(env.observation_low(0), -1.0);
  EXPECT_EQ(env.name(), "Acrobot-v1");
}

TEST(Acrobot, TorqueNoiseUsesTheRng) {
  Acrobot noisy({.torque_noise_max = 0.5});
  Acrobot plain;
  Rng r1 = make_rng(6), r2 = make_rng(6);
  noisy.set_state({0.1, 0.1, 0.0, 0.0});
  plain.set_state({0.1, 0.1, 0.0, 0.0});
  noisy.step(1, r1);
  plain.step(1, r2);
  EXPECT_NE(noisy.state()[3], plain.state()[3]);
}

TEST(Acrobot, RendersTheLinks) {
  Acrobot env;
  env.set_state({0.0, 0.0, 0.0, 0.0});
  const std::string down = env.render(true);
  EXPECT_TRUE(testing::is_ascii(down));
  EXPECT_LE(testing::max_columns(down), 100);
  // Hanging straight down: pivot '@', elbow 'o' and tip '*' in one column, in that order.
  const std::vector<std::string> lines = testing::lines_of(down);
  int pivot = -1, elbow = -1, tip = -1;
  std::size_t col = std::string::npos;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].find('@') != std::string::npos)
      pivot = static_cast<int>(r), col = lines[r].find('@');
    if (lines[r].find('o') != std::string::npos && lines[r].find("goal") == std::string::npos) {
      elbow = static_cast<int>(r);
      EXPECT_EQ(lines[r].find('o'), col);
    }
    if (lines[r].find('*') != std::string::npos) tip = static_cast<int>(r);
  }
  EXPECT_GT(pivot, 0);
  EXPECT_GT(elbow, pivot);
  EXPECT_GT(tip, elbow);
  EXPECT_NE(down.find("goal"), std::string::npos);
  const std::string u = env.render(false);
  EXPECT_NE(u.find("◉"), std::string::npos);
  EXPECT_NE(u.find("◆"), std::string::npos);
  EXPECT_NE(u.find("│"), std::string::npos);
  EXPECT_LE(testing::max_columns(u), 100);
}

}  // namespace
}  // namespace rl::deep
