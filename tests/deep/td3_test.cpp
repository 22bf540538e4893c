// TD3: the clipped double-Q target uses the smaller of two critics that differ (hand-built
// constant and linear critics), (1 − terminated) and bootstrapping through truncation, target
// policy smoothing with its two clips, delayed actor and target updates, the actor gradient
// through Q1 against finite differences, Polyak τ = 1 / τ = 0, determinism and options.
#include "deep/td3.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/pendulum.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

// Pendulum-v1: observation 3, one action in [−2, 2] (center 0, half range 2).
Td3Options small_options() {
  return {.hidden = {6, 5},
          .batch_size = 4,
          .buffer_size = 1000,
          .start_steps = 20,
          .update_after = 20};
}

Td3 make_agent(const Td3Options& o, std::uint64_t seed = 1) {
  Rng rng = make_rng(seed);
  return Td3(o, rng);
}

ContinuousReplayBatch random_batch(int b, std::uint64_t seed) {
  ContinuousReplayBatch batch(3, 1, b);
  Rng rng = make_rng(seed);
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < 3; ++i) {
      batch.obs(i, j) = 2.0 * uniform01(rng) - 1.0;
      batch.next_obs(i, j) = 2.0 * uniform01(rng) - 1.0;
    }
    batch.actions(0, j) = 4.0 * uniform01(rng) - 2.0;
    batch.rewards(j) = -uniform01(rng);
    batch.indices[static_cast<std::size_t>(j)] = j;
  }
  return batch;
}

void make_constant(Mlp& net, double value) {
  net.parameters().setZero();
  net.biases(net.num_layers() - 1).setConstant(value);
}

TEST(Td3, TargetUsesTheMinimumOfTheTwoCritics) {
  Td3 agent = make_agent(small_options());
  ContinuousReplayBatch batch = random_batch(3, 2);
  batch.rewards << 1.0, -2.0, 0.5;
  batch.terminated << 1.0, 0.0, 0.0;
  batch.truncated << 0.0, 1.0, 0.0;
  const Eigen::MatrixXd noise = Eigen::MatrixXd::Zero(1, 3);
  Eigen::VectorXd y;
  // Q1′ ≡ 3, Q2′ ≡ −1: the minimum is critic 2's.
  make_constant(agent.target_critic1(), 3.0);
  make_constant(agent.target_critic2(), -1.0);
  agent.compute_targets(batch, noise, y);
  EXPECT_NEAR(y[0], 1.0, 1e-12);                 // terminated: r only
  EXPECT_NEAR(y[1], -2.0 + 0.99 * -1.0, 1e-12);  // truncated: bootstraps
  EXPECT_NEAR(y[2], 0.5 + 0.99 * -1.0, 1e-12);
  // Q1′ ≡ −2, Q2′ ≡ 5: now critic 1's.
  make_constant(agent.target_critic1(), -2.0);
  make_constant(agent.target_critic2(), 5.0);
  agent.compute_targets(batch, noise, y);
  EXPECT_NEAR(y[0], 1.0, 1e-12);
  EXPECT_NEAR(y[1], -2.0 + 0.99 * -2.0, 1e-12);
  EXPECT_NEAR(y[2], 0.5 + 0.99 * -2.0, 1e-12);
}

TEST(Td3, TargetPolicySmoothingClipsTheNoiseAndTheAction) {
  Td3Options o = small_options();
  o.hidden = {};  // linear networks, so the critics can be set by hand
  Td3 agent = make_agent(o);
  make_constant(agent.target_actor(), 0.0);  // μ′(s′) = 0 + 2 tanh(0) = 0
  // Q1′(s, a) = a and Q2′(s, a) = a + 10: per sample the minimum is Q1′ = ã.
  agent.target_critic1().parameters().setZero();
  agent.target_critic1().weights(0)(0, 3) = 1.0;  // input row 3 is the action
  agent.target_critic2().parameters().setZero();
  agent.target_critic2().weights(0)(0, 3) = 1.0;
  agent.target_critic2().biases(0)[0] = 10.0;
  ContinuousReplayBatch batch = random_batch(3, 3);
  batch.rewards.setZero();
  batch.terminated.setZero();
  Eigen::MatrixXd noise(1, 3);
  noise << 100.0, -1.0, 0.0;
  Eigen::VectorXd y;
  agent.compute_targets(batch, noise, y);
  // ε = 100: clip(0.2·100, −0.5, 0.5) = 0.5 half ranges = 1.0; ε = −1: −0.2 → −0.4; ε = 0: 0.
  EXPECT_NEAR(agent.target_actions()(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(agent.target_actions()(0, 1), -0.4, 1e-12);
  EXPECT_NEAR(agent.target_actions()(0, 2), 0.0, 1e-12);
  EXPECT_NEAR(y[0], 0.99 * 1.0, 1e-12);
  EXPECT_NEAR(y[1], 0.99 * -0.4, 1e-12);
  // μ′ = 2 tanh(10) ≈ 2: with ε = 100 the action 3 is clipped to the bound 2.
  make_constant(agent.target_actor(), 10.0);
  agent.compute_targets(batch, noise, y);
  EXPECT_EQ(agent.target_actions()(0, 0), 2.0);
  EXPECT_NEAR(agent.target_actions()(0, 1), 2.0 * std::tanh(10.0) - 0.4, 1e-12);
  EXPECT_NEAR(y[0], 0.99 * 2.0, 1e-12);
}

TEST(Td3, ActorAndTargetsUpdateEveryPolicyDelayUpdates) {
  Td3Options o = small_options();
  o.policy_delay = 3;
  Td3 agent = make_agent(o);
  Rng rng = make_rng(4);
  std::vector<bool> updated;
  for (int k = 1; k <= 6; ++k) {
    const Eigen::VectorXd actor = agent.actor().parameters();
    const Eigen::VectorXd target = agent.target_critic1().parameters();
    const Eigen::VectorXd critic = agent.critic2().parameters();
    const Td3Update u = agent.update(random_batch(4, 30 + k), rng);
    updated.push_back(u.actor_updated);
    EXPECT_NE(agent.critic2().parameters(), critic);  // the critics learn at every update
    EXPECT_EQ(agent.actor().parameters() != actor, u.actor_updated) << k;
    EXPECT_EQ(agent.target_critic1().parameters() != target, u.actor_updated) << k;
    EXPECT_EQ(std::isnan(u.actor_loss), !u.actor_updated);
  }
  EXPECT_EQ(updated, (std::vector<bool>{false, false, true, false, false, true}));
  EXPECT_EQ(agent.updates(), 6);
  EXPECT_EQ(agent.actor_updates(), 2);
}

TEST(Td3, ActorGradientThroughQ1MatchesFiniteDifferences) {
  Td3 agent = make_agent(small_options(), 3);
  const ContinuousReplayBatch batch = random_batch(5, 8);
  agent.actor_gradient(batch.obs);
  const Eigen::VectorXd analytic = agent.actor().gradients();
  ASSERT_GT(analytic.norm(), 1e-3);
  Eigen::VectorXd& theta = agent.actor().parameters();
  const double h = 1e-6;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    const double saved = theta[k];
    theta[k] = saved + h;
    const double plus = agent.actor_loss(batch.obs);
    theta[k] = saved - h;
    const double minus = agent.actor_loss(batch.obs);
    theta[k] = saved;
    const double numeric = (plus - minus) / (2.0 * h);
    worst = std::max(worst, std::abs(analytic[k] - numeric) /
                                std::max(std::abs(analytic[k]) + std::abs(numeric), 1e-7));
  }
  EXPECT_LT(worst, 1e-5);
  // Only Q1 enters the actor's loss.
  const double loss = agent.actor_loss(batch.obs);
  agent.critic2().parameters().array() += 1.0;
  EXPECT_EQ(agent.actor_loss(batch.obs), loss);
}

TEST(Td3, PolyakWithTauOneCopiesAndTauZeroFreezes) {
  Td3Options o = small_options();
  o.policy_delay = 1;
  o.tau = 1.0;
  Td3 copies = make_agent(o);
  Rng rng = make_rng(2);
  copies.update(random_batch(4, 5), rng);
  EXPECT_EQ(copies.target_actor().parameters(), copies.actor().parameters());
  EXPECT_EQ(copies.target_critic1().parameters(), copies.critic1().parameters());
  EXPECT_EQ(copies.target_critic2().parameters(), copies.critic2().parameters());

  o.tau = 0.0;
  Td3 frozen = make_agent(o);
  const Eigen::VectorXd a0 = frozen.target_actor().parameters();
  const Eigen::VectorXd q10 = frozen.target_critic1().parameters();
  const Eigen::VectorXd q20 = frozen.target_critic2().parameters();
  for (int k = 0; k < 4; ++k) frozen.update(random_batch(4, 6 + k), rng);
  EXPECT_EQ(frozen.target_actor().parameters(), a0);
  EXPECT_EQ(frozen.target_critic1().parameters(), q10);
  EXPECT_EQ(frozen.target_critic2().parameters(), q20);
  EXPECT_NE(frozen.actor().parameters(), a0);
}

TEST(Td3, RejectsNoiseOfTheWrongShape) {
  Td3 agent = make_agent(small_options());
  const ContinuousReplayBatch batch = random_batch(3, 2);
  Eigen::VectorXd y;
  EXPECT_THROW(agent.compute_targets(batch, Eigen::MatrixXd::Zero(1, 2), y), std::invalid_argument);
  EXPECT_THROW(agent.compute_targets(batch, Eigen::MatrixXd::Zero(2, 3), y), std::invalid_argument);
}

TEST(Td3, SameSeedSameNumbers) {
  auto run = [](std::uint64_t seed) {
    Rng rng = make_rng(seed);
    Td3 agent({.hidden = {8}, .batch_size = 16, .start_steps = 100, .update_after = 100}, rng);
    const TrainingChunk c = agent.train(300, rng);
    return std::make_pair(agent.actor().parameters(), c.episode_returns);
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(Td3, RejectsBadOptions) {
  auto message = [](auto&& edit) {
    Td3Options o = small_options();
    edit(o);
    try {
      Rng rng = make_rng(1);
      Td3 agent(o, rng);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no InvalidOption");
  };
  EXPECT_THAT(message([](Td3Options& o) { o.hidden = {0}; }), HasSubstr("hidden"));
  EXPECT_THAT(message([](Td3Options& o) { o.actor_learning_rate = -1; }),
              HasSubstr("actor_learning_rate"));
  EXPECT_THAT(message([](Td3Options& o) { o.critic_learning_rate = INFINITY; }),
              HasSubstr("critic_learning_rate"));
  EXPECT_THAT(message([](Td3Options& o) { o.gamma = NAN; }), HasSubstr("gamma"));
  EXPECT_THAT(message([](Td3Options& o) { o.tau = 1.5; }), HasSubstr("tau"));
  EXPECT_THAT(message([](Td3Options& o) { o.batch_size = 0; }), HasSubstr("batch_size"));
  EXPECT_THAT(message([](Td3Options& o) { o.buffer_size = 1; }), HasSubstr("buffer_size"));
  EXPECT_THAT(message([](Td3Options& o) { o.start_steps = -5; }), HasSubstr("start_steps"));
  EXPECT_THAT(message([](Td3Options& o) { o.update_after = 0; }), HasSubstr("update_after"));
  EXPECT_THAT(message([](Td3Options& o) { o.action_noise = NAN; }), HasSubstr("action_noise"));
  EXPECT_THAT(message([](Td3Options& o) { o.policy_delay = 0; }), HasSubstr("policy_delay"));
  EXPECT_THAT(message([](Td3Options& o) { o.target_noise = -0.2; }), HasSubstr("target_noise"));
  EXPECT_THAT(message([](Td3Options& o) { o.noise_clip = NAN; }), HasSubstr("noise_clip"));
  EXPECT_THAT(message([](Td3Options& o) { o.environment = "MountainCar-v0"; }),
              HasSubstr("no continuous actions"));
}

}  // namespace
}  // namespace rl::deep
