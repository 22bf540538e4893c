// A2C: the gradient of the whole loss (policy + c_v·value − c_e·entropy) with respect to every
// parameter (actor, log σ, critic) against central finite differences of the loss computed
// independently with deep/policy_heads.hpp and Mlp::predict; one RMSProp step by hand; the
// separate-optimizer critic; determinism; a short learning run on CartPole; option validation.
//
// Finite differences: h = 1e-5 on O(1) losses of small tanh networks: truncation ≈ h² ≈ 1e-10,
// rounding ≈ 1e-11; the relative tolerance 1e-6 leaves a margin of 10⁴.
#include "deep/a2c.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/cartpole.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {
namespace {

Eigen::MatrixXd uniform_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double lo,
                               double hi) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = lo + (hi - lo) * uniform01(rng);
  }
  return m;
}

// A batch of n random samples for a policy (random observations, actions, advantages, returns).
OnPolicyBatch random_batch(const StochasticPolicy& policy, int n, Rng& rng) {
  OnPolicyBatch b;
  b.resize(policy.observation_size(), policy.action_rows(), n);
  b.obs = uniform_matrix(policy.observation_size(), n, rng, -1, 1);
  for (int j = 0; j < n; ++j) {
    if (policy.continuous()) {
      b.actions.col(j) = uniform_matrix(policy.action_size(), 1, rng, -2, 2);
    } else {
      b.actions(0, j) = uniform_int(rng, policy.num_actions());
    }
  }
  b.advantages = uniform_matrix(n, 1, rng, -2, 2);
  b.returns = uniform_matrix(n, 1, rng, -1, 3);
  return b;
}

// log π(a_j|s_j) and H_j by the policy heads on the network's predictions.
void reference_log_probs(const StochasticPolicy& p, const OnPolicyBatch& b, Eigen::VectorXd& lp,
                         Eigen::VectorXd& h) {
  const int n = b.size();
  Eigen::MatrixXd out(p.network().output_size(), n);
  for (int j = 0; j < n; ++j) out.col(j) = p.network().predict(b.obs.col(j));
  if (!p.continuous()) {
    std::vector<Action> a;
    for (int j = 0; j < n; ++j) a.push_back(static_cast<Action>(b.actions(0, j)));
    lp = categorical_log_prob(out, a);
    h = categorical_entropy(out);
  } else {
    const Eigen::MatrixXd log_std = p.log_std().replicate(1, n);
    lp = gaussian_log_prob(out, log_std, b.actions);
    h = gaussian_entropy(log_std);
  }
}

// The A2C loss written out: −mean(Â log π) + c_v mean((V − R)²) − c_e mean(H).
double reference_loss(A2c& a2c, const OnPolicyBatch& b, double value_coefficient) {
  Eigen::VectorXd lp, h;
  reference_log_probs(a2c.policy(), b, lp, h);
  double value_loss = 0.0;
  for (int j = 0; j < b.size(); ++j) {
    const double v = a2c.value().predict(b.obs.col(j))(0);
    value_loss += (v - b.returns(j)) * (v - b.returns(j));
  }
  const double n = b.size();
  return -b.advantages.dot(lp) / n + value_coefficient * value_loss / n -
         a2c.options().entropy_coefficient * h.sum() / n;
}

// Central differences of `loss` over every entry of `params`, against `analytic`.
void expect_gradient(Eigen::VectorXd& params, const Eigen::VectorXd& analytic,
                     const std::function<double()>& loss, const std::string& what) {
  ASSERT_EQ(params.size(), analytic.size());
  for (Eigen::Index i = 0; i < params.size(); ++i) {
    const double saved = params(i);
    params(i) = saved + 1e-5;
    const double plus = loss();
    params(i) = saved - 1e-5;
    const double minus = loss();
    params(i) = saved;
    const double numeric = (plus - minus) / 2e-5;
    ASSERT_NEAR(analytic(i), numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << what << " " << i;
  }
}

A2cOptions tiny(bool continuous) {
  return {.environment = continuous ? "Pendulum-v1" : "CartPole-v1",
          .continuous_actions = continuous,
          .num_envs = 2,
          .num_steps = 3,
          .hidden_sizes = {5},
          .entropy_coefficient = 0.05,
          .policy_output_scale = 1.0};
}

void check_full_loss_gradient(A2cOptions options) {
  Rng rng = make_rng(1);
  A2c a2c(options, rng);
  if (options.continuous_actions) a2c.policy().log_std() << -0.3;
  const OnPolicyBatch batch = random_batch(a2c.policy(), 6, rng);
  const A2cLoss loss = a2c.loss_and_gradients(batch);
  const double c_v = options.value_coefficient;
  EXPECT_NEAR(loss.total, reference_loss(a2c, batch, c_v), 1e-12);
  const Eigen::VectorXd policy_grad = a2c.policy().network().gradients();
  const Eigen::VectorXd log_std_grad = a2c.policy().log_std_gradient();
  const Eigen::VectorXd value_grad = a2c.value().gradients();
  auto total = [&] { return reference_loss(a2c, batch, c_v); };
  expect_gradient(a2c.policy().network().parameters(), policy_grad, total, "actor");
  expect_gradient(a2c.policy().log_std(), log_std_grad, total, "log σ");
  // With separate optimizers the critic minimises its own loss, without c_v.
  auto value_only = [&] {
    return options.separate_optimizers
               ? reference_loss(a2c, batch, 1.0) - reference_loss(a2c, batch, 0.0)
               : total();
  };
  expect_gradient(a2c.value().parameters(), value_grad, value_only, "critic");
}

TEST(A2c, LossGradientMatchesFiniteDifferencesDiscrete) {
  check_full_loss_gradient(tiny(false));
}

TEST(A2c, LossGradientMatchesFiniteDifferencesContinuous) {
  check_full_loss_gradient(tiny(true));
}

TEST(A2c, SeparateCriticGradientIsThatOfTheValueLossAlone) {
  A2cOptions o = tiny(false);
  o.separate_optimizers = true;
  o.value_coefficient = 0.25;
  check_full_loss_gradient(o);
}

TEST(A2c, OneRmsPropStepByHand) {
  // RMSProp from s_0 = 0: s = (1 − ρ) g², θ ← θ − lr g / (√s + ε), on the gradient clipped to
  // a global norm of 0.5 over the actor and the critic together.
  A2cOptions o = tiny(false);
  Rng rng = make_rng(2);
  A2c a2c(o, rng);
  const OnPolicyBatch batch = random_batch(a2c.policy(), 6, rng);
  a2c.loss_and_gradients(batch);
  const Eigen::VectorXd g_pi = a2c.policy().network().gradients();
  const Eigen::VectorXd g_v = a2c.value().gradients();
  const double norm = std::sqrt(g_pi.squaredNorm() + g_v.squaredNorm());
  const double scale = norm > 0.5 ? 0.5 / norm : 1.0;
  const Eigen::VectorXd theta = a2c.policy().network().parameters();
  const Eigen::VectorXd phi = a2c.value().parameters();
  const A2cLoss loss = a2c.update(batch);
  EXPECT_NEAR(loss.grad_norm, norm, 1e-12);
  auto expected = [&](const Eigen::VectorXd& p, const Eigen::VectorXd& g) {
    const Eigen::ArrayXd gc = g.array() * scale;
    return (p.array() - 7e-4 * gc / ((0.01 * gc.square()).sqrt() + 1e-5)).matrix().eval();
  };
  EXPECT_LT((a2c.policy().network().parameters() - expected(theta, g_pi)).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_LT((a2c.value().parameters() - expected(phi, g_v)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(a2c.updates(), 1);
}

TEST(A2c, SameSeedSameParameters) {
  auto run = [](std::uint64_t seed) {
    Rng rng = make_rng(seed);
    A2c a2c({.num_envs = 4, .num_steps = 5, .hidden_sizes = {16}}, rng);
    a2c.train(1000, rng);
    Eigen::VectorXd all(a2c.policy().network().num_parameters() + a2c.value().num_parameters());
    all << a2c.policy().network().parameters(), a2c.value().parameters();
    return all;
  };
  const Eigen::VectorXd a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(A2c, TrainCountsStepsAndEpisodes) {
  Rng rng = make_rng(5);
  A2c a2c({.num_envs = 4, .num_steps = 5, .hidden_sizes = {16}}, rng);
  const TrainingChunk chunk = a2c.train(1002, rng);  // rounded up to 251 synchronous steps
  EXPECT_EQ(chunk.steps, 1004);
  EXPECT_EQ(a2c.steps_done(), 1004);
  EXPECT_EQ(chunk.stats.updates, 50);  // 250 of the 251 steps filled 50 rollouts of 5
  EXPECT_EQ(chunk.episode_returns.size(), chunk.episode_ends.size());
  EXPECT_FALSE(chunk.episode_returns.empty());
  // CartPole gives +1 per step: the returns of the episodes that ended sum to at most 1004.
  EXPECT_LE(std::accumulate(chunk.episode_returns.begin(), chunk.episode_returns.end(), 0.0), 1004);
  EXPECT_TRUE(std::isfinite(chunk.stats.policy_loss));
  EXPECT_TRUE(std::isnan(chunk.stats.approx_kl));
}

TEST(A2c, LearnsCartPoleAShortRun) {
  // At most 60,000 steps with the CartPole defaults (8 envs × 5 steps, RMSProp 7e-4), stopping
  // at a test mean of 475. A uniformly random policy averages ≈ 22 steps per episode.
  // The bound 100 over 20 test episodes is far above chance and far below what learning gives:
  // the best test means of seeds 1-5 were 492.8, 478.8, 493.8, 500.0 and 496.8 (dev build; under
  // 1 s a seed, as each stops at 475).
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Rng rng = make_rng(seed);
    A2c a2c({}, rng);
    CartPole test_env;
    const TrainerResult r = train_policy(
        a2c, test_env, rng,
        {.epochs = 6, .steps_per_epoch = 10000, .test_episodes = 20, .stop_at_score = 475.0});
    RecordProperty("best_mean_seed" + std::to_string(seed), std::to_string(r.best_mean));
    EXPECT_GT(r.best_mean, 100.0);
  }
}

void expect_invalid(const std::function<void(A2cOptions&)>& change, const std::string& name) {
  A2cOptions o = tiny(false);
  change(o);
  Rng rng = make_rng(7);
  try {
    A2c a2c(o, rng);
    ADD_FAILURE() << "no exception for " << name;
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(A2c, RejectsBadOptions) {
  expect_invalid([](A2cOptions& o) { o.num_envs = 0; }, "num_envs");
  expect_invalid([](A2cOptions& o) { o.num_steps = 0; }, "num_steps");
  expect_invalid([](A2cOptions& o) { o.hidden_sizes = {0}; }, "hidden_sizes");
  expect_invalid([](A2cOptions& o) { o.gamma = 1.5; }, "gamma");
  expect_invalid([](A2cOptions& o) { o.gae_lambda = -0.1; }, "gae_lambda");
  expect_invalid([](A2cOptions& o) { o.learning_rate = 0.0; }, "learning_rate");
  expect_invalid([](A2cOptions& o) { o.learning_rate = NAN; }, "learning_rate");
  expect_invalid([](A2cOptions& o) { o.rmsprop_decay = 1.0; }, "rmsprop_decay");
  expect_invalid([](A2cOptions& o) { o.optimizer_epsilon = 0.0; }, "optimizer_epsilon");
  expect_invalid([](A2cOptions& o) { o.value_coefficient = -1.0; }, "value_coefficient");
  expect_invalid([](A2cOptions& o) { o.entropy_coefficient = INFINITY; }, "entropy_coefficient");
  expect_invalid([](A2cOptions& o) { o.max_grad_norm = -0.5; }, "max_grad_norm");
  expect_invalid([](A2cOptions& o) { o.value_learning_rate = 0.0; }, "value_learning_rate");
  expect_invalid([](A2cOptions& o) { o.initial_log_std = 5.0; }, "initial_log_std");
  expect_invalid([](A2cOptions& o) { o.policy_output_scale = 0.0; }, "policy_output_scale");
  expect_invalid([](A2cOptions& o) { o.environment = "Nope-v0"; }, "CartPole-v1");
  expect_invalid([](A2cOptions& o) { o.continuous_actions = true; }, "continuous");
}

}  // namespace
}  // namespace rl::deep
