// The catalogue of control environments, and what every environment promises through the
// abstract interface: sizes, bounds, reset/step bookkeeping, the time limit, rendering width.
#include "deep/control_environments.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control_test_util.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

TEST(ControlEnvironments, MakesEachByItsGymnasiumId) {
  const std::vector<std::string> ids = control_environment_ids();
  ASSERT_EQ(ids.size(), 4u);
  const int obs_sizes[] = {4, 2, 6, 3};
  const int actions[] = {2, 3, 3, 2};
  const int limits[] = {500, 200, 500, 200};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::unique_ptr<ControlEnvironment> env = make_control_environment(ids[i]);
    EXPECT_EQ(env->name(), ids[i]);
    EXPECT_EQ(env->observation_size(), obs_sizes[i]) << ids[i];
    EXPECT_EQ(env->num_actions(), actions[i]) << ids[i];
    EXPECT_EQ(env->time_limit(), limits[i]) << ids[i];
  }
  try {
    make_control_environment("LunarLander-v2");
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("CartPole-v1"), std::string::npos);
  }
}

TEST(ControlEnvironments, RandomEpisodesKeepTheirPromises) {
  // Random actions through the interface: observations stay in their bounds (Gymnasium's
  // observation spaces), elapsed_steps counts, episodes end by the time limit at the latest,
  // and every picture fits 100 columns in both styles.
  Rng rng = make_rng(12);
  for (const std::string& id : control_environment_ids()) {
    const std::unique_ptr<ControlEnvironment> env = make_control_environment(id);
    EXPECT_TRUE(env->episode_over());
    for (int episode = 0; episode < 5; ++episode) {
      std::span<const double> obs = env->reset(rng);
      ASSERT_EQ(static_cast<int>(obs.size()), env->observation_size());
      int t = 0;
      for (;;) {
        const ControlStep s = env->step(uniform_int(rng, env->num_actions()), rng);
        ++t;
        ASSERT_EQ(env->elapsed_steps(), t);
        ASSERT_EQ(s.observation.data(), env->observation().data());
        for (int i = 0; i < env->observation_size(); ++i) {
          ASSERT_TRUE(std::isfinite(s.observation[i])) << id;
          // CartPole's x and θ may pass the termination limits on the last step only.
          if (!s.terminated) {
            ASSERT_GE(s.observation[i], env->observation_low(i) - 1e-12) << id << " " << i;
            ASSERT_LE(s.observation[i], env->observation_high(i) + 1e-12) << id << " " << i;
          }
        }
        ASSERT_LE(t, env->time_limit());
        if (t % 50 == 1 || s.terminated || s.truncated) {
          ASSERT_LE(testing::max_columns(env->render(false)), 100) << id;
          ASSERT_LE(testing::max_columns(env->render(true)), 100) << id;
          ASSERT_TRUE(testing::is_ascii(env->render(true))) << id;
        }
        if (s.terminated || s.truncated) {
          ASSERT_EQ(s.truncated, t == env->time_limit()) << id;
          break;
        }
      }
      EXPECT_TRUE(env->episode_over());
    }
  }
}

TEST(ControlEnvironments, AsVectorViewsTheObservation) {
  const std::unique_ptr<ControlEnvironment> env = make_control_environment("Pendulum-v1");
  Rng rng = make_rng(13);
  const std::span<const double> obs = env->reset(rng);
  const Eigen::Map<const Eigen::VectorXd> v = as_vector(obs);
  ASSERT_EQ(v.size(), 3);
  EXPECT_EQ(v.data(), obs.data());
  EXPECT_NEAR(v.head<2>().squaredNorm(), 1.0, 1e-12);  // (cos θ, sin θ)
  EXPECT_EQ(env->action_size(), 1);
}

}  // namespace
}  // namespace rl::deep
