// StochasticPolicy: log-probs and entropies against closed forms on hand-set networks and against
// deep/policy_heads.hpp on random ones, sampling against the heads' samplers at the same seed,
// the backward pass (weights on ∂ log π and ∂H) against finite differences through
// deep/gradient_check.hpp (network parameters) and by hand (log σ), the test-time action, and
// option validation.
//
// Finite differences: central differences with h = 1e-5 on O(1) losses of tanh networks have
// truncation error ≈ h² ≈ 1e-10 and rounding ≈ 1e-11, so a relative tolerance of 1e-6 has a
// margin of 10⁴ and still catches a wrong sign or a missing term.
#include "deep/stochastic_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/gradient_check.hpp"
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

std::vector<Action> as_actions(const Eigen::MatrixXd& row) {
  std::vector<Action> a;
  for (Eigen::Index j = 0; j < row.cols(); ++j) a.push_back(static_cast<Action>(row(0, j)));
  return a;
}

TEST(StochasticPolicy, CategoricalLogProbAndEntropyOfHandLogits) {
  // A single identity layer {2, 2} with W = I, b = 0: logits = obs. obs = (ln 3, 0) gives
  // π = (3/4, 1/4): log π(0) = ln 0.75 = −0.287682, log π(1) = ln 0.25 = −1.386294,
  // H = −(0.75 ln 0.75 + 0.25 ln 0.25) = 0.562335.
  Rng rng = make_rng(1);
  StochasticPolicy policy({.layer_sizes = {2, 2}}, rng);
  policy.network().weights(0) = Eigen::Matrix2d::Identity();
  policy.network().biases(0).setZero();
  Eigen::MatrixXd obs(2, 2);
  obs << std::log(3.0), std::log(3.0), 0.0, 0.0;
  Eigen::MatrixXd actions(1, 2);
  actions << 0, 1;
  const Eigen::VectorXd lp = policy.evaluate(obs, actions);
  EXPECT_NEAR(lp(0), -0.2876820724517809, 1e-12);
  EXPECT_NEAR(lp(1), -1.3862943611198906, 1e-12);
  EXPECT_NEAR(policy.entropies()(0), 0.5623351446188083, 1e-12);
  EXPECT_NEAR(policy.entropies()(1), 0.5623351446188083, 1e-12);
}

TEST(StochasticPolicy, GaussianAtItsMeanWithUnitSigma) {
  // One identity layer {1, 1} with w = 0, b = 0.3: μ = 0.3 for every obs; log σ = 0.
  // At u = μ: log p = −½ log 2π = −0.918939; H = ½ log(2πe) = 1.418939. At u = μ + 2 with
  // log σ = ln 2 (σ = 2): z = 1, log p = −½ − ln 2 − ½ log 2π = −2.112086; H = ln 2 + 1.418939.
  Rng rng = make_rng(2);
  StochasticPolicy policy({.layer_sizes = {1, 1}, .continuous = true}, rng);
  policy.network().weights(0).setZero();
  policy.network().biases(0).setConstant(0.3);
  Eigen::MatrixXd obs(1, 1);
  obs << 5.0;
  Eigen::MatrixXd u(1, 1);
  u << 0.3;
  EXPECT_NEAR(policy.evaluate(obs, u)(0), -0.9189385332046727, 1e-12);
  EXPECT_NEAR(policy.entropies()(0), 1.4189385332046727, 1e-12);
  policy.log_std()(0) = std::log(2.0);
  u << 2.3;
  EXPECT_NEAR(policy.evaluate(obs, u)(0), -2.1120857137646180, 1e-12);
  EXPECT_NEAR(policy.entropies()(0), std::log(2.0) + 1.4189385332046727, 1e-12);
}

TEST(StochasticPolicy, BatchAgreesWithThePolicyHeads) {
  Rng rng = make_rng(3);
  StochasticPolicy discrete({.layer_sizes = {3, 5, 4}, .output_scale = 1.0}, rng);
  const Eigen::MatrixXd obs = uniform_matrix(3, 6, rng, -1, 1);
  Eigen::MatrixXd actions(1, 6);
  actions << 0, 1, 2, 3, 1, 2;
  discrete.evaluate(obs, actions);
  const Eigen::MatrixXd logits = discrete.network().forward(obs);
  const Eigen::VectorXd lp = categorical_log_prob(logits, as_actions(actions));
  const Eigen::VectorXd h = categorical_entropy(logits);
  discrete.evaluate(obs, actions);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(discrete.log_probs()(j), lp(j), 1e-12);
    EXPECT_NEAR(discrete.entropies()(j), h(j), 1e-12);
  }

  StochasticPolicy gaussian({.layer_sizes = {3, 5, 2}, .continuous = true, .initial_log_std = -0.5},
                            rng);
  gaussian.log_std() << -0.5, 0.25;
  const Eigen::MatrixXd u = uniform_matrix(2, 6, rng, -2, 2);
  gaussian.evaluate(obs, u);
  const Eigen::MatrixXd mean = gaussian.network().forward(obs);
  const Eigen::MatrixXd log_std = gaussian.log_std().replicate(1, 6);
  const Eigen::VectorXd glp = gaussian_log_prob(mean, log_std, u);
  const Eigen::VectorXd gh = gaussian_entropy(log_std);
  gaussian.evaluate(obs, u);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(gaussian.log_probs()(j), glp(j), 1e-12);
    EXPECT_NEAR(gaussian.entropies()(j), gh(j), 1e-12);
  }
}

TEST(StochasticPolicy, ActDrawsAsTheHeadSamplers) {
  // act() must consume the stream exactly as categorical_sample / gaussian_sample do on one
  // column, and report the log-prob the heads give.
  Rng init = make_rng(4);
  StochasticPolicy discrete({.layer_sizes = {2, 4, 3}, .output_scale = 1.0}, init);
  StochasticPolicy gaussian({.layer_sizes = {2, 4, 2}, .continuous = true, .initial_log_std = -0.3},
                            init);
  const Eigen::Vector2d x(0.4, -0.7);
  const std::vector<double> obs{x(0), x(1)};
  const Eigen::MatrixXd logits = discrete.network().predict(x);
  const Eigen::MatrixXd mean = gaussian.network().predict(x);
  const Eigen::MatrixXd log_std = gaussian.log_std();
  Rng a = make_rng(5), b = make_rng(5);
  for (int k = 0; k < 50; ++k) {
    const PolicySample s = discrete.act(obs, a, {});
    const Action expected = categorical_sample(logits, b)[0];
    ASSERT_EQ(s.action, expected);
    EXPECT_NEAR(s.log_prob, categorical_log_prob(logits, {expected})(0), 1e-12);
  }
  std::vector<double> u(2);
  for (int k = 0; k < 50; ++k) {
    const PolicySample s = gaussian.act(obs, a, u);
    const GaussianSample expected = gaussian_sample(mean, log_std, b);
    ASSERT_NEAR(u[0], expected.raw(0, 0), 1e-12);
    ASSERT_NEAR(u[1], expected.raw(1, 0), 1e-12);
    EXPECT_NEAR(s.log_prob, expected.log_prob(0), 1e-10);
  }
}

TEST(StochasticPolicy, TestActionIsArgmaxOrMean) {
  Rng rng = make_rng(6);
  StochasticPolicy discrete({.layer_sizes = {2, 3}}, rng);
  discrete.network().weights(0).setZero();
  discrete.network().biases(0) << 0.1, 0.7, 0.7;  // the first of the equal maxima: 1
  EXPECT_EQ(discrete.test_action(std::vector<double>{1.0, 2.0}, {}), 1);
  StochasticPolicy gaussian({.layer_sizes = {2, 1}, .continuous = true}, rng);
  gaussian.network().weights(0) << 1.0, -1.0;
  gaussian.network().biases(0) << 0.5;
  std::vector<double> a(1);
  EXPECT_EQ(gaussian.test_action(std::vector<double>{1.0, 3.0}, a), 0);
  EXPECT_DOUBLE_EQ(a[0], 1.0 - 3.0 + 0.5);
}

// L = −Σ w_j log π(a_j|s_j) − Σ e_j H_j of a network output, computed with the policy heads.
double reference_loss(const StochasticPolicy& policy, const Eigen::MatrixXd& output,
                      const Eigen::MatrixXd& actions, const Eigen::VectorXd& w,
                      const Eigen::VectorXd& e) {
  if (!policy.continuous()) {
    return -w.dot(categorical_log_prob(output, as_actions(actions))) -
           e.dot(categorical_entropy(output));
  }
  const Eigen::MatrixXd log_std = policy.log_std().replicate(1, output.cols());
  return -w.dot(gaussian_log_prob(output, log_std, actions)) - e.dot(gaussian_entropy(log_std));
}

void check_backward(bool continuous) {
  Rng rng = make_rng(continuous ? 8 : 7);
  StochasticPolicy policy(
      {.layer_sizes = {3, 4, continuous ? 2 : 3}, .continuous = continuous, .output_scale = 1.0},
      rng);
  if (continuous) policy.log_std() << -0.4, 0.3;
  const int n = 5;
  const Eigen::MatrixXd obs = uniform_matrix(3, n, rng, -1, 1);
  Eigen::MatrixXd actions(continuous ? 2 : 1, n);
  if (continuous) {
    actions = uniform_matrix(2, n, rng, -2, 2);
  } else {
    actions << 0, 2, 1, 1, 0;
  }
  const Eigen::VectorXd w = uniform_matrix(n, 1, rng, -1, 1);
  const Eigen::VectorXd e = uniform_matrix(n, 1, rng, 0, 0.5);

  // Network parameters: the analytic dL/d(output) comes from StochasticPolicy::backward, the loss
  // value from the policy heads; check_gradients differentiates the latter numerically.
  const OutputLoss loss = [&](const Eigen::MatrixXd& output, Eigen::MatrixXd& gradient) {
    const Eigen::MatrixXd out = output;  // evaluate() runs the forward pass again
    policy.evaluate(obs, actions);
    policy.backward(w, e);
    gradient = policy.output_gradient();
    return reference_loss(policy, out, actions, w, e);
  };
  const GradientCheckResult r = check_gradients(policy.network(), obs, loss);
  EXPECT_LT(r.max_parameter_error, 1e-6) << "worst parameter " << r.worst_parameter << ": "
                                         << r.worst_analytic << " vs " << r.worst_numeric;

  if (!continuous) return;
  // log σ by hand: central differences of the reference loss.
  policy.evaluate(obs, actions);
  policy.backward(w, e);
  const Eigen::VectorXd analytic = policy.log_std_gradient();
  const Eigen::MatrixXd output = policy.network().forward(obs);
  for (int i = 0; i < 2; ++i) {
    const double saved = policy.log_std()(i);
    policy.log_std()(i) = saved + 1e-5;
    const double plus = reference_loss(policy, output, actions, w, e);
    policy.log_std()(i) = saved - 1e-5;
    const double minus = reference_loss(policy, output, actions, w, e);
    policy.log_std()(i) = saved;
    const double numeric = (plus - minus) / 2e-5;
    EXPECT_NEAR(analytic(i), numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << "log σ " << i;
  }
}

TEST(StochasticPolicy, CategoricalBackwardMatchesFiniteDifferences) {
  check_backward(false);
}

TEST(StochasticPolicy, GaussianBackwardMatchesFiniteDifferences) {
  check_backward(true);
}

TEST(StochasticPolicy, OutputScaleShrinksTheLastLayer) {
  Rng a = make_rng(9), b = make_rng(9);
  StochasticPolicy full({.layer_sizes = {4, 8, 2}, .output_scale = 1.0}, a);
  StochasticPolicy small({.layer_sizes = {4, 8, 2}, .output_scale = 0.01}, b);
  EXPECT_TRUE(small.network().weights(1).isApprox(0.01 * full.network().weights(1)));
  EXPECT_TRUE(small.network().weights(0).isApprox(full.network().weights(0)));
}

void expect_invalid(const StochasticPolicyOptions& o, const std::string& name) {
  Rng rng = make_rng(10);
  try {
    StochasticPolicy p(o, rng);
    ADD_FAILURE() << "no exception for " << name;
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(StochasticPolicy, RejectsBadOptions) {
  expect_invalid({.layer_sizes = {4}}, "layer_sizes");
  expect_invalid({.layer_sizes = {4, 0, 2}}, "layer_sizes");
  expect_invalid({.layer_sizes = {4, 1}}, "actions");
  expect_invalid({.layer_sizes = {4, 1}, .continuous = true, .initial_log_std = 3.0},
                 "initial_log_std");
  expect_invalid({.layer_sizes = {4, 1}, .continuous = true, .initial_log_std = NAN},
                 "initial_log_std");
  expect_invalid({.output_scale = 0.0}, "output_scale");
  expect_invalid({.output_scale = 1.5}, "output_scale");
}

TEST(StochasticPolicy, RejectsBadBatches) {
  Rng rng = make_rng(11);
  StochasticPolicy policy({.layer_sizes = {2, 3}}, rng);
  const Eigen::MatrixXd obs = Eigen::MatrixXd::Zero(2, 2);
  Eigen::MatrixXd actions(1, 2);
  actions << 0, 3;  // 3 is not an action
  EXPECT_THROW(policy.evaluate(obs, actions), InvalidOption);
  actions << 0, 0.5;
  EXPECT_THROW(policy.evaluate(obs, actions), InvalidOption);
  EXPECT_THROW(policy.evaluate(obs, Eigen::MatrixXd::Zero(1, 3)), InvalidOption);
  actions << 0, 1;
  policy.evaluate(obs, actions);
  EXPECT_THROW(policy.backward(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)), InvalidOption);
}

}  // namespace
}  // namespace rl::deep
