// lesson-fa's hand-checkable steps of the control environments, against the environments'
// documented equations worked by hand, the tile ranges of its Mountain Car tiling, and its
// Figures 10.1 and 10.2 and greedy episode against the book and Mountain Car's equations.
#include "lessons/lesson_fa.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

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

// The cell of a cost surface nearest to (x, v): the grids span x in [-1.2, 0.6] (columns) and
// v from +0.07 (row 0) down to -0.07.
double cost_at(const rl::lessons::CostSurface& surface, double x, double v) {
  const int col = std::clamp(static_cast<int>((x + 1.2) / 1.8 * surface.cols), 0, surface.cols - 1);
  const int row =
      std::clamp(static_cast<int>((0.07 - v) / 0.14 * surface.rows), 0, surface.rows - 1);
  return surface.cost[static_cast<std::size_t>(row * surface.cols + col)];
}

TEST(LessonFaFigure101, OptimisticValuesExploreThenASpiralForms) {
  const rl::lessons::FaSettings settings;  // the book's: 8 tilings of 8 x 8, epsilon = 0
  const rl::lessons::SurfaceFigure f = rl::lessons::figure_10_1(settings, 0.5, {1, 104}, 20);
  ASSERT_EQ(f.surfaces.size(), 2U);
  EXPECT_EQ(f.surfaces[0].rows, 14);
  EXPECT_EQ(f.surfaces[0].cols, 20);
  EXPECT_EQ(f.overviews[0].rows * f.overviews[0].cols, 160);
  EXPECT_EQ(f.lengths[0], f.first_episode_steps);
  ASSERT_EQ(f.traced.size(), 20U);
  // Each traced update is eq. 10.1 with R = −1, γ = 1: target = −1 + q(S′, A′).
  for (const rl::deep::SemiGradientUpdate& u : f.traced) {
    EXPECT_DOUBLE_EQ(u.reward, -1.0);
    EXPECT_DOUBLE_EQ(u.target, -1.0 + u.discount * u.bootstrap);
  }
  // q_0 = 0 is optimistic, so the first episode wanders: the book's first episode takes 428
  // steps; any first episode takes far more than the ~110 of a learned policy.
  EXPECT_GT(f.first_episode_steps, 200);
  // After one episode, a fast rightward state at the far left was never near the path (no tile
  // in common with it), so its cost is still exactly 0.
  EXPECT_EQ(cost_at(f.surfaces[0], -1.15, 0.065), 0.0);
  // After 104 episodes (Figure 10.1's third panel): costliest at rest at the valley's bottom, and
  // cheap near the goal moving right.
  const double valley = cost_at(f.surfaces[1], -0.5, 0.0);
  const double near_goal = cost_at(f.surfaces[1], 0.45, 0.06);
  EXPECT_GT(valley, 60.0);
  EXPECT_LT(near_goal, 20.0);
}

TEST(LessonFaFigure101, TheGreedyEpisodeFollowsMountainCarsEquations) {
  const rl::lessons::FaSettings settings;
  const rl::lessons::SurfaceFigure f = rl::lessons::figure_10_1(settings, 0.5, {104});
  const rl::lessons::GreedyEpisode g = rl::lessons::greedy_episode(settings, f.agent, true);
  ASSERT_TRUE(g.reached_goal);
  ASSERT_EQ(g.positions.size(), g.actions.size() + 1);
  EXPECT_GE(g.positions.front(), -0.6);  // Gymnasium's start: x ~ U[-0.6, -0.4), v = 0
  EXPECT_LT(g.positions.front(), -0.4);
  EXPECT_EQ(g.velocities.front(), 0.0);
  // MountainCar-v0: v ← clip(v + (a − 1) 0.001 − 0.0025 cos 3x, ±0.07), x ← clip(x + v, −1.2,
  // 0.6), v ← 0 at the left wall; the goal is x ≥ 0.5.
  int turns = 0;
  for (std::size_t t = 0; t < g.actions.size(); ++t) {
    const double x = g.positions[t];
    double v = std::clamp(g.velocities[t] + (g.actions[t] - 1) * 0.001 - 0.0025 * std::cos(3 * x),
                          -0.07, 0.07);
    const double next_x = std::clamp(x + v, -1.2, 0.6);
    if (next_x == -1.2 && v < 0) v = 0.0;
    EXPECT_NEAR(g.positions[t + 1], next_x, 1e-12) << "step " << t;
    EXPECT_NEAR(g.velocities[t + 1], v, 1e-12) << "step " << t;
    EXPECT_EQ(g.positions[t + 1] >= 0.5, t + 1 == g.actions.size()) << "step " << t;
    if (t >= 1 && g.velocities[t] * g.velocities[t + 1] < 0.0) {
      ASSERT_LT(static_cast<std::size_t>(turns), g.turns.size());
      EXPECT_EQ(g.turns[static_cast<std::size_t>(turns)].step, static_cast<int>(t + 1));
      ++turns;
    }
  }
  EXPECT_EQ(static_cast<std::size_t>(turns), g.turns.size());
  EXPECT_GE(turns, 1);  // the engine cannot climb directly: it rocks at least once
  // The start, the first turn, the end.
  EXPECT_EQ(g.frames.size(), 3U);
  // The learned cost-to-go of the start estimates the steps the greedy episode takes (γ = 1,
  // −1 a step): within a third after 104 episodes of learning from those very returns.
  const double start[2] = {g.positions.front(), 0.0};
  const double steps = static_cast<double>(g.actions.size());
  EXPECT_NEAR(-f.agent.max_value(start), steps, steps / 3.0);
}

TEST(LessonFaFigure102, LargerStepSizesLearnFasterAtFirst) {
  // 4 runs of 50 episodes for alpha = 0.1/8 and 0.5/8. Over the first 50 episodes the book's
  // Figure 10.2 has 0.5/8 far below 0.1/8 (here, over 10 runs: 285 against 568 steps); the runs'
  // spread of a 50-episode mean is about 60 steps, so 4 runs keep the order with a wide margin.
  const rl::lessons::FaSettings settings;
  const std::vector<rl::lessons::AlphaCurve> curves =
      rl::lessons::figure_10_2(settings, {0.1, 0.5}, 50, 4);
  ASSERT_EQ(curves.size(), 2U);
  EXPECT_LT(curves[1].first50, curves[0].first50 - 100.0);
  for (const rl::lessons::AlphaCurve& c : curves) {
    ASSERT_EQ(c.mean.size(), 50U);
    EXPECT_GT(c.mean.front(), 400.0) << c.alpha;  // the optimistic first episode
    double sum = 0.0;
    for (const double m : c.mean) sum += m;
    EXPECT_NEAR(c.first50, sum / 50.0, 1e-9);
    EXPECT_DOUBLE_EQ(c.last, c.first50);  // fewer than 100 episodes: the last are all of them
  }
}

TEST(LessonFaFigure102, SameCurvesOnOneAndTwoThreads) {
  rl::lessons::FaSettings one;
  one.threads = 1;
  const rl::lessons::FaSettings two;
  const auto a = rl::lessons::figure_10_2(one, {0.2}, 10, 3);
  const auto b = rl::lessons::figure_10_2(two, {0.2}, 10, 3);
  EXPECT_EQ(a[0].mean, b[0].mean);
  // Run r of the curve is steps_per_episode on stream derive_seed(seed, 10), run r.
  const std::vector<double> run0 =
      rl::lessons::steps_per_episode(two, 0.2, 10, rl::derive_seed(two.seed, 10), 0);
  const std::vector<double> run1 =
      rl::lessons::steps_per_episode(two, 0.2, 10, rl::derive_seed(two.seed, 10), 1);
  const std::vector<double> run2 =
      rl::lessons::steps_per_episode(two, 0.2, 10, rl::derive_seed(two.seed, 10), 2);
  for (std::size_t e = 0; e < 10; ++e) {
    EXPECT_DOUBLE_EQ(a[0].mean[e], (run0[e] + run1[e] + run2[e]) / 3.0) << e;
  }
}

}  // namespace
