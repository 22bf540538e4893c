// Random shooting against brute force: the chosen candidate is the maximum of the returns of all
// candidates, each recomputed by running Pendulum-v1 itself (set_state, step_torque); samples stay
// in the box; a seed gives one plan; bad options name the option and its range.
#include "deep/random_shooting.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/pendulum.hpp"
#include "deep/pendulum_model.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

TEST(RandomShooting, ChoosesTheBestCandidateByBruteForce) {
  PendulumModel model;
  RandomShootingPlanner rs({.horizon = 12, .population = 64}, model.action_box());
  Rng rng = make_rng(2);
  const Eigen::Vector2d s(2.0, 1.0);
  const RandomShootingPlan& plan = rs.plan(model, s, rng);
  const Eigen::MatrixXd& pop = rs.population();
  ASSERT_EQ(pop.rows(), 12);
  ASSERT_EQ(pop.cols(), 64);
  EXPECT_LE(pop.maxCoeff(), 2.0);
  EXPECT_GE(pop.minCoeff(), -2.0);
  Pendulum env;
  int best = -1;
  double best_return = -1e300, sum = 0.0;
  for (int i = 0; i < pop.cols(); ++i) {
    env.set_state({s(0), s(1)});
    double r = 0.0;
    for (int t = 0; t < pop.rows(); ++t) r += env.step_torque(pop(t, i)).reward;
    EXPECT_NEAR(rs.returns()(i), r, 1e-9) << "candidate " << i;
    sum += r;
    if (r > best_return) {
      best_return = r;
      best = i;
    }
  }
  EXPECT_EQ(plan.best, best);
  EXPECT_NEAR(plan.best_return, best_return, 1e-9);
  EXPECT_NEAR(plan.mean_return, sum / 64.0, 1e-9);
  EXPECT_EQ(plan.action(0), pop(0, best));
}

TEST(RandomShooting, TheSameSeedGivesTheSamePlan) {
  PendulumModel model;
  RandomShootingPlanner a({.horizon = 5, .population = 20}, model.action_box());
  RandomShootingPlanner b({.horizon = 5, .population = 20}, model.action_box());
  Rng ra = make_rng(4), rb = make_rng(4);
  const Eigen::Vector2d s(1.0, 0.0);
  const std::span<const double> x = a.act(model, s, ra);
  const std::span<const double> y = b.act(model, s, rb);
  EXPECT_EQ(x[0], y[0]);
  EXPECT_EQ(a.population(), b.population());
}

TEST(RandomShooting, BadOptionsNameTheOptionAndItsRange) {
  const ActionBox box = PendulumModel().action_box();
  try {
    RandomShootingPlanner({.population = 0}, box);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("RandomShootingOptions.population = 0: allowed: a whole number >= 1"));
  }
  try {
    RandomShootingPlanner({.horizon = 0}, box);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("RandomShootingOptions.horizon = 0: allowed: a whole number >= 1"));
  }
}

}  // namespace
}  // namespace rl::deep
