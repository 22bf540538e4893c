// Backpropagation against central finite differences: every activation, every loss (with sample
// weights and masks), a deep mixed network; and the check itself catches a wrong gradient.
//
// Tolerance: in double precision with h = 1e-5 the central difference has truncation error
// O(h² L‴) ≈ 1e-10 and rounding error O(ε_mach L / h) ≈ 1e-11, so for gradients of order 1e-2 or
// more the relative error is ≲ 1e-8; the bound 1e-6 leaves a margin of 100×. ReLU and Huber have
// kinks where a finite difference straddling them would be wrong; with these seeds no
// pre-activation or residual lies within 1e-5 of a kink (a test that hit one would fail loudly,
// not pass silently).
#include "deep/gradient_check.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/rng.hpp"
#include "deep/losses.hpp"

namespace rl::deep {
namespace {

constexpr double kTolerance = 1e-6;

// A deterministic matrix with entries uniform in [lo, hi), from rl::Rng.
Eigen::MatrixXd uniform_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double lo = -1.0,
                               double hi = 1.0) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = lo + (hi - lo) * uniform01(rng);
  }
  return m;
}

// Random non-zero biases so that ReLU units are neither all on nor all off.
Mlp network(const MlpOptions& options, Rng& rng) {
  Mlp net(options, rng);
  for (int l = 0; l < net.num_layers(); ++l) {
    net.biases(l) = uniform_matrix(net.biases(l).size(), 1, rng, -0.5, 0.5);
  }
  return net;
}

void expect_passes(const GradientCheckResult& r, const std::string& what) {
  EXPECT_LT(r.max_parameter_error, kTolerance)
      << what << ": parameter " << r.worst_parameter << " analytic " << r.worst_analytic
      << " numeric " << r.worst_numeric;
  EXPECT_LT(r.max_input_error, kTolerance) << what;
  EXPECT_LE(r.max_relative_error, kTolerance) << what;
}

class EveryActivation : public ::testing::TestWithParam<Activation> {};

TEST_P(EveryActivation, MseThroughTwoHiddenLayers) {
  Rng rng = make_rng(100);
  Mlp net = network({.layer_sizes = {3, 7, 5, 2}, .hidden = GetParam(), .output = GetParam()}, rng);
  const Eigen::MatrixXd x = uniform_matrix(3, 6, rng);
  const Eigen::MatrixXd y = uniform_matrix(2, 6, rng);
  const auto r = check_gradients(
      net, x, [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) { return mse_loss(out, y, g); });
  expect_passes(r, std::string(to_string(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Activations, EveryActivation,
                         ::testing::Values(Activation::identity, Activation::relu,
                                           Activation::tanh),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

TEST(GradientCheck, MixedActivationsDeepNetwork) {
  Rng rng = make_rng(101);
  Mlp net = network(
      {.layer_sizes = {4, 8, 8, 8, 3},
       .activations = {Activation::tanh, Activation::relu, Activation::identity, Activation::tanh}},
      rng);
  const Eigen::MatrixXd x = uniform_matrix(4, 5, rng);
  const Eigen::MatrixXd y = uniform_matrix(3, 5, rng);
  expect_passes(check_gradients(net, x,
                                [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) {
                                  return mse_loss(out, y, g);
                                }),
                "mixed");
}

TEST(GradientCheck, HuberWithWeightsAndTheDqnMask) {
  Rng rng = make_rng(102);
  Mlp net = network({.layer_sizes = {4, 16, 16, 2}}, rng);
  const Eigen::MatrixXd x = uniform_matrix(4, 8, rng);
  // Targets 0 or ±3 away, so some residuals are in the quadratic and some in the linear part.
  Eigen::MatrixXd y = net.forward(x);
  for (Eigen::Index j = 0; j < y.cols(); ++j) y(0, j) += (j % 2 == 0 ? 3.0 : -0.3);
  for (Eigen::Index j = 0; j < y.cols(); ++j) y(1, j) += (j % 3 == 0 ? -2.5 : 0.4);
  Eigen::VectorXd w = uniform_matrix(8, 1, rng, 0.1, 1.0);  // importance weights
  Eigen::MatrixXd mask = Eigen::MatrixXd::Zero(2, 8);       // the chosen action of each column
  for (Eigen::Index j = 0; j < 8; ++j) mask(j % 2 == 0 ? 0 : 1, j) = 1.0;
  for (double delta : {1.0, 0.5}) {
    expect_passes(check_gradients(net, x,
                                  [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) {
                                    return huber_loss(out, y, g, delta, {&w, &mask});
                                  }),
                  "huber");
  }
  // The masked output gets no gradient: the last layer's weights of the unchosen row in the
  // columns... summed over the batch only chosen entries contribute, so with the mask of
  // action 0 only, row 1 of W₂ gets gradient 0.
  Eigen::MatrixXd only0 = Eigen::MatrixXd::Zero(2, 8);
  only0.row(0).setOnes();
  Eigen::MatrixXd g;
  huber_loss(net.forward(x), y, g, 1.0, {.mask = &only0});
  net.backward(g);
  EXPECT_TRUE(net.weight_gradients(2).row(1).isZero(0.0));
  EXPECT_FALSE(net.weight_gradients(2).row(0).isZero(0.0));
}

TEST(GradientCheck, SoftmaxCrossEntropyLabelsAndDistributions) {
  Rng rng = make_rng(103);
  Mlp net = network({.layer_sizes = {3, 10, 4}, .hidden = Activation::tanh}, rng);
  const Eigen::MatrixXd x = uniform_matrix(3, 6, rng);
  const std::vector<int> labels{0, 3, 1, 2, 2, 1};
  Eigen::VectorXd advantages(6);
  advantages << 1.0, -0.5, 2.0, 0.3, -1.2, 0.7;  // weights may be negative (policy gradients)
  expect_passes(check_gradients(net, x,
                                [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) {
                                  return softmax_cross_entropy(out, labels, g,
                                                               {.sample_weights = &advantages});
                                }),
                "cross-entropy labels");
  Eigen::MatrixXd t = uniform_matrix(4, 6, rng, 0.0, 1.0);
  for (Eigen::Index j = 0; j < 6; ++j) t.col(j) /= t.col(j).sum();
  expect_passes(check_gradients(net, x,
                                [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) {
                                  return softmax_cross_entropy(out, t, g);
                                }),
                "cross-entropy distributions");
  // Illegal actions masked out of the softmax: class 3 is illegal in every column, class 0 in
  // the odd ones; the target distributions live on the legal classes.
  Eigen::MatrixXd legal = Eigen::MatrixXd::Ones(4, 6);
  legal.row(3).setZero();
  for (Eigen::Index j = 1; j < 6; j += 2) legal(0, j) = 0.0;
  Eigen::MatrixXd tl = t.cwiseProduct(legal);
  for (Eigen::Index j = 0; j < 6; ++j) tl.col(j) /= tl.col(j).sum();
  expect_passes(check_gradients(net, x,
                                [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) {
                                  return softmax_cross_entropy(out, tl, g, {.mask = &legal});
                                }),
                "cross-entropy masked");
}

TEST(GradientCheck, LogSoftmaxLayerUnderALinearLoss) {
  // L = Σ c_ij log_softmax(z)_ij, whose gradient dL/dz comes from log_softmax_backward.
  Rng rng = make_rng(104);
  Mlp net = network({.layer_sizes = {2, 6, 3}, .hidden = Activation::relu}, rng);
  const Eigen::MatrixXd x = uniform_matrix(2, 5, rng);
  const Eigen::MatrixXd c = uniform_matrix(3, 5, rng);
  Eigen::MatrixXd y;
  expect_passes(check_gradients(net, x,
                                [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) {
                                  log_softmax(out, y);
                                  log_softmax_backward(y, c, g);
                                  return c.cwiseProduct(y).sum();
                                }),
                "log-softmax");
}

TEST(GradientCheck, CatchesAWrongGradient) {
  // A loss whose reported gradient is 10 % too large must fail the check.
  Rng rng = make_rng(105);
  Mlp net = network({.layer_sizes = {2, 4, 1}, .hidden = Activation::tanh}, rng);
  const Eigen::MatrixXd x = uniform_matrix(2, 3, rng);
  const Eigen::MatrixXd y = uniform_matrix(1, 3, rng);
  const auto r = check_gradients(net, x, [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) {
    const double loss = mse_loss(out, y, g);
    g *= 1.1;
    return loss;
  });
  // relative error |1.1a − a| / (1.1|a| + |a|) = 0.1/2.1 ≈ 0.048
  EXPECT_NEAR(r.max_parameter_error, 0.1 / 2.1, 1e-6);
  EXPECT_GT(r.max_relative_error, 0.04);
}

TEST(GradientCheck, LeavesParametersUnchanged) {
  Rng rng = make_rng(106);
  Mlp net = network({.layer_sizes = {2, 4, 1}}, rng);
  const Eigen::VectorXd before = net.parameters();
  const Eigen::MatrixXd x = uniform_matrix(2, 3, rng);
  const Eigen::MatrixXd y = uniform_matrix(1, 3, rng);
  check_gradients(
      net, x, [&](const Eigen::MatrixXd& out, Eigen::MatrixXd& g) { return mse_loss(out, y, g); });
  EXPECT_EQ(net.parameters(), before);
}

}  // namespace
}  // namespace rl::deep
