// Model-based RL: the observation reward equals Pendulum-v1's own; one random and one MPC
// iteration keep every transition, measure the k-step error on the new episode before training
// on it, and a seed gives one run; bad options name the option.
#include "deep/model_based_rl.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

TEST(ModelBasedRl, TheObservationRewardIsPendulumsOwn) {
  Pendulum env;
  Rng rng = make_rng(1);
  const BatchReward reward = pendulum_observation_reward();
  const int b = 100;
  Eigen::MatrixXd obs(3, b), u(1, b), next(3, b);
  Eigen::VectorXd r(b);
  std::vector<double> expected;
  for (int j = 0; j < b; ++j) {
    const double theta = -9.0 + 18.0 * uniform01(rng), theta_dot = -8.0 + 16.0 * uniform01(rng);
    env.set_state({theta, theta_dot});
    obs.col(j) = as_vector(env.observation());
    u(0, j) = -3.0 + 6.0 * uniform01(rng);
    expected.push_back(env.step_torque(u(0, j)).reward);
  }
  reward(obs, u, next, r);
  for (int j = 0; j < b; ++j) EXPECT_NEAR(r(j), expected[static_cast<std::size_t>(j)], 1e-12);
}

ModelBasedOptions small() {
  ModelBasedOptions o;
  o.ensemble = {.members = 2, .hidden = {16}};
  o.cem = {.horizon = 5, .population = 20, .iterations = 2};
  o.random_steps = 200;
  o.first_gradient_steps = 100;
  o.gradient_steps = 50;
  o.error_horizon = 4;
  return o;
}

TEST(ModelBasedRl, IterationsCollectMeasureAndFit) {
  Rng rng = make_rng(2);
  ModelBasedRl mb(std::make_unique<Pendulum>(), pendulum_observation_reward(), small(), rng);
  const std::vector<ModelBasedIteration> its = mb.run(400, rng);
  ASSERT_EQ(its.size(), 2u);
  EXPECT_EQ(its[0].iteration, 0);
  EXPECT_EQ(its[0].steps, 200);
  EXPECT_TRUE(its[0].prediction_rmse.empty());  // no model before the random data
  EXPECT_EQ(its[0].training.gradient_steps, 100);
  EXPECT_EQ(its[1].steps, 400);
  EXPECT_EQ(its[1].episode_ends, std::vector<long long>{400});
  EXPECT_EQ(its[1].dataset_size, 400);
  EXPECT_EQ(mb.dataset().size(), 400);
  ASSERT_EQ(its[1].prediction_rmse.size(), 4u);
  for (double e : its[1].prediction_rmse) EXPECT_TRUE(std::isfinite(e) && e > 0.0);
  // The dataset holds the real transitions: s′ of one is s of the next within an episode.
  const auto s = mb.dataset().states();
  const auto s2 = mb.dataset().next_states();
  EXPECT_EQ(s.col(1), s2.col(0));
  EXPECT_EQ(s.col(300), s2.col(299));
  EXPECT_NEAR(s(0, 250) * s(0, 250) + s(1, 250) * s(1, 250), 1.0, 1e-12);  // (cos, sin, θ̇)
  // A seed gives one run.
  Rng again = make_rng(2);
  ModelBasedRl mb2(std::make_unique<Pendulum>(), pendulum_observation_reward(), small(), again);
  const std::vector<ModelBasedIteration> its2 = mb2.run(400, again);
  EXPECT_EQ(its2[1].episode_returns, its[1].episode_returns);
  EXPECT_EQ(its2[1].prediction_rmse, its[1].prediction_rmse);
}

TEST(ModelBasedRl, BadOptionsNameTheOption) {
  Rng rng = make_rng(3);
  ModelBasedOptions o = small();
  o.random_steps = 0;
  try {
    ModelBasedRl mb(std::make_unique<Pendulum>(), pendulum_observation_reward(), o, rng);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("ModelBasedOptions.random_steps = 0: allowed: a whole number >= 1"));
  }
  o = small();
  o.cem.population = 0;
  EXPECT_THROW(ModelBasedRl(std::make_unique<Pendulum>(), pendulum_observation_reward(), o, rng),
               InvalidOption);
}

}  // namespace
}  // namespace rl::deep
