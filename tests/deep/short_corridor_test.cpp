// The short corridor with switched actions (Sutton & Barto Example 13.1): the dynamics by hand,
// the closed-form v0(p) against a linear solve of the Bellman equations and against Monte Carlo
// episodes at fixed p, and the optimum p* = 2 − √2, v0(p*) = −(6 + 4√2) ≈ −11.657.
#include "deep/short_corridor.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

constexpr Action R = ShortCorridor::kRight;
constexpr Action L = ShortCorridor::kLeft;

TEST(ShortCorridor, DynamicsAsInTheBook) {
  // States 0 and 2: right → right, left → left (0 bumps into the wall); state 1 reversed.
  EXPECT_EQ(ShortCorridor::next_state(0, R), 1);
  EXPECT_EQ(ShortCorridor::next_state(0, L), 0);
  EXPECT_EQ(ShortCorridor::next_state(1, R), 0);
  EXPECT_EQ(ShortCorridor::next_state(1, L), 2);
  EXPECT_EQ(ShortCorridor::next_state(2, R), 3);
  EXPECT_EQ(ShortCorridor::next_state(2, L), 1);
  EXPECT_THROW(ShortCorridor::next_state(0, 2), std::out_of_range);
  EXPECT_THROW(ShortCorridor::next_state(3, R), std::out_of_range);
}

TEST(ShortCorridor, ShortestEpisodeIsRightLeftRight) {
  ShortCorridor env;
  Rng rng = make_rng(1);
  EXPECT_THROW(env.step(R, rng), std::logic_error);  // before reset()
  EXPECT_EQ(env.reset(rng), 0);
  const rl::mdp::StepResult a = env.step(R, rng);
  EXPECT_EQ(a.next, 1);
  EXPECT_DOUBLE_EQ(a.reward, -1.0);
  EXPECT_FALSE(a.terminated);
  EXPECT_EQ(env.step(L, rng).next, 2);
  const rl::mdp::StepResult c = env.step(R, rng);
  EXPECT_EQ(c.next, ShortCorridor::kGoal);
  EXPECT_TRUE(c.terminated);
  EXPECT_FALSE(c.truncated);
  EXPECT_THROW(env.step(R, rng), std::logic_error);  // after the goal
  EXPECT_EQ(env.legal_actions(1).size(), 2u);
  EXPECT_EQ(env.action_name(R), "right");
  EXPECT_EQ(env.state_name(1), "1 (switched)");
}

// The three Bellman equations (I − P) v = r solved by Eigen, P the transition matrix of
// π(right) = p among the non-terminal states 0, 1, 2 (rows: from; columns: to).
Eigen::Vector3d bellman_solve(double p) {
  const double q = 1.0 - p;
  Eigen::Matrix3d P;
  P << q, p, 0.0,   // state 0: left stays, right → 1
      p, 0.0, q,    // state 1 (switched): right → 0, left → 2
      0.0, q, 0.0;  // state 2: left → 1, right → goal
  return (Eigen::Matrix3d::Identity() - P).partialPivLu().solve(-Eigen::Vector3d::Ones());
}

TEST(ShortCorridor, ClosedFormMatchesTheBellmanEquations) {
  for (const double p : {0.05, 0.2, 0.5, 2.0 - std::sqrt(2.0), 0.9, 0.99}) {
    const Eigen::Vector3d v = bellman_solve(p);
    EXPECT_NEAR(short_corridor_start_value(p), v(0), 1e-9 * std::abs(v(0))) << "p = " << p;
    const std::array<double, 3> all = short_corridor_values(p);
    for (int s = 0; s < 3; ++s)
      EXPECT_NEAR(all[static_cast<size_t>(s)], v(s), 1e-9 * std::abs(v(s)));
  }
  EXPECT_DOUBLE_EQ(short_corridor_start_value(0.5), -12.0);  // (1 − 4)/(0.5·0.5)
}

TEST(ShortCorridor, ClosedFormMatchesMonteCarloEpisodes) {
  // 20,000 episodes at fixed p; the tolerance is 4 standard errors of the mean, from the
  // sample standard deviation of the returns (a two-sided 4σ band fails with prob. < 1e-4).
  for (const double p : {0.3, 0.5, 0.8}) {
    ShortCorridor env;
    Rng rng = make_rng(7, static_cast<std::uint64_t>(p * 100));
    const int episodes = 20000;
    double sum = 0.0, squares = 0.0;
    for (int e = 0; e < episodes; ++e) {
      env.reset(rng);
      double g = 0.0;
      for (;;) {
        const Action a = uniform01(rng) < p ? R : L;
        const rl::mdp::StepResult r = env.step(a, rng);
        g += r.reward;
        if (r.terminated) break;
      }
      sum += g;
      squares += g * g;
    }
    const double mean = sum / episodes;
    const double stdev = std::sqrt(squares / episodes - mean * mean);
    const double standard_error = stdev / std::sqrt(static_cast<double>(episodes));
    EXPECT_NEAR(mean, short_corridor_start_value(p), 4.0 * standard_error) << "p = " << p;
  }
}

TEST(ShortCorridor, OptimumIsTwoMinusRootTwo) {
  const double p_star = short_corridor_optimal_probability();
  EXPECT_NEAR(p_star, 2.0 - std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(p_star, 0.5858, 1e-4);  // the book's figure annotation
  const double v_star = short_corridor_start_value(p_star);
  EXPECT_NEAR(v_star, -(6.0 + 4.0 * std::sqrt(2.0)), 1e-9);
  EXPECT_NEAR(v_star, -11.657, 1e-3);  // "about −11.6" in the book
  // It is a maximum: every other p on a grid is worse.
  for (double p = 0.01; p < 1.0; p += 0.01) {
    if (std::abs(p - p_star) > 1e-3) {
      EXPECT_LT(short_corridor_start_value(p), v_star);
    }
  }
}

TEST(ShortCorridor, RejectsProbabilitiesOutsideTheOpenInterval) {
  for (const double p : {0.0, 1.0, -0.5, 1.5, std::nan("")}) {
    try {
      short_corridor_start_value(p);
      ADD_FAILURE() << "no throw for p = " << p;
    } catch (const InvalidOption& e) {
      EXPECT_NE(std::string(e.what()).find("p = pi(right)"), std::string::npos) << e.what();
    }
    EXPECT_THROW(short_corridor_values(p), InvalidOption);
  }
}

}  // namespace
}  // namespace rl::deep
