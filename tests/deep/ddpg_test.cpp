// DDPG: the action scaling, the target y = r + γ(1 − terminated)Q′(s′, μ′(s′)) by hand (truncation
// bootstraps), the deterministic policy gradient against finite differences (the chain through the
// critic's input gradient), a critic step against Adam's first step, Polyak with τ = 1 (copies),
// τ = 0 (freezes) and τ = 0.005 by hand, OU exploration, the training loop, determinism, options.
#include "deep/ddpg.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/cartpole.hpp"
#include "deep/pendulum.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

// A tiny environment with a 2-D action box of unequal, off-centre bounds [−1, 1] × [0, 4]
// (center (0, 2), half range (1, 2)), so that the scaling and the action rows of the critic's
// input gradient are exercised. Observation (x, y, t/5); x, y move by 0.1 a; 5 steps per episode.
class BoxEnvironment final : public ControlEnvironment {
 public:
  std::span<const double> reset(Rng& rng) override {
    obs_ = {2.0 * uniform01(rng) - 1.0, 2.0 * uniform01(rng) - 1.0, 0.0};
    elapsed_ = 0;
    return obs_;
  }
  ControlStep step(int, Rng&) override { throw std::logic_error("BoxEnvironment: continuous"); }
  ControlStep step_continuous(std::span<const double> a, Rng&) override {
    obs_[0] += 0.1 * std::clamp(a[0], -1.0, 1.0);
    obs_[1] += 0.1 * (std::clamp(a[1], 0.0, 4.0) - 2.0);
    ++elapsed_;
    obs_[2] = elapsed_ / 5.0;
    return {.observation = obs_,
            .reward = -(obs_[0] * obs_[0] + obs_[1] * obs_[1]),
            .terminated = false,
            .truncated = elapsed_ >= 5};
  }
  std::span<const double> observation() const override { return obs_; }
  int observation_size() const override { return 3; }
  double observation_low(int) const override { return -10.0; }
  double observation_high(int) const override { return 10.0; }
  int num_actions() const override { return 1; }
  int action_size() const override { return 2; }
  double action_low(int i) const override { return i == 0 ? -1.0 : 0.0; }
  double action_high(int i) const override { return i == 0 ? 1.0 : 4.0; }
  int time_limit() const override { return 5; }
  int elapsed_steps() const override { return elapsed_; }
  bool episode_over() const override { return elapsed_ >= 5; }
  std::string name() const override { return "Box"; }
  std::string render(bool) const override { return "box\n"; }

 private:
  std::array<double, 3> obs_{};
  int elapsed_ = 0;
};

DdpgOptions small_options() {
  return {.hidden = {6, 5},
          .batch_size = 4,
          .buffer_size = 1000,
          .start_steps = 20,
          .update_after = 20};
}

Ddpg box_agent(const DdpgOptions& o, std::uint64_t seed = 1) {
  Rng rng = make_rng(seed);
  return Ddpg(std::make_unique<BoxEnvironment>(), o, rng);
}

ContinuousReplayBatch random_batch(int obs_size, int action_size, int b, std::uint64_t seed) {
  ContinuousReplayBatch batch(obs_size, action_size, b);
  Rng rng = make_rng(seed);
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < obs_size; ++i) {
      batch.obs(i, j) = 2.0 * uniform01(rng) - 1.0;
      batch.next_obs(i, j) = 2.0 * uniform01(rng) - 1.0;
    }
    for (int i = 0; i < action_size; ++i) batch.actions(i, j) = 2.0 * uniform01(rng) - 1.0;
    batch.rewards(j) = -uniform01(rng);
    batch.indices[static_cast<std::size_t>(j)] = j;
  }
  return batch;
}

// Makes a critic constant: all parameters 0 except the output bias.
void make_constant(Mlp& net, double value) {
  net.parameters().setZero();
  net.biases(net.num_layers() - 1).setConstant(value);
}

TEST(Ddpg, TestActionIsTheTanhOutputScaledToTheBounds) {
  Ddpg agent = box_agent(small_options());
  const std::array<double, 3> obs{0.3, -0.7, 0.2};
  std::array<double, 2> action{};
  EXPECT_EQ(agent.test_action(obs, action), 0);
  const Eigen::VectorXd y = agent.actor().predict(Eigen::Vector3d(0.3, -0.7, 0.2));
  EXPECT_NEAR(action[0], 0.0 + 1.0 * y[0], 1e-15);  // center 0, half range 1
  EXPECT_NEAR(action[1], 2.0 + 2.0 * y[1], 1e-15);  // center 2, half range 2
  EXPECT_TRUE(agent.continuous_actions());
  EXPECT_EQ(agent.name(), "DDPG");
}

TEST(Ddpg, TargetsBootstrapUnlessTerminatedAndThroughTruncation) {
  Ddpg agent = box_agent(small_options());
  make_constant(agent.target_critic(), 5.0);  // Q′ ≡ 5
  ContinuousReplayBatch batch = random_batch(3, 2, 3, 7);
  batch.rewards << 1.0, -2.0, 0.5;
  batch.terminated << 1.0, 0.0, 0.0;
  batch.truncated << 0.0, 1.0, 0.0;
  Eigen::VectorXd y;
  agent.compute_targets(batch, y);
  EXPECT_NEAR(y[0], 1.0, 1e-12);                // terminated: y = r
  EXPECT_NEAR(y[1], -2.0 + 0.99 * 5.0, 1e-12);  // truncated: still r + γ Q′
  EXPECT_NEAR(y[2], 0.5 + 0.99 * 5.0, 1e-12);
}

TEST(Ddpg, ActorGradientMatchesFiniteDifferences) {
  Ddpg agent = box_agent(small_options(), 3);
  const ContinuousReplayBatch batch = random_batch(3, 2, 5, 8);
  const double loss = agent.actor_gradient(batch.obs);
  const Eigen::VectorXd analytic = agent.actor().gradients();
  ASSERT_GT(analytic.norm(), 1e-3);  // a gradient that can be wrong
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
  // Central differences have error O(h²) ≈ 1e-12 against rounding ≈ 1e-16/h = 1e-10.
  EXPECT_LT(worst, 1e-5);
  EXPECT_NEAR(loss, agent.actor_loss(batch.obs), 1e-15);
}

TEST(Ddpg, CriticStepIsAdamsFirstStepOnTheSquaredError) {
  DdpgOptions o = small_options();
  o.critic_learning_rate = 1e-3;
  Ddpg agent = box_agent(o, 4);
  make_constant(agent.target_critic(), 2.0);
  const ContinuousReplayBatch batch = random_batch(3, 2, 4, 9);
  // By hand: y = r + 0.99·2 (nothing terminated), L = (1/B) Σ (Q − y)².
  const Eigen::VectorXd y = batch.rewards.array() + 0.99 * 2.0;
  Eigen::MatrixXd input(5, 4);
  input << batch.obs, batch.actions;
  const Eigen::VectorXd before = agent.critic().parameters();
  const Eigen::RowVectorXd q = agent.critic().forward(input);
  const double loss = (q.transpose() - y).squaredNorm() / 4.0;
  // Numeric dL/dφ by central differences of the same loss.
  Eigen::VectorXd grad(before.size());
  for (Eigen::Index k = 0; k < before.size(); ++k) {
    Eigen::VectorXd& phi = agent.critic().parameters();
    const double h = 1e-6;
    phi[k] = before[k] + h;
    const double plus = (agent.critic().forward(input).row(0).transpose() - y).squaredNorm() / 4.0;
    phi[k] = before[k] - h;
    const double minus = (agent.critic().forward(input).row(0).transpose() - y).squaredNorm() / 4.0;
    phi[k] = before[k];
    grad[k] = (plus - minus) / (2.0 * h);
  }
  const DdpgUpdate u = agent.update(batch);
  EXPECT_NEAR(u.critic_loss, loss, 1e-12);
  EXPECT_NEAR(u.mean_target, y.mean(), 1e-12);
  // Adam's first step is −lr · g / (|g| + ε) per parameter: −lr sign(g) where |g| ≫ ε.
  const Eigen::VectorXd& after = agent.critic().parameters();
  for (Eigen::Index k = 0; k < before.size(); ++k) {
    if (std::abs(grad[k]) < 1e-4) continue;  // ReLU-dead units and values too small to sign
    EXPECT_NEAR(after[k] - before[k], -1e-3 * (grad[k] > 0 ? 1.0 : -1.0), 1e-6) << k;
  }
}

TEST(Ddpg, PolyakWithTauOneCopiesTheNetworks) {
  DdpgOptions o = small_options();
  o.tau = 1.0;
  Ddpg agent = box_agent(o);
  agent.update(random_batch(3, 2, 4, 10));
  EXPECT_EQ(agent.target_actor().parameters(), agent.actor().parameters());
  EXPECT_EQ(agent.target_critic().parameters(), agent.critic().parameters());
}

TEST(Ddpg, PolyakWithTauZeroFreezesTheTargets) {
  DdpgOptions o = small_options();
  o.tau = 0.0;
  Ddpg agent = box_agent(o);
  const Eigen::VectorXd actor0 = agent.target_actor().parameters();
  const Eigen::VectorXd critic0 = agent.target_critic().parameters();
  for (int k = 0; k < 5; ++k) agent.update(random_batch(3, 2, 4, 20 + k));
  EXPECT_EQ(agent.target_actor().parameters(), actor0);
  EXPECT_EQ(agent.target_critic().parameters(), critic0);
  EXPECT_NE(agent.actor().parameters(), actor0);  // the online networks did learn
  EXPECT_NE(agent.critic().parameters(), critic0);
}

TEST(Ddpg, PolyakAveragesByHand) {
  Ddpg agent = box_agent(small_options());  // τ = 0.005
  const Eigen::VectorXd target0 = agent.target_critic().parameters();
  agent.update(random_batch(3, 2, 4, 11));
  const Eigen::VectorXd expected = 0.005 * agent.critic().parameters() + 0.995 * target0;
  EXPECT_LT((agent.target_critic().parameters() - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Ddpg, OrnsteinUhlenbeckExplorationAddsTheScaledState) {
  DdpgOptions o = small_options();
  o.noise = NoiseType::ornstein_uhlenbeck;
  o.ou = {.theta = 0.5, .sigma = 0.3, .dt = 0.1, .x0 = 0.2};
  Ddpg agent = box_agent(o);
  OrnsteinUhlenbeckNoise reference(2, o.ou);
  const std::array<double, 3> obs{0.1, 0.2, 0.0};
  std::array<double, 2> mean{}, action{};
  agent.mean_action(obs, mean);
  Rng rng = make_rng(3), copy = rng;
  for (int t = 0; t < 3; ++t) {
    agent.explore_action(obs, rng, action);
    const Eigen::VectorXd& x = reference.sample(copy);
    EXPECT_NEAR(action[0], std::clamp(mean[0] + 1.0 * x[0], -1.0, 1.0), 1e-14);
    EXPECT_NEAR(action[1], std::clamp(mean[1] + 2.0 * x[1], 0.0, 4.0), 1e-14);
  }
}

TEST(Ddpg, TrainCountsStepsAndEpisodesAcrossCalls) {
  Ddpg agent = box_agent(small_options());
  Rng rng = make_rng(5);
  const TrainingChunk a = agent.train(12, rng);  // episodes of 5 steps end at 5, 10
  EXPECT_EQ(a.steps, 12);
  EXPECT_EQ(a.episode_ends, (std::vector<long long>{5, 10}));
  EXPECT_EQ(a.stats.updates, 0);  // update_after = 20
  EXPECT_TRUE(std::isnan(a.stats.value_loss));
  const TrainingChunk b = agent.train(13, rng);  // the episode in progress carries over
  EXPECT_EQ(b.episode_ends, (std::vector<long long>{15, 20, 25}));
  EXPECT_EQ(agent.steps_done(), 25);
  EXPECT_EQ(b.stats.updates, 6);  // steps 20 … 25
  EXPECT_TRUE(std::isfinite(b.stats.value_loss));
  EXPECT_TRUE(std::isfinite(b.stats.policy_loss));
  EXPECT_EQ(agent.replay().size(), 25);
  for (int s = 0; s < agent.replay().size(); ++s) {  // behaviour actions stay inside the box
    const ContinuousTransition t = agent.replay().at(s);
    EXPECT_GE(t.action[0], -1.0);
    EXPECT_LE(t.action[0], 1.0);
    EXPECT_GE(t.action[1], 0.0);
    EXPECT_LE(t.action[1], 4.0);
  }
}

TEST(Ddpg, SameSeedSameNumbers) {
  auto run = [](std::uint64_t seed) {
    Rng rng = make_rng(seed);
    Ddpg agent({.hidden = {8}, .batch_size = 16, .start_steps = 100, .update_after = 100}, rng);
    const TrainingChunk c = agent.train(300, rng);  // Pendulum-v1
    return std::make_pair(agent.actor().parameters(), c.episode_returns);
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(Ddpg, RejectsBadOptions) {
  auto message = [](auto&& edit) {
    DdpgOptions o = small_options();
    edit(o);
    try {
      Rng rng = make_rng(1);
      Ddpg agent(o, rng);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no InvalidOption");
  };
  EXPECT_THAT(message([](DdpgOptions& o) { o.hidden = {4, 0}; }), HasSubstr("hidden"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.actor_learning_rate = 0; }),
              HasSubstr("actor_learning_rate"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.critic_learning_rate = NAN; }),
              HasSubstr("critic_learning_rate"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.gamma = 1.5; }), HasSubstr("gamma"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.tau = -0.1; }), HasSubstr("tau"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.batch_size = 0; }), HasSubstr("batch_size"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.buffer_size = 3; }), HasSubstr("buffer_size"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.start_steps = -1; }), HasSubstr("start_steps"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.update_after = 2; }), HasSubstr("update_after"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.action_noise = -0.1; }), HasSubstr("action_noise"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.ou.theta = 0; }), HasSubstr("theta"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.environment = "Nope-v0"; }), HasSubstr("Nope-v0"));
  EXPECT_THAT(message([](DdpgOptions& o) { o.environment = "CartPole-v1"; }),
              HasSubstr("no continuous actions"));
}

}  // namespace
}  // namespace rl::deep
