// The cross-entropy method against numbers from outside it: on a linear system with quadratic
// cost the optimal open-loop sequence is one linear solve, and CEM's mean sequence must come
// within a stated tolerance of it; the warm-start shift by hand; the elites' statistics against a
// brute-force recomputation from the population; a seed gives one plan; bad options name the
// option and its range; with Pendulum-v1's own dynamics CEM swings the pendulum up.
#include "deep/cem.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/pendulum.hpp"
#include "deep/pendulum_model.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

// x′ = a x + b₁ u₁ + b₂ u₂ (one state, two action components), r = −(q x′² + c‖u‖²).
class LinearModel final : public BatchModel {
 public:
  double a = 1.1, b1 = 0.5, b2 = -0.3, q = 1.0, c = 0.1;
  int state_size() const override { return 1; }
  int action_size() const override { return 2; }
  void step(const Eigen::Ref<const Eigen::MatrixXd>& s, const Eigen::Ref<const Eigen::MatrixXd>& u,
            Eigen::Ref<Eigen::MatrixXd> next, Eigen::Ref<Eigen::VectorXd> r) override {
    for (Eigen::Index j = 0; j < s.cols(); ++j) {
      next(0, j) = a * s(0, j) + b1 * u(0, j) + b2 * u(1, j);
      r(j) = -(q * next(0, j) * next(0, j) + c * (u(0, j) * u(0, j) + u(1, j) * u(1, j)));
    }
  }
};

// The optimal open-loop sequence of LinearModel from x0 over H steps, by one linear solve:
// x_{1:H} = F x0 + G u with F_t = a^{t+1}, G(t, 2k+i) = a^{t−k} b_i (k ≤ t); the return is
// −(q‖F x0 + G u‖² + c‖u‖²), maximised by u* = −(q GᵀG + c I)⁻¹ q Gᵀ F x0.
Eigen::VectorXd optimal_sequence(const LinearModel& m, double x0, int horizon) {
  Eigen::VectorXd f(horizon);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(horizon, 2 * horizon);
  for (int t = 0; t < horizon; ++t) {
    f(t) = std::pow(m.a, t + 1);
    for (int k = 0; k <= t; ++k) {
      g(t, 2 * k) = std::pow(m.a, t - k) * m.b1;
      g(t, 2 * k + 1) = std::pow(m.a, t - k) * m.b2;
    }
  }
  const Eigen::MatrixXd h =
      m.q * g.transpose() * g + m.c * Eigen::MatrixXd::Identity(2 * horizon, 2 * horizon);
  return h.ldlt().solve(-m.q * g.transpose() * f * x0);
}

double predicted_return(LinearModel& m, double x0, const Eigen::VectorXd& u) {
  SequenceEvaluator evaluator;
  Eigen::VectorXd start(1), r(1);
  start << x0;
  evaluator.evaluate(m, start, u, r);
  return r(0);
}

ActionBox box2(double bound) {
  return {.low = Eigen::VectorXd::Constant(2, -bound), .high = Eigen::VectorXd::Constant(2, bound)};
}

TEST(Cem, FindsTheOptimalSequenceOfALinearQuadraticProblem) {
  LinearModel m;
  const int horizon = 4;
  const double x0 = 2.0;
  const Eigen::VectorXd u_star = optimal_sequence(m, x0, horizon);
  ASSERT_LT(u_star.cwiseAbs().maxCoeff(), 4.0);  // inside the box: the unconstrained optimum
  CemPlanner cem({.horizon = horizon,
                  .population = 400,
                  .elite_fraction = 0.1,
                  .iterations = 25,
                  .initial_std = 1.0},
                 box2(5.0));
  Rng rng = make_rng(3);
  Eigen::VectorXd start(1);
  start << x0;
  const CemPlan& plan = cem.plan(m, start, rng);
  // The return is a concave quadratic; CEM's mean settles where the elites concentrate, up to
  // where σ collapsed. Measured over seeds 1-10: at most 7.3e-3 (median 2e-4); 0.03 is four times
  // the worst.
  EXPECT_LT((plan.mean - u_star).cwiseAbs().maxCoeff(), 0.03)
      << "CEM " << plan.mean.transpose() << "\nexact " << u_star.transpose();
  const double best = predicted_return(m, x0, u_star);
  const double found = predicted_return(m, x0, plan.mean);
  EXPECT_LE(found, best + 1e-12);  // nothing beats the optimum
  EXPECT_GT(found, best - 1e-3 * std::abs(best));
  EXPECT_EQ(plan.action, plan.mean.head(2));
  // The elites' spread of the first action shrinks from the initial σ (5) to almost nothing.
  EXPECT_GT(plan.iterations.front().elite_first_std.maxCoeff(), 0.5);
  EXPECT_LT(plan.iterations.back().elite_first_std.maxCoeff(), 0.02);
  EXPECT_LT(plan.iterations.front().elite_mean_return, plan.iterations.back().elite_mean_return);
}

TEST(Cem, AnOptimumOutsideTheBoxEndsOnTheBound) {
  LinearModel m;
  const Eigen::VectorXd u_star = optimal_sequence(m, 20.0, 3);
  ASSERT_GT(u_star.cwiseAbs().maxCoeff(), 2.0);
  CemPlanner cem({.horizon = 3, .population = 200, .iterations = 10}, box2(1.0));
  Rng rng = make_rng(4);
  Eigen::VectorXd start(1);
  start << 20.0;
  const CemPlan& plan = cem.plan(m, start, rng);
  EXPECT_LE(plan.mean.cwiseAbs().maxCoeff(), 1.0);  // every sample is clipped to the box
  // Pushing x down as hard as allowed: u₁ = −1 (b₁ > 0), u₂ = +1 (b₂ < 0) at the first step.
  EXPECT_NEAR(plan.action(0), -1.0, 0.01);
  EXPECT_NEAR(plan.action(1), 1.0, 0.01);
}

TEST(Cem, ElitesAreTheBestCandidatesAndTheirStatisticsAreRecorded) {
  LinearModel m;
  CemPlanner cem({.horizon = 3, .population = 50, .elite_fraction = 0.2, .iterations = 1},
                 box2(2.0));
  EXPECT_EQ(cem.elites(), 10);
  Rng rng = make_rng(5);
  Eigen::VectorXd start(1);
  start << 1.0;
  const CemPlan& plan = cem.plan(m, start, rng);
  // Brute force: every candidate's return one at a time, the ten best by sorting.
  const Eigen::MatrixXd& pop = cem.population();
  std::vector<std::pair<double, int>> scored;
  for (int i = 0; i < pop.cols(); ++i) {
    const double r = predicted_return(m, 1.0, pop.col(i));
    EXPECT_NEAR(r, cem.returns()(i), 1e-12);
    scored.emplace_back(-r, i);
  }
  std::sort(scored.begin(), scored.end());
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(pop.rows());
  double mean_return = 0.0;
  for (int e = 0; e < 10; ++e) {
    mean += pop.col(scored[static_cast<std::size_t>(e)].second);
    mean_return -= scored[static_cast<std::size_t>(e)].first;
  }
  mean /= 10.0;
  Eigen::VectorXd var = Eigen::VectorXd::Zero(pop.rows());
  for (int e = 0; e < 10; ++e)
    var += (pop.col(scored[static_cast<std::size_t>(e)].second) - mean).array().square().matrix();
  var /= 10.0;
  EXPECT_NEAR((plan.mean - mean).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(plan.iterations[0].elite_mean_return, mean_return / 10.0, 1e-12);
  EXPECT_NEAR(plan.iterations[0].best_return, -scored[0].first, 1e-12);
  EXPECT_NEAR(plan.iterations[0].elite_first_mean(1), mean(1), 1e-12);
  EXPECT_NEAR(plan.iterations[0].elite_first_std(0), std::sqrt(var(0)), 1e-12);
  // After plan() the warm start is the shifted mean, σ back to its initial value.
  EXPECT_NEAR(cem.mean()(0), mean(2), 1e-12);
  EXPECT_EQ(cem.stddev(), Eigen::VectorXd::Constant(6, 2.0));
}

TEST(Cem, ShiftMovesTheSequenceOneStepAndReinitialisesTheLast) {
  const ActionBox box{.low = (Eigen::VectorXd(2) << -1.0, 0.0).finished(),
                      .high = (Eigen::VectorXd(2) << 3.0, 10.0).finished()};
  CemPlanner cem({.horizon = 4, .population = 10, .initial_std = 0.5}, box);
  EXPECT_EQ(cem.mean(), (Eigen::VectorXd(8) << 1, 5, 1, 5, 1, 5, 1, 5).finished());  // middles
  EXPECT_EQ(cem.stddev(), (Eigen::VectorXd(8) << 1, 2.5, 1, 2.5, 1, 2.5, 1, 2.5).finished());
  cem.set_mean((Eigen::VectorXd(8) << 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5).finished());
  cem.shift();
  EXPECT_EQ(cem.mean(), (Eigen::VectorXd(8) << 1, 1.5, 2, 2.5, 3, 3.5, 1, 5).finished());
  cem.shift();
  EXPECT_EQ(cem.mean(), (Eigen::VectorXd(8) << 2, 2.5, 3, 3.5, 1, 5, 1, 5).finished());
  cem.reset();
  EXPECT_EQ(cem.mean(), (Eigen::VectorXd(8) << 1, 5, 1, 5, 1, 5, 1, 5).finished());
  EXPECT_THROW(cem.set_mean(Eigen::VectorXd::Zero(6)), InvalidOption);
}

TEST(Cem, TheSameSeedGivesTheSamePlan) {
  PendulumModel model;
  const CemOptions o{.horizon = 10, .population = 40, .iterations = 3};
  CemPlanner a(o, model.action_box()), b(o, model.action_box()), c(o, model.action_box());
  Rng ra = make_rng(7), rb = make_rng(7), rc = make_rng(8);
  const Eigen::Vector2d s(2.5, -0.5);
  for (int step = 0; step < 3; ++step) {  // through the warm start too
    const CemPlan pa = a.plan(model, s, ra);
    const CemPlan& pb = b.plan(model, s, rb);
    EXPECT_EQ(pa.mean, pb.mean);
    EXPECT_EQ(pa.iterations.back().elite_mean_return, pb.iterations.back().elite_mean_return);
    EXPECT_NE(pa.mean, c.plan(model, s, rc).mean);
  }
}

TEST(Cem, BadOptionsNameTheOptionAndItsRange) {
  const ActionBox box = PendulumModel().action_box();
  const auto message = [&](const CemOptions& o) {
    try {
      const CemPlanner planner(o, box);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message({.population = 0}),
              HasSubstr("CemOptions.population = 0: allowed: a whole number >= 2"));
  EXPECT_THAT(message({.horizon = 0}),
              HasSubstr("CemOptions.horizon = 0: allowed: a whole number >= 1"));
  EXPECT_THAT(message({.elite_fraction = 0.0}),
              HasSubstr("CemOptions.elite_fraction = 0: allowed: (0, 1]"));
  EXPECT_THAT(message({.elite_fraction = 1.5}),
              HasSubstr("CemOptions.elite_fraction = 1.5: allowed: (0, 1]"));
  EXPECT_THAT(message({.elite_fraction = std::numeric_limits<double>::quiet_NaN()}),
              HasSubstr("CemOptions.elite_fraction = nan: allowed: (0, 1]"));
  EXPECT_THAT(message({.iterations = 0}),
              HasSubstr("CemOptions.iterations = 0: allowed: a whole number >= 1"));
  EXPECT_THAT(message({.initial_std = std::numeric_limits<double>::quiet_NaN()}),
              HasSubstr("CemOptions.initial_std = nan: allowed: a finite number > 0"));
  EXPECT_THAT(message({.initial_std = -1.0}), HasSubstr("CemOptions.initial_std = -1"));
  EXPECT_THAT(message({.smoothing = 1.0}), HasSubstr("CemOptions.smoothing = 1: allowed: [0, 1)"));
  EXPECT_EQ(message({.population = 10, .elite_fraction = 1.0}), "no exception");
  const ActionBox bad{.low = Eigen::VectorXd::Constant(1, 1.0),
                      .high = Eigen::VectorXd::Constant(1, 1.0)};
  EXPECT_THROW(CemPlanner({}, bad), InvalidOption);
  CemPlanner one_dim({.horizon = 2, .population = 4}, box);
  LinearModel two_dim;
  Rng rng = make_rng(1);
  EXPECT_THROW(one_dim.plan(two_dim, Eigen::VectorXd::Zero(1), rng), InvalidOption);
}

// Receding-horizon CEM with the true model from hanging straight down: the pendulum is swung up
// and held (measured over seeds 1-5: within 0.1 rad of upright from step 58-61 on, and within
// 0.05 rad from step 110 on).
TEST(Cem, SwingsThePendulumUpWithItsOwnDynamics) {
  PendulumModel model;
  Pendulum env;
  CemPlanner cem({.horizon = 25, .population = 100, .iterations = 4}, model.action_box());
  Rng rng = make_rng(9);
  env.set_state({std::numbers::pi, 0.0});
  double worst_late = 0.0;
  for (int t = 0; t < 150; ++t) {
    const Eigen::Vector2d s(env.state()[0], env.state()[1]);
    const std::span<const double> a = cem.act(model, s, rng);
    env.step_torque(a[0]);
    if (t >= 120)
      worst_late = std::max(worst_late, std::abs(Pendulum::normalize_angle(env.state()[0])));
  }
  EXPECT_LT(worst_late, 0.1);
}

}  // namespace
}  // namespace rl::deep
