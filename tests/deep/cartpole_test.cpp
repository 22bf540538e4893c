// CartPole-v1: single steps against Gymnasium's equations written out here, termination and
// truncation, seeded resets, option checks, rendering.
#include "deep/cartpole.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control_test_util.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

// Gymnasium's cartpole.py step, transcribed independently of the library (default constants).
CartPole::State gymnasium_step(const CartPole::State& s, int action) {
  const double gravity = 9.8, masscart = 1.0, masspole = 0.1, length = 0.5, force_mag = 10.0,
               tau = 0.02;
  const double total_mass = masspole + masscart, polemass_length = masspole * length;
  const double force = action == 1 ? force_mag : -force_mag;
  const double costheta = std::cos(s[2]), sintheta = std::sin(s[2]);
  const double temp = (force + polemass_length * s[3] * s[3] * sintheta) / total_mass;
  const double thetaacc = (gravity * sintheta - costheta * temp) /
                          (length * (4.0 / 3.0 - masspole * costheta * costheta / total_mass));
  const double xacc = temp - polemass_length * thetaacc * costheta / total_mass;
  return {s[0] + tau * s[1], s[1] + tau * xacc, s[2] + tau * s[3], s[3] + tau * thetaacc};
}

TEST(CartPole, FirstStepFromRestMatchesProblemsMd) {
  // PROBLEMS.md: from (0,0,0,0), action 1 gives (0, 0.195122, 0, −0.292683). By hand:
  // temp = 10/1.1, θ̈ = −temp / (0.5 (4/3 − 0.1/1.1)) = −14.634146, ẍ = temp − 0.05 θ̈ / 1.1
  // = 9.756098; Euler: ẋ = 0.02 ẍ, θ̇ = 0.02 θ̈.
  CartPole env;
  Rng rng = make_rng(1);
  env.set_state({0.0, 0.0, 0.0, 0.0});
  const ControlStep s = env.step(1, rng);
  ASSERT_EQ(s.observation.size(), 4u);
  EXPECT_DOUBLE_EQ(s.observation[0], 0.0);
  EXPECT_NEAR(s.observation[1], 0.195122, 5e-7);
  EXPECT_DOUBLE_EQ(s.observation[2], 0.0);
  EXPECT_NEAR(s.observation[3], -0.292683, 5e-7);
  EXPECT_NEAR(s.observation[1], 0.02 * 9.7560975609756, 1e-12);
  EXPECT_NEAR(s.observation[3], -0.02 * 14.634146341463415, 1e-12);
  EXPECT_DOUBLE_EQ(s.reward, 1.0);
  EXPECT_FALSE(s.terminated);
  EXPECT_FALSE(s.truncated);
  EXPECT_EQ(env.elapsed_steps(), 1);
  // Action 0 from rest is the mirror image.
  env.set_state({0.0, 0.0, 0.0, 0.0});
  const ControlStep left = env.step(0, rng);
  EXPECT_NEAR(left.observation[1], -0.195122, 5e-7);
  EXPECT_NEAR(left.observation[3], 0.292683, 5e-7);
}

TEST(CartPole, StepsFromGeneralStatesMatchGymnasium) {
  CartPole env;
  Rng rng = make_rng(2);
  const CartPole::State starts[] = {
      {0.1, -0.2, 0.05, 0.3}, {-1.3, 0.7, -0.15, -1.1}, {2.0, 1.5, 0.2, 2.0}};
  for (const CartPole::State& start : starts) {
    for (int a = 0; a < 2; ++a) {
      env.set_state(start);
      const ControlStep s = env.step(a, rng);
      const CartPole::State want = gymnasium_step(start, a);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.observation[i], want[i], 1e-14) << i;
    }
  }
  // A trajectory of 50 steps stays on Gymnasium's (errors would compound).
  env.set_state({0.01, 0.02, -0.03, 0.04});
  CartPole::State want = env.state();
  for (int t = 0; t < 50; ++t) {
    const int a = (t * 7 + 3) % 2;
    want = gymnasium_step(want, a);
    env.step(a, rng);
    if (env.episode_over()) break;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(env.state()[i], want[i], 1e-12);
  }
}

TEST(CartPole, TerminatesPastTheAngleAndPositionLimits) {
  CartPole env;
  Rng rng = make_rng(3);
  // θ = 0.2, θ̇ = 1: θ' = 0.2 + 0.02 = 0.22 > 0.20944: terminated, still rewarded +1.
  env.set_state({0.0, 0.0, 0.2, 1.0});
  ControlStep s = env.step(1, rng);
  EXPECT_TRUE(s.terminated);
  EXPECT_FALSE(s.truncated);
  EXPECT_DOUBLE_EQ(s.reward, 1.0);
  EXPECT_TRUE(env.episode_over());
  EXPECT_THROW(env.step(0, rng), std::logic_error);
  // θ = 0.2, θ̇ = 0.4: θ' = 0.208 < 12° = 0.2094395: not terminated.
  env.set_state({0.0, 0.0, 0.2, 0.4});
  EXPECT_FALSE(env.step(1, rng).terminated);
  // x = −2.39, ẋ = −1: x' = −2.41 < −2.4.
  env.set_state({-2.39, -1.0, 0.0, 0.0});
  EXPECT_TRUE(env.step(0, rng).terminated);
  // x = 2.39, ẋ = 0.4: x' = 2.398, inside.
  env.set_state({2.39, 0.4, 0.0, 0.0});
  EXPECT_FALSE(env.step(0, rng).terminated);
  EXPECT_NEAR(12.0 * 2.0 * M_PI / 360.0, 0.20944, 1e-5);
  EXPECT_DOUBLE_EQ(env.options().theta_threshold, 12.0 * 2.0 * M_PI / 360.0);
}

TEST(CartPole, TruncatesAtTheTimeLimit) {
  // The controller "push towards where the pole falls" (θ + 0.3 θ̇ > 0 → right) balances for 500
  // steps from rest; the 500th step is truncated, not terminated.
  CartPole env;
  Rng rng = make_rng(4);
  EXPECT_EQ(env.time_limit(), 500);
  env.set_state({0.0, 0.0, 0.0, 0.0});
  ControlStep s;
  for (int t = 0; t < 500; ++t) {
    ASSERT_FALSE(env.episode_over()) << t;
    s = env.step(env.state()[2] + 0.3 * env.state()[3] > 0.0 ? 1 : 0, rng);
    if (t < 499) {
      ASSERT_FALSE(s.truncated) << t;
    }
  }
  EXPECT_FALSE(s.terminated);
  EXPECT_TRUE(s.truncated);
  EXPECT_EQ(env.elapsed_steps(), 500);
  EXPECT_TRUE(env.episode_over());
  // reset() starts afresh.
  env.reset(rng);
  EXPECT_EQ(env.elapsed_steps(), 0);
  EXPECT_FALSE(env.episode_over());
  CartPole short_env({.time_limit = 3});
  short_env.reset(rng);
  EXPECT_FALSE(short_env.step(0, rng).truncated);
  EXPECT_FALSE(short_env.step(1, rng).truncated);
  EXPECT_TRUE(short_env.step(0, rng).truncated);
}

TEST(CartPole, SeededResetsAreUniformInPlusMinus005) {
  CartPole env;
  Rng rng = make_rng(5);
  double lo = 1.0, hi = -1.0, sum = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const std::span<const double> obs = env.reset(rng);
    for (double v : obs) {
      ASSERT_GE(v, -0.05);
      ASSERT_LT(v, 0.05);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
    }
  }
  // 16,000 draws of U[−0.05, 0.05): the extremes come within 0.001 of the ends (a miss has
  // probability (1 − 0.01)^16000 ≈ e^−160), the mean within 5 standard errors (0.0289/√16000).
  EXPECT_LT(lo, -0.049);
  EXPECT_GT(hi, 0.049);
  EXPECT_NEAR(sum / (4.0 * n), 0.0, 5.0 * 0.0289 / std::sqrt(16000.0));
  // The same seed gives the same start.
  Rng a = make_rng(9), b = make_rng(9);
  CartPole e1, e2;
  const std::span<const double> o1 = e1.reset(a);
  const std::span<const double> o2 = e2.reset(b);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(o1[i], o2[i]);
}

TEST(CartPole, RejectsBadOptionsAndActions) {
  EXPECT_THROW(CartPole({.gravity = 0.0}), InvalidOption);
  EXPECT_THROW(CartPole({.masspole = -1.0}), InvalidOption);
  EXPECT_THROW(CartPole({.tau = std::nan("")}), InvalidOption);
  EXPECT_THROW(CartPole({.theta_threshold = 4.0}), InvalidOption);
  EXPECT_THROW(CartPole({.time_limit = 0}), InvalidOption);
  try {
    CartPole({.force_mag = -2.0});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("force_mag"), std::string::npos);
  }
  CartPole env;
  Rng rng = make_rng(6);
  EXPECT_THROW(env.step(0, rng), std::logic_error);  // before reset
  env.reset(rng);
  EXPECT_THROW(env.step(2, rng), std::out_of_range);
  EXPECT_THROW(env.step(-1, rng), std::out_of_range);
  const double torque = 1.0;
  EXPECT_THROW(env.step_continuous({&torque, 1}, rng), std::logic_error);
  EXPECT_EQ(env.action_size(), 0);
}

TEST(CartPole, DescribesItsSpaces) {
  CartPole env;
  EXPECT_EQ(env.name(), "CartPole-v1");
  EXPECT_EQ(env.observation_size(), 4);
  EXPECT_EQ(env.num_actions(), 2);
  EXPECT_EQ(env.action_name(0), "left");
  EXPECT_EQ(env.action_name(1), "right");
  EXPECT_DOUBLE_EQ(env.observation_high(0), 4.8);
  EXPECT_NEAR(env.observation_high(2), 0.418879, 1e-6);  // 24°
  EXPECT_TRUE(std::isinf(env.observation_high(1)));
  EXPECT_DOUBLE_EQ(env.observation_low(0), -4.8);
  EXPECT_THROW(env.observation_high(4), std::out_of_range);
}

TEST(CartPole, RendersCartAndPole) {
  CartPole env;
  env.set_state({0.0, 0.0, 0.0, 0.0});
  const std::string upright = env.render(false);
  EXPECT_NE(upright.find("█"), std::string::npos);
  EXPECT_NE(upright.find("●"), std::string::npos);
  EXPECT_NE(upright.find("│"), std::string::npos);
  EXPECT_NE(upright.find("═"), std::string::npos);
  EXPECT_LE(testing::max_columns(upright), 100);
  const std::string ascii = env.render(true);
  EXPECT_TRUE(testing::is_ascii(ascii));
  EXPECT_NE(ascii.find("[##+##]"), std::string::npos);
  EXPECT_NE(ascii.find('|'), std::string::npos);
  EXPECT_LE(testing::max_columns(ascii), 100);
  // Leaning right (θ = 0.5 rad), the tip 'o' is right of the cart's centre '+' and '/' is drawn;
  // the cart at x = 1.2 is right of the centre of the track.
  env.set_state({1.2, 0.0, 0.5, 0.0});
  const std::string lean = env.render(true);
  EXPECT_NE(lean.find('/'), std::string::npos);
  std::size_t tip_col = 0, cart_col = 0;
  for (const std::string& line : testing::lines_of(lean)) {
    if (line.find('o') != std::string::npos && line.find("step") == std::string::npos) {
      tip_col = line.find('o');
    }
    if (line.find("[##") != std::string::npos) cart_col = line.find('+');
  }
  EXPECT_GT(cart_col, 40u);
  EXPECT_GT(tip_col, cart_col);
  // The status line shows the step and angle in degrees.
  EXPECT_NE(lean.find("theta +28.6 deg"), std::string::npos) << lean;
}

}  // namespace
}  // namespace rl::deep
