// SAC: the squashed-Gaussian log-prob against deep/policy_heads.hpp, the soft clipped double-Q
// target by hand (min of two differing critics, − α log π, (1 − terminated), truncation), the
// actor's reparameterisation gradient (through μ, log σ, tanh and the critics) and the α gradient
// against finite differences, the log σ clamp, α's Adam step, fixed α, Polyak τ = 1 / τ = 0,
// determinism and options.
#include "deep/sac.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/pendulum.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

// The 2-D action box [−1, 1] × [0, 4] of ddpg_test.cpp (center (0, 2), half range (1, 2)).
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

SacOptions small_options() {
  return {.hidden = {6, 5},
          .batch_size = 4,
          .buffer_size = 1000,
          .start_steps = 20,
          .update_after = 20};
}

Sac box_agent(const SacOptions& o, std::uint64_t seed = 1) {
  Rng rng = make_rng(seed);
  return Sac(std::make_unique<BoxEnvironment>(), o, rng);
}

ContinuousReplayBatch random_batch(int b, std::uint64_t seed) {
  ContinuousReplayBatch batch(3, 2, b);
  Rng rng = make_rng(seed);
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < 3; ++i) {
      batch.obs(i, j) = 2.0 * uniform01(rng) - 1.0;
      batch.next_obs(i, j) = 2.0 * uniform01(rng) - 1.0;
    }
    batch.actions(0, j) = 2.0 * uniform01(rng) - 1.0;
    batch.actions(1, j) = 4.0 * uniform01(rng);
    batch.rewards(j) = -uniform01(rng);
    batch.indices[static_cast<std::size_t>(j)] = j;
  }
  return batch;
}

Eigen::MatrixXd normal_matrix(int rows, int cols, std::uint64_t seed) {
  Rng rng = make_rng(seed);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = standard_normal(rng);
  }
  return m;
}

void make_constant(Mlp& net, double value) {
  net.parameters().setZero();
  net.biases(net.num_layers() - 1).setConstant(value);
}

// log π(ã|s) of deep/policy_heads.hpp for the actor's output on obs and noise ε (independent of
// the code under test): μ = rows [0, 2), log σ = clamp(rows [2, 4), −20, 2), u = μ + σ ε.
Eigen::VectorXd reference_log_probs(Sac& agent, const Eigen::MatrixXd& obs,
                                    const Eigen::MatrixXd& noise) {
  const Eigen::MatrixXd out = agent.actor().forward(obs);
  const Eigen::MatrixXd mean = out.topRows(2);
  const Eigen::MatrixXd log_std = out.bottomRows(2).cwiseMax(-20.0).cwiseMin(2.0);
  const Eigen::MatrixXd raw = mean.array() + log_std.array().exp() * noise.array();
  return gaussian_log_prob(mean, log_std, raw, Squash::tanh);
}

TEST(Sac, LogProbIsThePolicyHeadsTanhGaussianAndTestActionIsTanhOfTheMean) {
  Sac agent = box_agent(small_options());
  const ContinuousReplayBatch batch = random_batch(5, 2);
  const Eigen::MatrixXd noise = normal_matrix(2, 5, 3);
  const Eigen::VectorXd expected = reference_log_probs(agent, batch.obs, noise);
  agent.actor_loss(batch.obs, noise);
  EXPECT_LT((agent.log_probs() - expected).cwiseAbs().maxCoeff(), 1e-12);
  // Actions: center + half ⊙ tanh(u).
  const Eigen::MatrixXd& u = agent.raw_actions();
  EXPECT_NEAR(agent.actions()(0, 1), 0.0 + 1.0 * std::tanh(u(0, 1)), 1e-15);
  EXPECT_NEAR(agent.actions()(1, 1), 2.0 + 2.0 * std::tanh(u(1, 1)), 1e-15);

  const std::array<double, 3> obs{0.3, -0.7, 0.2};
  std::array<double, 2> action{};
  EXPECT_EQ(agent.test_action(obs, action), 0);
  const Eigen::VectorXd out = agent.actor().predict(Eigen::Vector3d(0.3, -0.7, 0.2));
  EXPECT_NEAR(action[0], std::tanh(out[0]), 1e-15);
  EXPECT_NEAR(action[1], 2.0 + 2.0 * std::tanh(out[1]), 1e-15);
  EXPECT_EQ(agent.target_entropy(), -2.0);  // −D
}

TEST(Sac, TargetIsTheSoftMinimumOfTheTwoCritics) {
  SacOptions o = small_options();
  o.automatic_alpha = false;
  o.initial_alpha = 0.5;
  Sac agent = box_agent(o);
  ContinuousReplayBatch batch = random_batch(3, 4);
  batch.rewards << 1.0, -2.0, 0.5;
  batch.terminated << 1.0, 0.0, 0.0;
  batch.truncated << 0.0, 1.0, 0.0;
  const Eigen::MatrixXd noise = normal_matrix(2, 3, 5);
  const Eigen::VectorXd log_pi = reference_log_probs(agent, batch.next_obs, noise);
  Eigen::VectorXd y;
  make_constant(agent.target_critic1(), 3.0);
  make_constant(agent.target_critic2(), -1.0);
  agent.compute_targets(batch, noise, y);
  EXPECT_NEAR(y[0], 1.0, 1e-12);                                     // terminated: r only
  EXPECT_NEAR(y[1], -2.0 + 0.99 * (-1.0 - 0.5 * log_pi[1]), 1e-12);  // truncated: bootstraps
  EXPECT_NEAR(y[2], 0.5 + 0.99 * (-1.0 - 0.5 * log_pi[2]), 1e-12);
  make_constant(agent.target_critic1(), -2.0);
  make_constant(agent.target_critic2(), 5.0);
  agent.compute_targets(batch, noise, y);
  EXPECT_NEAR(y[2], 0.5 + 0.99 * (-2.0 - 0.5 * log_pi[2]), 1e-12);
}

// max relative error of actor().gradients() against central differences of actor_loss.
double actor_gradient_error(Sac& agent, const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise,
                            Eigen::VectorXd* analytic_out = nullptr) {
  agent.actor_gradient(obs, noise);
  const Eigen::VectorXd analytic = agent.actor().gradients();
  if (analytic_out) *analytic_out = analytic;
  Eigen::VectorXd& theta = agent.actor().parameters();
  const double h = 1e-6;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    const double saved = theta[k];
    theta[k] = saved + h;
    const double plus = agent.actor_loss(obs, noise);
    theta[k] = saved - h;
    const double minus = agent.actor_loss(obs, noise);
    theta[k] = saved;
    const double numeric = (plus - minus) / (2.0 * h);
    worst = std::max(worst, std::abs(analytic[k] - numeric) /
                                std::max(std::abs(analytic[k]) + std::abs(numeric), 1e-7));
  }
  return worst;
}

TEST(Sac, ActorGradientMatchesFiniteDifferences) {
  SacOptions o = small_options();
  o.automatic_alpha = false;
  o.initial_alpha = 0.7;
  Sac agent = box_agent(o, 3);
  // Scale the log σ outputs up a little so σ ε moves u well away from μ.
  agent.actor().biases(agent.actor().num_layers() - 1).tail(2).setConstant(0.3);
  const ContinuousReplayBatch batch = random_batch(6, 8);
  const Eigen::MatrixXd noise = normal_matrix(2, 6, 9);
  // Shift critic 2 by the median of Q1 − Q2 over the batch, so that each critic is the minimum
  // for three of the six samples and both paths of the min are checked.
  agent.actor_loss(batch.obs, noise);
  std::vector<double> diff;
  for (int j = 0; j < 6; ++j)
    diff.push_back(agent.critic1().output()(0, j) - agent.critic2().output()(0, j));
  std::sort(diff.begin(), diff.end());
  agent.critic2().biases(agent.critic2().num_layers() - 1)[0] += 0.5 * (diff[2] + diff[3]);
  agent.actor_loss(batch.obs, noise);
  int first = 0;
  for (int j = 0; j < 6; ++j)
    first += agent.critic1().output()(0, j) <= agent.critic2().output()(0, j);
  EXPECT_EQ(first, 3);
  Eigen::VectorXd analytic;
  // Central differences: error O(h²) ≈ 1e-12 against rounding ≈ 1e-16/h = 1e-10.
  EXPECT_LT(actor_gradient_error(agent, batch.obs, noise, &analytic), 1e-5);
  ASSERT_GT(analytic.norm(), 1e-3);
}

TEST(Sac, ClampedLogStdHasNoGradient) {
  SacOptions o = small_options();
  o.automatic_alpha = false;
  o.initial_alpha = 0.7;
  Sac agent = box_agent(o, 4);
  const int last = agent.actor().num_layers() - 1;
  agent.actor().weights(last).bottomRows(2).setZero();
  agent.actor().biases(last).tail(2).setConstant(5.0);  // log σ = 5, clamped to 2
  const ContinuousReplayBatch batch = random_batch(4, 10);
  const Eigen::MatrixXd noise = normal_matrix(2, 4, 11);
  EXPECT_LT(actor_gradient_error(agent, batch.obs, noise), 1e-5);
  agent.actor_gradient(batch.obs, noise);
  EXPECT_EQ(agent.actor().bias_gradients(last).tail(2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(agent.actor().bias_gradients(last).head(2).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Sac, AlphaGradientMatchesFiniteDifferencesAndTheClosedForm) {
  Sac agent = box_agent(small_options(), 5);
  agent.set_log_alpha(std::log(0.3));
  const ContinuousReplayBatch batch = random_batch(5, 12);
  const Eigen::MatrixXd noise = normal_matrix(2, 5, 13);
  const double g = agent.alpha_gradient(batch.obs, noise);
  // Closed form: −(mean log π + H̄), H̄ = −2.
  const Eigen::VectorXd log_pi = reference_log_probs(agent, batch.obs, noise);
  EXPECT_NEAR(g, -(log_pi.mean() - 2.0), 1e-12);
  // Central difference in log α (L is linear in log α, so only rounding remains).
  const double h = 1e-5, log_alpha = agent.log_alpha();
  agent.set_log_alpha(log_alpha + h);
  const double plus = agent.alpha_loss(batch.obs, noise);
  agent.set_log_alpha(log_alpha - h);
  const double minus = agent.alpha_loss(batch.obs, noise);
  agent.set_log_alpha(log_alpha);
  EXPECT_NEAR((plus - minus) / (2.0 * h), g, 1e-8);
  EXPECT_GT(std::abs(g), 1e-3);
}

TEST(Sac, AlphaTakesAdamsFirstStepOnLogAlpha) {
  SacOptions o = small_options();
  o.alpha_learning_rate = 0.01;
  Sac agent = box_agent(o, 6);
  const ContinuousReplayBatch batch = random_batch(4, 14);
  const Eigen::MatrixXd next_noise = normal_matrix(2, 4, 15);
  const Eigen::MatrixXd actor_noise = normal_matrix(2, 4, 16);
  const double g = -(reference_log_probs(agent, batch.obs, actor_noise).mean() - 2.0);
  const SacUpdate u = agent.update(batch, next_noise, actor_noise);
  EXPECT_NEAR(u.alpha_gradient, g, 1e-12);
  // Adam's first step: log α ← log α − lr g / (|g| + ε), from log 1 = 0.
  EXPECT_NEAR(agent.log_alpha(), -0.01 * g / (std::abs(g) + 1e-8), 1e-15);
  EXPECT_NEAR(u.alpha, std::exp(agent.log_alpha()), 1e-15);
}

TEST(Sac, FixedAlphaStaysPut) {
  SacOptions o = small_options();
  o.automatic_alpha = false;
  o.initial_alpha = 0.2;
  Sac agent = box_agent(o);
  Rng rng = make_rng(3);
  for (int k = 0; k < 3; ++k) {
    const SacUpdate u = agent.update(random_batch(4, 40 + k), rng);
    EXPECT_TRUE(std::isnan(u.alpha_loss));
    EXPECT_DOUBLE_EQ(u.alpha, 0.2);
  }
}

TEST(Sac, PolyakWithTauOneCopiesAndTauZeroFreezes) {
  SacOptions o = small_options();
  o.tau = 1.0;
  Sac copies = box_agent(o);
  Rng rng = make_rng(2);
  copies.update(random_batch(4, 5), rng);
  EXPECT_EQ(copies.target_critic1().parameters(), copies.critic1().parameters());
  EXPECT_EQ(copies.target_critic2().parameters(), copies.critic2().parameters());
  o.tau = 0.0;
  Sac frozen = box_agent(o);
  const Eigen::VectorXd q10 = frozen.target_critic1().parameters();
  const Eigen::VectorXd q20 = frozen.target_critic2().parameters();
  for (int k = 0; k < 4; ++k) frozen.update(random_batch(4, 6 + k), rng);
  EXPECT_EQ(frozen.target_critic1().parameters(), q10);
  EXPECT_EQ(frozen.target_critic2().parameters(), q20);
  EXPECT_NE(frozen.critic1().parameters(), q10);
}

TEST(Sac, TrainReportsEntropyAndAlpha) {
  Sac agent = box_agent(small_options());
  Rng rng = make_rng(5);
  const TrainingChunk c = agent.train(30, rng);
  EXPECT_EQ(c.steps, 30);
  EXPECT_EQ(c.episode_ends.size(), 6u);
  EXPECT_EQ(c.stats.updates, 11);  // steps 20 … 30
  EXPECT_TRUE(std::isfinite(c.stats.entropy));
  EXPECT_TRUE(std::isfinite(c.stats.entropy_coefficient));
  EXPECT_NE(agent.alpha(), 1.0);  // automatic α moved
}

TEST(Sac, RejectsNoiseOfTheWrongShape) {
  Sac agent = box_agent(small_options());
  const ContinuousReplayBatch batch = random_batch(3, 2);
  Eigen::VectorXd y;
  EXPECT_THROW(agent.compute_targets(batch, Eigen::MatrixXd::Zero(2, 2), y), std::invalid_argument);
  EXPECT_THROW(agent.actor_loss(batch.obs, Eigen::MatrixXd::Zero(1, 3)), std::invalid_argument);
}

TEST(Sac, SameSeedSameNumbers) {
  auto run = [](std::uint64_t seed) {
    Rng rng = make_rng(seed);
    Sac agent({.hidden = {8}, .batch_size = 16, .start_steps = 100, .update_after = 100}, rng);
    const TrainingChunk c = agent.train(300, rng);  // Pendulum-v1
    return std::make_tuple(agent.actor().parameters(), c.episode_returns, agent.alpha());
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(std::get<0>(a), std::get<0>(b));
  EXPECT_EQ(std::get<1>(a), std::get<1>(b));
  EXPECT_EQ(std::get<2>(a), std::get<2>(b));
  EXPECT_NE(std::get<0>(a), std::get<0>(c));
}

TEST(Sac, RejectsBadOptions) {
  auto message = [](auto&& edit) {
    SacOptions o = small_options();
    edit(o);
    try {
      Rng rng = make_rng(1);
      Sac agent(o, rng);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no InvalidOption");
  };
  EXPECT_THAT(message([](SacOptions& o) { o.hidden = {-1}; }), HasSubstr("hidden"));
  EXPECT_THAT(message([](SacOptions& o) { o.actor_learning_rate = 0; }),
              HasSubstr("actor_learning_rate"));
  EXPECT_THAT(message([](SacOptions& o) { o.critic_learning_rate = -1; }),
              HasSubstr("critic_learning_rate"));
  EXPECT_THAT(message([](SacOptions& o) { o.alpha_learning_rate = NAN; }),
              HasSubstr("alpha_learning_rate"));
  EXPECT_THAT(message([](SacOptions& o) { o.gamma = -0.1; }), HasSubstr("gamma"));
  EXPECT_THAT(message([](SacOptions& o) { o.tau = NAN; }), HasSubstr("tau"));
  EXPECT_THAT(message([](SacOptions& o) { o.batch_size = -3; }), HasSubstr("batch_size"));
  EXPECT_THAT(message([](SacOptions& o) { o.buffer_size = 2; }), HasSubstr("buffer_size"));
  EXPECT_THAT(message([](SacOptions& o) { o.start_steps = -1; }), HasSubstr("start_steps"));
  EXPECT_THAT(message([](SacOptions& o) { o.update_after = 1; }), HasSubstr("update_after"));
  EXPECT_THAT(message([](SacOptions& o) { o.initial_alpha = 0; }), HasSubstr("initial_alpha"));
  EXPECT_THAT(message([](SacOptions& o) { o.target_entropy = NAN; }), HasSubstr("target_entropy"));
  EXPECT_THAT(message([](SacOptions& o) { o.log_std_min = 3.0; }), HasSubstr("log_std_min"));
  EXPECT_THAT(message([](SacOptions& o) { o.environment = "Acrobot-v1"; }),
              HasSubstr("no continuous actions"));
}

}  // namespace
}  // namespace rl::deep
