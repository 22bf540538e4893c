#include "tabular/q_value_iteration.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

using ::testing::ElementsAre;

TEST(QValueIteration, FirstSweepsByHand) {
  // Two-state model, γ = 0.5. Q₁ = r: Q(0,stay) = 1, Q(0,go) = 2.
  // Q₂(0,stay) = 1 + 0.5 max Q₁(0,·) = 2;  Q₂(0,go) = 2 (terminal).
  const auto mdp = testing::two_state_model();
  const QValueIterationResult one = q_value_iteration(mdp, {.gamma = 0.5, .max_sweeps = 1});
  EXPECT_DOUBLE_EQ(one.q(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(one.q(0, 1), 2.0);
  const QValueIterationResult two = q_value_iteration(mdp, {.gamma = 0.5, .max_sweeps = 2});
  EXPECT_DOUBLE_EQ(two.q(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(two.q(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(two.values[0], 2.0);
  EXPECT_THAT(two.optimal_actions[0], ElementsAre(0, 1));
  EXPECT_TRUE(std::isinf(two.q(1, 0)));  // terminal
}

TEST(QValueIteration, AgreesWithValueIterationOnRandomModelsAndGridworlds) {
  std::vector<std::pair<mdp::FiniteMdp, double>> models;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    models.emplace_back(testing::random_test_mdp(40, 3, seed, 2), 0.9);
  }
  models.emplace_back(mdp::sutton_barto_gridworld_3_5(), 0.9);
  models.emplace_back(mdp::small_gridworld_4_1(), 1.0);
  for (const auto& [mdp, gamma] : models) {
    const QValueIterationResult q = q_value_iteration(mdp, {.gamma = gamma, .theta = 1e-12});
    const ValueIterationResult v = value_iteration(mdp, {.gamma = gamma, .theta = 1e-12});
    ASSERT_TRUE(q.converged && v.converged);
    EXPECT_LT((q.values - v.values).lpNorm<Eigen::Infinity>(), 1e-9);
    // q* = r + γ P v* (eq. 4.6) for every legal pair.
    const ActionValues expected = action_values(mdp, v.values, gamma);
    for (State s = 0; s < mdp.num_states(); ++s) {
      for (Action a : mdp.legal_actions(s)) EXPECT_NEAR(q.q(s, a), expected(s, a), 1e-9);
    }
    EXPECT_EQ(q.optimal_actions, v.optimal_actions);
  }
}

TEST(QValueIteration, DivergenceIsReportedAndBadOptionsRejected) {
  const auto mdp = mdp::sutton_barto_gridworld_3_5();
  const QValueIterationResult r = q_value_iteration(mdp, {.gamma = 1.0, .max_sweeps = 100});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.sweeps, 100);
  EXPECT_THROW(q_value_iteration(mdp, {.gamma = 3.0}), InvalidOption);
  EXPECT_THROW(q_value_iteration(mdp, {.max_sweeps = 0}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
