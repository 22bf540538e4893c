// The batched Pendulum-v1 model against the environment itself: every column of one batched step
// equals Pendulum::step_torque from the same state (set_state), on random states, including
// unwrapped angles, speeds beyond the limit and torques beyond the bounds.
#include "deep/pendulum_model.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

TEST(PendulumModel, EveryColumnEqualsTheEnvironmentsStep) {
  PendulumModel model;
  Pendulum env;
  Rng rng = make_rng(11);
  const int b = 257;
  Eigen::MatrixXd states(2, b), actions(1, b), next(2, b);
  Eigen::VectorXd rewards(b);
  for (int j = 0; j < b; ++j) {
    states(0, j) = -12.0 + 24.0 * uniform01(rng);  // several turns either way
    states(1, j) = -9.0 + 18.0 * uniform01(rng);   // beyond max_speed too
    actions(0, j) = -3.0 + 6.0 * uniform01(rng);   // beyond max_torque too
  }
  model.step(states, actions, next, rewards);
  for (int j = 0; j < b; ++j) {
    env.set_state({states(0, j), states(1, j)});
    const ControlStep s = env.step_torque(actions(0, j));
    EXPECT_NEAR(rewards(j), s.reward, 1e-12) << "column " << j;
    EXPECT_NEAR(next(0, j), env.state()[0], 1e-12) << "column " << j;
    EXPECT_NEAR(next(1, j), env.state()[1], 1e-12) << "column " << j;
  }
}

TEST(PendulumModel, FollowsTheEnvironmentOverAnEpisodeWithOtherConstants) {
  const PendulumOptions o{.gravity = 9.81, .mass = 1.3, .length = 0.8, .dt = 0.04};
  PendulumModel model(o);
  Pendulum env(o);
  Rng rng = make_rng(12);
  env.reset(rng);
  Eigen::MatrixXd state(2, 1), action(1, 1), next(2, 1);
  Eigen::VectorXd reward(1);
  state << env.state()[0], env.state()[1];
  for (int t = 0; t < 200; ++t) {
    action(0, 0) = -2.0 + 4.0 * uniform01(rng);
    model.step(state, action, next, reward);
    const ControlStep s = env.step_torque(action(0, 0));
    ASSERT_NEAR(reward(0), s.reward, 1e-12) << "step " << t;
    ASSERT_NEAR(next(0, 0), env.state()[0], 1e-12) << "step " << t;
    ASSERT_NEAR(next(1, 0), env.state()[1], 1e-12) << "step " << t;
    state = next;
  }
}

TEST(PendulumModel, ValidatesItsOptionsAsTheEnvironment) {
  EXPECT_THROW(PendulumModel({.dt = 0.0}), InvalidOption);
  const ActionBox box = PendulumModel({.max_torque = 1.5}).action_box();
  EXPECT_EQ(box.low(0), -1.5);
  EXPECT_EQ(box.high(0), 1.5);
}

}  // namespace
}  // namespace rl::deep
