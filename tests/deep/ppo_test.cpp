// PPO: the clipped objective (eq. 7) on hand cases, its derivative with respect to the
// ratio (exactly 0 past the clip range on the improving side, A elsewhere, and against finite
// differences), the adaptive-KL β rule (§4), the gradient of the whole loss L^{CLIP+VF+S} (and of
// the KL-penalty variant, and with a Gaussian policy) against central finite differences of the
// loss computed independently with deep/policy_heads.hpp, the KL and clip statistics by hand,
// learning-rate annealing, determinism, a short learning run and option validation.
//
// Finite differences: h = 1e-5 on O(1) losses of small tanh networks: truncation ≈ h² ≈ 1e-10,
// rounding ≈ 1e-11; the relative tolerance 1e-6 leaves a margin of 10⁴. The test batches keep
// every ratio at least 0.09 away from the kinks 1 ± ε, so the differences never straddle one.
#include "deep/ppo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/cartpole.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {
namespace {

// ------------------------------- the free functions ------------------------------------

TEST(PpoClipObjective, HandCases) {
  // ε = 0.2: min(1.5·1, 1.2·1) = 1.2; min(0.5·(−1), 0.8·(−1)) = −0.8.
  EXPECT_DOUBLE_EQ(ppo_clip_objective(1.5, 1.0, 0.2), 1.2);
  EXPECT_DOUBLE_EQ(ppo_clip_objective(0.5, -1.0, 0.2), -0.8);
  // Inside the range: r A. On the side that worsens the objective the unclipped term is the min.
  EXPECT_DOUBLE_EQ(ppo_clip_objective(1.1, 2.0, 0.2), 2.2);
  EXPECT_DOUBLE_EQ(ppo_clip_objective(0.5, 1.0, 0.2), 0.5);
  EXPECT_DOUBLE_EQ(ppo_clip_objective(1.5, -1.0, 0.2), -1.5);
  EXPECT_DOUBLE_EQ(ppo_clip_objective(3.0, 0.0, 0.2), 0.0);
}

TEST(PpoClipObjective, GradientIsZeroPastTheClipRangeOnTheImprovingSide) {
  EXPECT_EQ(ppo_clip_objective_gradient(1.3, 1.0, 0.2), 0.0);  // r > 1 + ε, A > 0
  EXPECT_EQ(ppo_clip_objective_gradient(5.0, 0.7, 0.2), 0.0);
  EXPECT_EQ(ppo_clip_objective_gradient(0.7, -1.0, 0.2), 0.0);  // r < 1 − ε, A < 0
  EXPECT_EQ(ppo_clip_objective_gradient(0.0, -3.0, 0.2), 0.0);
  EXPECT_EQ(ppo_clip_objective_gradient(1.1, 2.0, 0.2), 2.0);  // inside: A
  EXPECT_EQ(ppo_clip_objective_gradient(0.9, -2.0, 0.2), -2.0);
  EXPECT_EQ(ppo_clip_objective_gradient(0.5, 1.0, 0.2), 1.0);  // worsening side: unclipped
  EXPECT_EQ(ppo_clip_objective_gradient(1.5, -1.0, 0.2), -1.0);
  // Against central differences away from the kinks.
  for (const double r : {0.3, 0.7, 0.95, 1.05, 1.3, 2.0}) {
    for (const double a : {-1.5, 0.8}) {
      const double numeric =
          (ppo_clip_objective(r + 1e-6, a, 0.2) - ppo_clip_objective(r - 1e-6, a, 0.2)) / 2e-6;
      EXPECT_NEAR(ppo_clip_objective_gradient(r, a, 0.2), numeric, 1e-8) << r << " " << a;
    }
  }
}

TEST(PpoClipObjective, RejectsBadArguments) {
  EXPECT_THROW(ppo_clip_objective(1.0, 1.0, 0.0), InvalidOption);
  EXPECT_THROW(ppo_clip_objective(1.0, 1.0, 1.0), InvalidOption);
  EXPECT_THROW(ppo_clip_objective(-0.1, 1.0, 0.2), InvalidOption);
  EXPECT_THROW(ppo_clip_objective(NAN, 1.0, 0.2), InvalidOption);
  EXPECT_THROW(ppo_clip_objective_gradient(1.0, INFINITY, 0.2), InvalidOption);
  try {
    ppo_clip_objective(1.0, 1.0, 1.5);
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("epsilon"), std::string::npos);
  }
}

TEST(AdaptiveKlUpdate, DoublesHalvesOrKeeps) {
  // d_targ = 0.01: doubled above 0.015, halved below 0.00667, unchanged between.
  EXPECT_DOUBLE_EQ(adaptive_kl_update(1.0, 0.02, 0.01), 2.0);
  EXPECT_DOUBLE_EQ(adaptive_kl_update(3.0, 0.0151, 0.01), 6.0);
  EXPECT_DOUBLE_EQ(adaptive_kl_update(1.0, 0.005, 0.01), 0.5);
  EXPECT_DOUBLE_EQ(adaptive_kl_update(1.0, 0.0066, 0.01), 0.5);
  EXPECT_DOUBLE_EQ(adaptive_kl_update(1.0, 0.01, 0.01), 1.0);
  EXPECT_DOUBLE_EQ(adaptive_kl_update(1.0, 0.015, 0.01), 1.0);  // the boundaries stay
  EXPECT_DOUBLE_EQ(adaptive_kl_update(1.0, 0.0067, 0.01), 1.0);
  EXPECT_THROW(adaptive_kl_update(0.0, 0.01, 0.01), InvalidOption);
  EXPECT_THROW(adaptive_kl_update(1.0, NAN, 0.01), InvalidOption);
  EXPECT_THROW(adaptive_kl_update(1.0, 0.01, 0.0), InvalidOption);
}

// --------------------------------- the loss gradient -----------------------------------

Eigen::MatrixXd uniform_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double lo,
                               double hi) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = lo + (hi - lo) * uniform01(rng);
  }
  return m;
}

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

// L = −mean(surrogate) + c1 mean((V − R)²) − c2 mean(H), the surrogate written out here:
// min(r A, clamp(r, 1 − ε, 1 + ε) A) or r A − β ((r − 1) − log r).
double reference_loss(Ppo& ppo, const OnPolicyBatch& b) {
  const PpoOptions& o = ppo.options();
  Eigen::VectorXd lp, h;
  reference_log_probs(ppo.policy(), b, lp, h);
  double surrogate = 0.0, value_loss = 0.0;
  for (int j = 0; j < b.size(); ++j) {
    const double r = std::exp(lp(j) - b.log_probs(j));
    const double a = b.advantages(j);
    if (o.variant == PpoVariant::clip) {
      const double clipped = std::min(std::max(r, 1.0 - o.clip_epsilon), 1.0 + o.clip_epsilon);
      surrogate += std::min(r * a, clipped * a);
    } else {
      surrogate += r * a - ppo.kl_coefficient() * ((r - 1.0) - std::log(r));
    }
    const double v = ppo.value().predict(b.obs.col(j))(0);
    value_loss += (v - b.returns(j)) * (v - b.returns(j));
  }
  const double n = b.size();
  return -surrogate / n + o.value_coefficient * value_loss / n -
         o.entropy_coefficient * h.sum() / n;
}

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

PpoOptions tiny(bool continuous, PpoVariant variant) {
  return {.environment = continuous ? "Pendulum-v1" : "CartPole-v1",
          .continuous_actions = continuous,
          .num_envs = 2,
          .num_steps = 4,
          .num_minibatches = 2,
          .hidden_sizes = {5},
          .variant = variant,
          .initial_kl_coefficient = 0.7,
          .entropy_coefficient = 0.05,
          .policy_output_scale = 1.0};
}

// log π(a_j|s_j) − log π_old(a_j|s_j) of the test batch: ratios 1, e^{±0.1} ≈ 1.105 / 0.905
// (inside the clip range), e^{±0.5} ≈ 1.65 / 0.61 (outside).
const std::vector<double> kLogRatios{0.0, 0.1, -0.1, 0.5, -0.5, 0.5, -0.5, 0.1};
// Advantages with both signs past both ends: (r = 1.65, A > 0) and (r = 0.61, A < 0) are clipped
// with zero gradient; (1.65, A < 0) and (0.61, A > 0) are not.
const std::vector<double> kAdvantages{0.7, -1.2, 0.4, 1.5, -0.8, -1.1, 0.9, 2.0};

OnPolicyBatch test_batch(Ppo& ppo, Rng& rng) {
  StochasticPolicy& p = ppo.policy();
  const int n = 8;
  OnPolicyBatch b;
  b.resize(p.observation_size(), p.action_rows(), n);
  b.obs = uniform_matrix(p.observation_size(), n, rng, -1, 1);
  for (int j = 0; j < n; ++j) {
    if (p.continuous()) {
      b.actions.col(j) = uniform_matrix(p.action_size(), 1, rng, -2, 2);
    } else {
      b.actions(0, j) = uniform_int(rng, p.num_actions());
    }
    b.advantages(j) = kAdvantages[static_cast<std::size_t>(j)];
  }
  b.returns = uniform_matrix(n, 1, rng, -1, 3);
  const Eigen::VectorXd lp = p.evaluate(b.obs, b.actions);
  for (int j = 0; j < n; ++j) b.log_probs(j) = lp(j) - kLogRatios[static_cast<std::size_t>(j)];
  return b;
}

void check_full_loss_gradient(bool continuous, PpoVariant variant) {
  Rng rng = make_rng(1);
  Ppo ppo(tiny(continuous, variant), rng);
  if (continuous) ppo.policy().log_std() << -0.3;
  const OnPolicyBatch batch = test_batch(ppo, rng);
  const PpoLoss loss = ppo.loss_and_gradients(batch);
  EXPECT_NEAR(loss.total, reference_loss(ppo, batch), 1e-12);
  const Eigen::VectorXd policy_grad = ppo.policy().network().gradients();
  const Eigen::VectorXd log_std_grad = ppo.policy().log_std_gradient();
  const Eigen::VectorXd value_grad = ppo.value().gradients();
  auto total = [&] { return reference_loss(ppo, batch); };
  expect_gradient(ppo.policy().network().parameters(), policy_grad, total, "actor");
  expect_gradient(ppo.policy().log_std(), log_std_grad, total, "log σ");
  expect_gradient(ppo.value().parameters(), value_grad, total, "critic");
}

TEST(Ppo, ClipLossGradientMatchesFiniteDifferences) {
  check_full_loss_gradient(false, PpoVariant::clip);
}

TEST(Ppo, KlPenaltyLossGradientMatchesFiniteDifferences) {
  check_full_loss_gradient(false, PpoVariant::adaptive_kl);
}

TEST(Ppo, GaussianClipLossGradientMatchesFiniteDifferences) {
  check_full_loss_gradient(true, PpoVariant::clip);
}

TEST(Ppo, StatisticsOfAMinibatchByHand) {
  // With the log-ratios above: approx_kl = mean(log π_old − log π) = −(0 + 0.1 − 0.1 + 0.5 − 0.5
  // + 0.5 − 0.5 + 0.1)/8 = −0.0125; 4 of 8 ratios are outside [0.8, 1.2]; k3 = mean(e^x − 1 − x).
  Rng rng = make_rng(2);
  Ppo ppo(tiny(false, PpoVariant::clip), rng);
  const OnPolicyBatch batch = test_batch(ppo, rng);
  const PpoLoss loss = ppo.loss_and_gradients(batch);
  EXPECT_NEAR(loss.approx_kl, -0.0125, 1e-12);
  EXPECT_DOUBLE_EQ(loss.clip_fraction, 0.5);
  double k3 = 0.0;
  for (const double x : kLogRatios) k3 += std::exp(x) - 1.0 - x;
  EXPECT_NEAR(loss.kl_k3, k3 / 8.0, 1e-12);
}

TEST(Ppo, AdaptiveKlCoefficientFollowsTheRuleAfterARollout) {
  // With one minibatch per epoch and E = 2, the rule is driven by the k3 KL of the whole rollout
  // after one Adam step (the second epoch's loss, before its step). A run with E = 1 from the
  // same seed stops exactly there (the same shuffle, the same step), so that KL can be measured
  // on its rollout: K = mean((r − 1) − log r). The β rule is then checked with d_targ chosen on
  // each side of K: K > 1.5 d_targ doubles β = 0.7, K < d_targ / 1.5 halves it, else it stays.
  auto options = [](int epochs, double kl_target) {
    PpoOptions o = tiny(false, PpoVariant::adaptive_kl);
    o.hidden_sizes = {16};
    o.num_minibatches = 1;
    o.epochs = epochs;
    o.kl_target = kl_target;
    o.anneal_learning_rate = false;
    o.learning_rate = 1e-2;
    return o;
  };
  Rng first_rng = make_rng(3);
  Ppo first(options(1, 0.01), first_rng);
  first.train(8, first_rng);  // one rollout: 2 envs × 4 steps, one minibatch step
  ASSERT_EQ(first.collector().batch().size(), 8);
  const double k = first.loss_and_gradients(first.collector().batch()).kl_k3;
  ASSERT_GT(k, 1e-12);
  for (const auto& [target, beta] : {std::pair{k / 2.0, 1.4}, std::pair{k, 0.7},
                                     std::pair{k * 0.7, 0.7}, std::pair{k * 2.0, 0.35}}) {
    Rng rng = make_rng(3);
    Ppo ppo(options(2, target), rng);
    const TrainingChunk chunk = ppo.train(8, rng);
    EXPECT_EQ(chunk.stats.updates, 2);  // 2 epochs × 1 minibatch
    EXPECT_EQ(chunk.stats.kl_coefficient, beta) << "K " << k << " d_targ " << target;
    EXPECT_EQ(ppo.kl_coefficient(), beta);
  }
}

Eigen::VectorXd all_parameters(Ppo& ppo) {
  Eigen::VectorXd all(ppo.policy().network().num_parameters() + ppo.value().num_parameters());
  all << ppo.policy().network().parameters(), ppo.value().parameters();
  return all;
}

TEST(Ppo, AnnealedLearningRateReachesZeroAtTotalSteps) {
  // total_steps = one rollout: its update runs at lr · (1 − 8/8) = 0 and changes nothing;
  // without annealing the same rollout moves the parameters.
  for (const bool anneal : {true, false}) {
    Rng rng = make_rng(4);
    PpoOptions o = tiny(false, PpoVariant::clip);
    o.anneal_learning_rate = anneal;
    o.total_steps = 8;
    Ppo ppo(o, rng);
    const Eigen::VectorXd before = all_parameters(ppo);
    ppo.train(8, rng);
    if (anneal) {
      EXPECT_EQ(all_parameters(ppo), before);
      EXPECT_EQ(ppo.learning_rate(), 0.0);
    } else {
      EXPECT_NE(all_parameters(ppo), before);
      EXPECT_EQ(ppo.learning_rate(), o.learning_rate);
    }
  }
}

TEST(Ppo, AnnealedLearningRateIsLinearInTheStepsDone) {
  // total_steps = 4 rollouts of 8 steps. steps_done counts the rollout just collected, so the
  // three updates run at lr · (1 − 8/32), lr · (1 − 16/32), lr · (1 − 24/32) = 0.75, 0.5 and
  // 0.25 of lr = 1e-3.
  Rng rng = make_rng(4);
  PpoOptions o = tiny(false, PpoVariant::clip);
  o.learning_rate = 1e-3;
  o.total_steps = 32;
  Ppo ppo(o, rng);
  EXPECT_EQ(ppo.learning_rate(), 1e-3);
  for (const double expected : {0.75e-3, 0.5e-3, 0.25e-3}) {
    ppo.train(8, rng);
    EXPECT_DOUBLE_EQ(ppo.learning_rate(), expected) << ppo.steps_done();
  }
}

TEST(Ppo, SameSeedSameParameters) {
  auto run = [](std::uint64_t seed) {
    Rng rng = make_rng(seed);
    Ppo ppo({.num_envs = 2, .num_steps = 32, .hidden_sizes = {16}}, rng);
    ppo.train(256, rng);
    return all_parameters(ppo);
  };
  const Eigen::VectorXd a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Ppo, LearnsCartPoleAShortRun) {
  // 30,720 steps (30 rollouts) of the CartPole defaults. A uniformly random policy averages ≈ 22
  // steps per episode. The bound 150 over 20 test episodes is far above chance and below what
  // learning gives: the best test means of seeds 1-5 were 348.6, 233.1, 277.7, 302.1 and 323.4
  // (dev build; about 1.3 s a seed).
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Rng rng = make_rng(seed);
    Ppo ppo({}, rng);
    CartPole test_env;
    const TrainerResult r = train_policy(
        ppo, test_env, rng, {.epochs = 3, .steps_per_epoch = 10240, .test_episodes = 20});
    RecordProperty("best_mean_seed" + std::to_string(seed), std::to_string(r.best_mean));
    EXPECT_GT(r.best_mean, 150.0);
  }
}

void expect_invalid(const std::function<void(PpoOptions&)>& change, const std::string& name) {
  PpoOptions o = tiny(false, PpoVariant::clip);
  change(o);
  Rng rng = make_rng(8);
  try {
    Ppo ppo(o, rng);
    ADD_FAILURE() << "no exception for " << name;
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(Ppo, RejectsBadOptions) {
  expect_invalid([](PpoOptions& o) { o.num_envs = 0; }, "num_envs");
  expect_invalid([](PpoOptions& o) { o.num_steps = 0; }, "num_steps");
  expect_invalid([](PpoOptions& o) { o.epochs = 0; }, "epochs");
  expect_invalid([](PpoOptions& o) { o.num_minibatches = 0; }, "num_minibatches");
  expect_invalid([](PpoOptions& o) { o.num_minibatches = 3; }, "num_minibatches");  // 8 % 3
  expect_invalid([](PpoOptions& o) { o.num_minibatches = 16; }, "num_minibatches");
  expect_invalid([](PpoOptions& o) { o.hidden_sizes = {4, 0}; }, "hidden_sizes");
  expect_invalid([](PpoOptions& o) { o.gamma = -0.1; }, "gamma");
  expect_invalid([](PpoOptions& o) { o.gae_lambda = 1.1; }, "gae_lambda");
  expect_invalid([](PpoOptions& o) { o.clip_epsilon = 0.0; }, "clip_epsilon");
  expect_invalid([](PpoOptions& o) { o.clip_epsilon = 1.0; }, "clip_epsilon");
  expect_invalid([](PpoOptions& o) { o.kl_target = 0.0; }, "kl_target");
  expect_invalid([](PpoOptions& o) { o.initial_kl_coefficient = -1.0; }, "initial_kl_coefficient");
  expect_invalid([](PpoOptions& o) { o.value_coefficient = NAN; }, "value_coefficient");
  expect_invalid([](PpoOptions& o) { o.entropy_coefficient = -0.01; }, "entropy_coefficient");
  expect_invalid([](PpoOptions& o) { o.learning_rate = 0.0; }, "learning_rate");
  expect_invalid([](PpoOptions& o) { o.adam_epsilon = 0.0; }, "adam_epsilon");
  expect_invalid([](PpoOptions& o) { o.total_steps = 0; }, "total_steps");
  expect_invalid([](PpoOptions& o) { o.max_grad_norm = -1.0; }, "max_grad_norm");
  expect_invalid([](PpoOptions& o) { o.initial_log_std = -30.0; }, "initial_log_std");
  expect_invalid([](PpoOptions& o) { o.policy_output_scale = 2.0; }, "policy_output_scale");
  expect_invalid([](PpoOptions& o) { o.environment = "Nope-v0"; }, "CartPole-v1");
}

}  // namespace
}  // namespace rl::deep
