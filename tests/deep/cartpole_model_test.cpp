// The batched CartPole-v1 model against the environment itself: every column of one batched step
// equals CartPole::step from the same state, with the sign of the continuous action as the push;
// the alive flag drops exactly when the environment terminates, and a dead column earns nothing.
#include "deep/cartpole_model.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

TEST(CartPoleModel, EveryColumnEqualsTheEnvironmentsStep) {
  CartPoleModel model;
  CartPole env;
  Rng rng = make_rng(21);
  const int b = 301;
  Eigen::MatrixXd states(5, b), actions(1, b), next(5, b);
  Eigen::VectorXd rewards(b);
  for (int j = 0; j < b; ++j) {
    states(0, j) = -2.5 + 5.0 * uniform01(rng);  // some just past the track's end
    states(1, j) = -2.0 + 4.0 * uniform01(rng);
    states(2, j) = -0.25 + 0.5 * uniform01(rng);  // some past 12 degrees
    states(3, j) = -2.0 + 4.0 * uniform01(rng);
    states(4, j) = 1.0;
    actions(0, j) = -1.0 + 2.0 * uniform01(rng);
  }
  model.step(states, actions, next, rewards);
  int terminated = 0;
  for (int j = 0; j < b; ++j) {
    env.set_state({states(0, j), states(1, j), states(2, j), states(3, j)});
    const ControlStep s = env.step(actions(0, j) > 0.0 ? 1 : 0, rng);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(next(i, j), s.observation[static_cast<std::size_t>(i)], 1e-12) << j;
    EXPECT_EQ(next(4, j), s.terminated ? 0.0 : 1.0) << "column " << j;
    EXPECT_EQ(rewards(j), s.reward) << "column " << j;
    terminated += s.terminated ? 1 : 0;
  }
  EXPECT_GT(terminated, 10);  // the draw covers both outcomes
  EXPECT_LT(terminated, b - 10);
}

TEST(CartPoleModel, ADeadColumnStaysPutAndEarnsNothing) {
  CartPoleModel model;
  Eigen::MatrixXd states(5, 1), actions(1, 1), next(5, 1);
  Eigen::VectorXd rewards(1);
  states << 3.0, 1.0, 0.3, 1.0, 0.0;
  actions << 1.0;
  model.step(states, actions, next, rewards);
  EXPECT_EQ(next, states);
  EXPECT_EQ(rewards(0), 0.0);
  EXPECT_EQ(CartPoleModel::discrete_action(0.0), 0);
  EXPECT_EQ(CartPoleModel::discrete_action(1e-9), 1);
  EXPECT_THROW(CartPoleModel({.tau = -1.0}), InvalidOption);
}

}  // namespace
}  // namespace rl::deep
