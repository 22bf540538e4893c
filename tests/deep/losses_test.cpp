// Losses: values and gradients computed by hand (with sample weights and masks), numerical
// stability of the softmax, and option/shape checks. Their backpropagation through a network is
// checked by finite differences in gradient_check_test.cpp.
#include "deep/losses.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace rl::deep {
namespace {

Eigen::MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> row_major) {
  Eigen::MatrixXd m(rows, cols);
  auto it = row_major.begin();
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
  }
  return m;
}

// P − T = e = [1 0; 2 −1] (two samples in the columns).
const Eigen::MatrixXd P = mat(2, 2, {1, 2, 3, 4});
const Eigen::MatrixXd T = mat(2, 2, {0, 2, 1, 5});

TEST(MseLoss, ByHand) {
  Eigen::MatrixXd g;
  // L = (1/2)(1 + 4 + 0 + 1) = 3; dL/dP = 2e/2 = e.
  EXPECT_DOUBLE_EQ(mse_loss(P, T, g), 3.0);
  EXPECT_EQ(g, mat(2, 2, {1, 0, 2, -1}));
}

TEST(MseLoss, SampleWeights) {
  Eigen::MatrixXd g;
  const Eigen::VectorXd w = Eigen::Vector2d(1.0, 0.5);
  // L = (1/2)(1·(1 + 4) + 0.5·(0 + 1)) = 2.75; column j of dL/dP = w_j e_j.
  EXPECT_DOUBLE_EQ(mse_loss(P, T, g, {.sample_weights = &w}), 2.75);
  EXPECT_EQ(g, mat(2, 2, {1, 0, 2, -0.5}));
}

TEST(MseLoss, MaskKeepsOnlyTheChosenOutputs) {
  Eigen::MatrixXd g;
  const Eigen::MatrixXd m = mat(2, 2, {1, 0, 0, 1});  // output 0 of sample 0, output 1 of sample 1
  // L = (1/2)(1² + (−1)²) = 1 (divided by the 2 samples, not by the 2 unmasked entries... equal
  // here; see the next case).
  EXPECT_DOUBLE_EQ(mse_loss(P, T, g, {.mask = &m}), 1.0);
  EXPECT_EQ(g, mat(2, 2, {1, 0, 0, -1}));
  const Eigen::MatrixXd one = mat(2, 2, {0, 0, 1, 0});  // only e = 2 counts: L = 4/2
  EXPECT_DOUBLE_EQ(mse_loss(P, T, g, {.mask = &one}), 2.0);
  EXPECT_EQ(g, mat(2, 2, {0, 0, 2, 0}));
}

TEST(HuberLoss, ByHandBothSidesOfDelta) {
  Eigen::MatrixXd g;
  const Eigen::MatrixXd p = mat(1, 3, {0.5, 3.0, -2.0});
  const Eigen::MatrixXd t = Eigen::MatrixXd::Zero(1, 3);
  // δ = 1: ½·0.25 + 1·(3 − ½) + 1·(2 − ½) = 0.125 + 2.5 + 1.5 = 4.125, over 3 samples.
  EXPECT_DOUBLE_EQ(huber_loss(p, t, g), 4.125 / 3.0);
  EXPECT_TRUE(g.isApprox(mat(1, 3, {0.5, 1.0, -1.0}) / 3.0, 1e-15));
  // δ = 2: ½·0.25 + 2·(3 − 1) + ½·4 = 0.125 + 4 + 2 = 6.125.
  EXPECT_DOUBLE_EQ(huber_loss(p, t, g, 2.0), 6.125 / 3.0);
  EXPECT_TRUE(g.isApprox(mat(1, 3, {0.5, 2.0, -2.0}) / 3.0, 1e-15));
  // At |e| = δ both branches agree: ½ δ² = δ(δ − ½δ).
  EXPECT_DOUBLE_EQ(huber_loss(mat(1, 1, {1.0}), mat(1, 1, {0.0}), g), 0.5);
  EXPECT_DOUBLE_EQ(g(0, 0), 1.0);
}

TEST(HuberLoss, WeightsAndMaskTogether) {
  Eigen::MatrixXd g;
  const Eigen::VectorXd w = Eigen::Vector2d(0.5, 2.0);
  const Eigen::MatrixXd m = mat(2, 2, {0, 1, 1, 0});  // e = 2 of sample 0, e = 0 of sample 1
  // L = (1/2)(0.5·1·(2 − ½) + 2·0) = 0.375; gradient 0.5·1/2 at (1,0).
  EXPECT_DOUBLE_EQ(huber_loss(P, T, g, 1.0, {&w, &m}), 0.375);
  EXPECT_EQ(g, mat(2, 2, {0, 0, 0.25, 0}));
}

// Logits (0, ln 2, ln 3): softmax = (1, 2, 3)/6.
const Eigen::MatrixXd Z = mat(3, 1, {0.0, std::log(2.0), std::log(3.0)});

TEST(SoftmaxCrossEntropy, LabelByHand) {
  Eigen::MatrixXd g;
  // −log(3/6) = ln 2; gradient softmax − onehot(2) = (1/6, 1/3, −1/2).
  EXPECT_DOUBLE_EQ(softmax_cross_entropy(Z, std::vector<int>{2}, g), std::log(2.0));
  EXPECT_TRUE(g.isApprox(mat(3, 1, {1.0 / 6, 1.0 / 3, -0.5}), 1e-15));
}

TEST(SoftmaxCrossEntropy, DistributionByHand) {
  Eigen::MatrixXd g;
  const Eigen::MatrixXd t = mat(3, 1, {0.5, 0.5, 0.0});
  // −(½ log(1/6) + ½ log(1/3)) = ½ (ln 6 + ln 3); gradient (1/6 − ½, 1/3 − ½, ½).
  EXPECT_NEAR(softmax_cross_entropy(Z, t, g), 0.5 * (std::log(6.0) + std::log(3.0)), 1e-15);
  EXPECT_TRUE(g.isApprox(mat(3, 1, {-1.0 / 3, -1.0 / 6, 0.5}), 1e-15));
  // A one-hot distribution equals the label form.
  Eigen::MatrixXd g2;
  EXPECT_DOUBLE_EQ(softmax_cross_entropy(Z, mat(3, 1, {0, 0, 1}), g),
                   softmax_cross_entropy(Z, std::vector<int>{2}, g2));
  EXPECT_TRUE(g.isApprox(g2, 1e-15));
}

TEST(SoftmaxCrossEntropy, MaskedClassLeavesTheSoftmax) {
  Eigen::MatrixXd g;
  const Eigen::MatrixXd legal = mat(3, 1, {0, 1, 1});
  // Softmax over (ln 2, ln 3) = (2/5, 3/5): −log(3/5); gradient (0, 2/5, −2/5).
  EXPECT_NEAR(softmax_cross_entropy(Z, std::vector<int>{2}, g, {.mask = &legal}), -std::log(0.6),
              1e-15);
  EXPECT_TRUE(g.isApprox(mat(3, 1, {0.0, 0.4, -0.4}), 1e-15));
  EXPECT_THROW(softmax_cross_entropy(Z, std::vector<int>{0}, g, {.mask = &legal}), InvalidOption);
}

TEST(SoftmaxCrossEntropy, WeightsAverageOverTheBatch) {
  Eigen::MatrixXd g;
  Eigen::MatrixXd z2(3, 2);
  z2 << Z, Z;
  const Eigen::VectorXd w = Eigen::Vector2d(2.0, -1.0);
  // (1/2)(2 ln 2 − 1·ln 6), label 2 then label 0 (p = 1/6).
  EXPECT_NEAR(softmax_cross_entropy(z2, std::vector<int>{2, 0}, g, {.sample_weights = &w}),
              0.5 * (2.0 * std::log(2.0) - std::log(6.0)), 1e-15);
  EXPECT_TRUE(g.col(0).isApprox(Eigen::Vector3d(1.0 / 6, 1.0 / 3, -0.5), 1e-15));  // 2/2 ·
  EXPECT_TRUE(g.col(1).isApprox(-0.5 * Eigen::Vector3d(1.0 / 6 - 1, 1.0 / 3, 0.5), 1e-15));
}

TEST(SoftmaxCrossEntropy, LargeLogitsAreStable) {
  Eigen::MatrixXd g;
  const Eigen::MatrixXd big = mat(2, 1, {1000.0, 1000.0});
  EXPECT_DOUBLE_EQ(softmax_cross_entropy(big, std::vector<int>{0}, g), std::log(2.0));
  EXPECT_TRUE(g.isApprox(mat(2, 1, {-0.5, 0.5}), 1e-15));
  const Eigen::MatrixXd far = mat(2, 1, {-1000.0, 1000.0});
  EXPECT_DOUBLE_EQ(softmax_cross_entropy(far, std::vector<int>{1}, g), 0.0);
  EXPECT_DOUBLE_EQ(softmax_cross_entropy(far, std::vector<int>{0}, g), 2000.0);
}

TEST(LogSoftmax, ByHandAndBackward) {
  Eigen::MatrixXd y, dz;
  log_softmax(Z, y);
  EXPECT_TRUE(y.isApprox(mat(3, 1, {std::log(1.0 / 6), std::log(1.0 / 3), std::log(0.5)}), 1e-15));
  // G = (1, 0, 0): dz = G − softmax·ΣG = (1 − 1/6, −1/3, −1/2).
  log_softmax_backward(y, mat(3, 1, {1, 0, 0}), dz);
  EXPECT_TRUE(dz.isApprox(mat(3, 1, {5.0 / 6, -1.0 / 3, -0.5}), 1e-15));
  // Masked: class 0 removed, y = (−∞, log 2/5, log 3/5), its gradient 0.
  const Eigen::MatrixXd legal = mat(3, 1, {0, 1, 1});
  log_softmax(Z, y, &legal);
  EXPECT_EQ(y(0, 0), -std::numeric_limits<double>::infinity());
  EXPECT_NEAR(y(1, 0), std::log(0.4), 1e-15);
  EXPECT_NEAR(y(2, 0), std::log(0.6), 1e-15);
  log_softmax_backward(y, mat(3, 1, {5, 1, 0}), dz, &legal);
  EXPECT_TRUE(dz.isApprox(mat(3, 1, {0.0, 1.0 - 0.4, -0.6}), 1e-15));
  const Eigen::MatrixXd none = Eigen::MatrixXd::Zero(3, 1);
  EXPECT_THROW(log_softmax(Z, y, &none), InvalidOption);
}

TEST(Losses, ShapeAndOptionErrors) {
  Eigen::MatrixXd g;
  EXPECT_THROW(mse_loss(P, Eigen::MatrixXd::Zero(2, 3), g), InvalidOption);
  EXPECT_THROW(huber_loss(P, T, g, 0.0), InvalidOption);
  EXPECT_THROW(huber_loss(P, T, g, -1.0), InvalidOption);
  const Eigen::VectorXd w3 = Eigen::Vector3d::Ones();
  EXPECT_THROW(mse_loss(P, T, g, {.sample_weights = &w3}), InvalidOption);
  const Eigen::MatrixXd m3 = Eigen::MatrixXd::Ones(3, 2);
  EXPECT_THROW(huber_loss(P, T, g, 1.0, {.mask = &m3}), InvalidOption);
  EXPECT_THROW(softmax_cross_entropy(Z, std::vector<int>{3}, g), InvalidOption);
  EXPECT_THROW(softmax_cross_entropy(Z, std::vector<int>{-1}, g), InvalidOption);
  EXPECT_THROW(softmax_cross_entropy(Z, std::vector<int>{0, 1}, g), InvalidOption);
  try {
    huber_loss(P, T, g, -2.0);
  } catch (const InvalidOption& e) {
    EXPECT_STREQ(e.what(), "huber_loss: delta = -2; allowed (0, ∞)");
  }
}

}  // namespace
}  // namespace rl::deep
