// The projection method against exact linear solves of μ(π) and the feature gridworld's expert.
#include "tabular/apprenticeship.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "mdp/policy.hpp"
#include "tabular/irl_problem.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// μ(π) = Φᵀ d with d = (I − γ P^πᵀ)⁻¹ d0 the discounted occupancy of the non-terminal states
// (P^π omits transitions into terminal states), by a dense LU solve.
Eigen::VectorXd exact_mu(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                         const Eigen::MatrixXd& features, const Eigen::VectorXd& d0, double gamma) {
  const Eigen::MatrixXd p = Eigen::MatrixXd(mdp::transition_matrix(mdp, pi));
  const int n = mdp.num_states();
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n) - gamma * p.transpose();
  const Eigen::VectorXd occupancy = a.partialPivLu().solve(d0);
  return features.transpose() * occupancy;
}

TEST(Apprenticeship, FeatureExpectationsEqualTheLinearSolve) {
  // Slippery moves, so that P^π has several entries per row.
  const FeatureGridworld world = feature_gridworld({.slip = 0.2});
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(world.mdp.num_states());
  for (const State s : world.demo_starts)
    d0[s] = 1.0 / static_cast<double>(world.demo_starts.size());
  const mdp::TabularPolicy uniform = mdp::TabularPolicy::uniform(world.mdp);
  const mdp::TabularPolicy optimal =
      value_iteration(state_reward_mdp(world.mdp, world.features * world.true_theta),
                      {.gamma = 0.9})
          .policy;
  for (const mdp::TabularPolicy* pi : {&uniform, &optimal}) {
    for (const double gamma : {0.0, 0.5, 0.95}) {
      const Eigen::VectorXd mu =
          discounted_feature_expectations(world.mdp, *pi, world.features, d0, gamma);
      const Eigen::VectorXd exact = exact_mu(world.mdp, *pi, world.features, d0, gamma);
      EXPECT_LT((mu - exact).norm(), 1e-9) << "gamma " << gamma;
    }
  }
  // γ = 0: just the start's features.
  EXPECT_NEAR(discounted_feature_expectations(world.mdp, uniform, world.features, d0, 0.0)[0], 1.0,
              1e-12);
}

TEST(Apprenticeship, EmpiricalFeaturesByHand) {
  const FeatureGridworld world = feature_gridworld();
  // (4,1) is mud, (3,1) and (3,0) are not; then G at (0,0) would end it. Up, left.
  const std::vector<Demonstration> demos = {Demonstration{{41, 31, 30}, {0, 2}},
                                            Demonstration{{30}, {}}};
  // Demonstration 1: (1,1) + 0.5 (1,0) + 0.25 (1,0) = (1.75, 1); demonstration 2: (1, 0).
  const Eigen::VectorXd mu = empirical_discounted_features(world.mdp, world.features, demos, 0.5);
  EXPECT_NEAR(mu[0], (1.75 + 1.0) / 2, 1e-12);
  EXPECT_NEAR(mu[1], 0.5, 1e-12);
}

struct Expert {
  FeatureGridworld world = feature_gridworld();
  std::vector<Demonstration> demos;
};

const Expert& expert() {
  static const Expert e = [] {
    Expert out;
    const mdp::TabularPolicy pi =
        value_iteration(state_reward_mdp(out.world.mdp, out.world.features * out.world.true_theta),
                        {.gamma = 1.0})
            .policy;
    Rng rng(5);
    out.demos = sample_demonstrations(out.world.mdp, pi, out.world.demo_starts, 50, 30, rng);
    return out;
  }();
  return e;
}

// The projection reaches μ_E within ε; each μ̄ is the mixture of the policies found, with the
// weights it reports; the distance to μ_E never grows (a projection onto a segment with μ̄ at one
// end); every w⁽ⁱ⁾ is μ_E − μ̄⁽ⁱ⁻¹⁾.
TEST(Apprenticeship, ProjectionReachesTheExpertsFeatureExpectations) {
  const Expert& e = expert();
  const double eps = 0.005;
  const ApprenticeshipResult r = apprenticeship_projection(e.world.mdp, e.world.features, e.demos,
                                                           {.gamma = 0.95, .epsilon = eps});
  ASSERT_TRUE(r.converged);
  // π⁽¹⁾ alone comes within 0.012 of μ_E (measured); two more projections are needed for 0.005.
  EXPECT_GE(r.iterations.size(), 3u);
  EXPECT_LE(r.iterations.size(), 10u);
  const ApprenticeshipIteration& last = r.iterations.back();
  EXPECT_LE((r.expert_mu - last.mu_bar).norm(), eps);
  EXPECT_LE(last.distance, eps);
  for (std::size_t i = 1; i < r.iterations.size(); ++i) {
    EXPECT_LE(r.iterations[i].distance, r.iterations[i - 1].distance + 1e-12);
    EXPECT_LT((r.iterations[i].weights - (r.expert_mu - r.iterations[i - 1].mu_bar)).norm(), 1e-12);
    EXPECT_NEAR(r.iterations[i].margin, r.iterations[i - 1].distance, 1e-12);
  }
  ASSERT_EQ(r.mixture.size(), r.iterations.size());
  Eigen::VectorXd mixed = Eigen::VectorXd::Zero(2);
  double total = 0.0;
  for (std::size_t j = 0; j < r.mixture.size(); ++j) {
    EXPECT_GE(r.mixture[j], 0.0);
    total += r.mixture[j];
    mixed += r.mixture[j] * r.iterations[j].mu;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_LT((mixed - last.mu_bar).norm(), 1e-9);
  // The first policy is uniform; its μ is far from the expert's.
  EXPECT_GT(r.iterations.front().margin, 1.0);
}

TEST(Apprenticeship, RejectsBadOptions) {
  const Expert& e = expert();
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string("no exception");
  };
  auto run = [&](const ApprenticeshipOptions& options) {
    apprenticeship_projection(e.world.mdp, e.world.features, e.demos, options);
  };
  EXPECT_THROW(run({.gamma = 1.0}), InvalidOption);
  EXPECT_THAT(message([&] { run({.gamma = 1.0}); }),
              AllOf(HasSubstr("ApprenticeshipOptions.gamma = 1"), HasSubstr("[0, 1)")));
  EXPECT_THROW(run({.epsilon = 0.0}), InvalidOption);
  EXPECT_THROW(run({.max_iterations = 0}), InvalidOption);
  EXPECT_THROW(run({.feature_tolerance = 0.0}), InvalidOption);
  EXPECT_THROW(apprenticeship_projection(e.world.mdp, e.world.features.leftCols(0), e.demos),
               InvalidModel);
  EXPECT_THROW(apprenticeship_projection(e.world.mdp, e.world.features, {}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
