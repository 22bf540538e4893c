// Optimizers: two steps of SGD-momentum, RMSProp (plain and centered) and Adam against numbers
// worked out from the formulas in the header; a learning rate changed between steps, reset, the
// Mlp overload, clipping, option checks.
//
// Every case starts from θ₀ = (1, −2) and applies the fixed gradients g₁ = (0.5, −1), then
// g₂ = (0.1, 0.2).
#include "deep/optimizers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

// Dynamic-size vectors: a fixed-size Vector2d copied into a VectorXd makes GCC 12 at -O3
// -march=native warn (falsely) about out-of-bounds AVX-512 loads.
Eigen::VectorXd vec2(double a, double b) {
  Eigen::VectorXd v(2);
  v << a, b;
  return v;
}
const Eigen::VectorXd theta0 = vec2(1.0, -2.0);
const Eigen::VectorXd g1 = vec2(0.5, -1.0);
const Eigen::VectorXd g2 = vec2(0.1, 0.2);

TEST(Sgd, MomentumTwoStepsByHand) {
  Sgd sgd(2, {.learning_rate = 0.1, .momentum = 0.9});
  Eigen::VectorXd theta = theta0;
  // v₁ = g₁ = (0.5, −1); θ₁ = θ₀ − 0.1 v₁ = (0.95, −1.9)
  sgd.step(theta, g1);
  EXPECT_NEAR(theta[0], 0.95, 1e-15);
  EXPECT_NEAR(theta[1], -1.9, 1e-15);
  // v₂ = 0.9 (0.5, −1) + (0.1, 0.2) = (0.55, −0.7); θ₂ = θ₁ − 0.1 v₂ = (0.895, −1.83)
  sgd.step(theta, g2);
  EXPECT_NEAR(sgd.velocity()[0], 0.55, 1e-15);
  EXPECT_NEAR(sgd.velocity()[1], -0.7, 1e-15);
  EXPECT_NEAR(theta[0], 0.895, 1e-15);
  EXPECT_NEAR(theta[1], -1.83, 1e-15);
  EXPECT_EQ(sgd.steps_done(), 2);
}

TEST(Sgd, ZeroMomentumIsPlainGradientDescent) {
  Sgd sgd(2, {.learning_rate = 0.5, .momentum = 0.0});
  Eigen::VectorXd theta = theta0;
  sgd.step(theta, g1);
  sgd.step(theta, g2);
  // θ₀ − 0.5 (g₁ + g₂) = (1 − 0.3, −2 + 0.4)
  EXPECT_NEAR(theta[0], 0.7, 1e-15);
  EXPECT_NEAR(theta[1], -1.6, 1e-15);
}

TEST(RmsProp, PlainTwoStepsByHand) {
  RmsProp rms(2, {.learning_rate = 0.01, .decay = 0.9, .epsilon = 1e-8});
  Eigen::VectorXd theta = theta0;
  // s₁ = 0.1 g₁² = (0.025, 0.1): the first step is lr·sign(g)/√0.1 = 0.0316227766 per entry,
  // θ₁ = (0.968377225398316, −1.9683772243983162) (ε shifts the 10th digit).
  rms.step(theta, g1);
  EXPECT_NEAR(theta[0], 0.968377225398316, 1e-15);
  EXPECT_NEAR(theta[1], -1.9683772243983162, 1e-15);
  // s₂ = 0.9 s₁ + 0.1 g₂² = (0.0235, 0.094);
  // θ₂ = θ₁ − 0.01 (0.1/√0.0235, 0.2/√0.094) = (0.9618539450933136, −1.9749005049160846)
  rms.step(theta, g2);
  EXPECT_NEAR(rms.mean_square()[0], 0.0235, 1e-16);
  EXPECT_NEAR(rms.mean_square()[1], 0.094, 1e-16);
  EXPECT_NEAR(theta[0], 0.9618539450933136, 1e-15);
  EXPECT_NEAR(theta[1], -1.9749005049160846, 1e-15);
}

TEST(RmsProp, CenteredDqnVariantTwoStepsByHand) {
  // The DQN paper's ρ = 0.95 and ε = 0.01 (inside the root), with lr 0.01 to make steps visible.
  RmsProp rms(2, {.learning_rate = 0.01, .decay = 0.95, .epsilon = 0.01, .centered = true});
  Eigen::VectorXd theta = theta0;
  // s₁ = 0.05 g₁² = (0.0125, 0.05), m₁ = 0.05 g₁ = (0.025, −0.05);
  // θ₁ = θ₀ − 0.01 g₁ / √(s₁ − m₁² + 0.01) = (1 − 0.005/√0.021875, −2 + 0.01/√0.0575)
  //    = (0.9661938298108593, −1.958297117188585)
  rms.step(theta, g1);
  EXPECT_NEAR(theta[0], 1.0 - 0.005 / std::sqrt(0.021875), 1e-15);
  EXPECT_NEAR(theta[0], 0.9661938298108593, 1e-15);
  EXPECT_NEAR(theta[1], -1.958297117188585, 1e-15);
  // s₂ = 0.95 s₁ + 0.05 g₂² = (0.012375, 0.0495), m₂ = 0.95 m₁ + 0.05 g₂ = (0.02875, −0.0375);
  // θ₂ = θ₁ − 0.01 g₂ / √(s₂ − m₂² + 0.01) = (0.9593815558087911, −1.966594961649671)
  rms.step(theta, g2);
  EXPECT_NEAR(rms.mean()[0], 0.02875, 1e-16);
  EXPECT_NEAR(rms.mean()[1], -0.0375, 1e-16);
  EXPECT_NEAR(theta[0], 0.9593815558087911, 1e-15);
  EXPECT_NEAR(theta[1], -1.966594961649671, 1e-15);
}

TEST(Adam, TwoStepsByHand) {
  Adam adam(2, {.learning_rate = 0.1, .beta1 = 0.9, .beta2 = 0.999, .epsilon = 1e-8});
  Eigen::VectorXd theta = theta0;
  // m₁ = 0.1 g₁, v₁ = 0.001 g₁²; m̂₁ = g₁, v̂₁ = g₁²: the first step is lr·g/(|g| + ε),
  // θ₁ = (1 − 0.1·0.5/(0.5 + 1e-8), −2 + 0.1·1/(1 + 1e-8)) = (0.900000002, −1.900000001).
  adam.step(theta, g1);
  EXPECT_NEAR(theta[0], 0.900000002, 1e-15);
  EXPECT_NEAR(theta[1], -1.900000001, 1e-15);
  // m₂ = 0.9 m₁ + 0.1 g₂ = (0.055, −0.07), v₂ = 0.999 v₁ + 0.001 g₂² = (0.00025975, 0.001039);
  // m̂₂ = m₂/0.19, v̂₂ = v₂/0.001999;
  // θ₂ = θ₁ − 0.1 m̂₂/(√v̂₂ + ε) = (0.8196959063846518, −1.8488973939904947).
  adam.step(theta, g2);
  EXPECT_NEAR(adam.first_moment()[0], 0.055, 1e-16);
  EXPECT_NEAR(adam.first_moment()[1], -0.07, 1e-16);
  EXPECT_NEAR(adam.second_moment()[0], 0.00025975, 1e-17);
  EXPECT_NEAR(adam.second_moment()[1], 0.001039, 1e-17);
  EXPECT_NEAR(theta[0], 0.8196959063846518, 1e-15);
  EXPECT_NEAR(theta[1], -1.8488973939904947, 1e-15);
  EXPECT_EQ(adam.steps_done(), 2);
}

TEST(Optimizers, SetLearningRateChangesTheNextStepOnly) {
  // Each optimizer takes its first step at one rate, then the second at another; the state
  // (moments, step count) carries over, so only the step size of the second step changes.
  // SGD, lr 0.1 then 0.05: θ₁ = (0.95, −1.9) as above, v₂ = (0.55, −0.7),
  // θ₂ = θ₁ − 0.05 v₂ = (0.9225, −1.865).
  Sgd sgd(2, {.learning_rate = 0.1, .momentum = 0.9});
  Eigen::VectorXd theta = theta0;
  sgd.step(theta, g1);
  sgd.set_learning_rate(0.05);
  EXPECT_EQ(sgd.learning_rate(), 0.05);
  sgd.step(theta, g2);
  EXPECT_NEAR(theta[0], 0.9225, 1e-15);
  EXPECT_NEAR(theta[1], -1.865, 1e-15);
  // RMSProp (ρ 0.9), lr 0.01 then 0.02: s₂ = (0.0235, 0.094) as above,
  // θ₂ = θ₁ − 0.02 (0.1/√0.0235, 0.2/√0.094) = (0.955330664788311, −1.9814237854338532).
  RmsProp rms(2, {.learning_rate = 0.01, .decay = 0.9, .epsilon = 1e-8});
  theta = theta0;
  rms.step(theta, g1);
  rms.set_learning_rate(0.02);
  rms.step(theta, g2);
  EXPECT_NEAR(theta[0], 0.955330664788311, 1e-15);
  EXPECT_NEAR(theta[1], -1.9814237854338532, 1e-15);
  // Adam, lr 0.1 then 0.05: m̂₂, v̂₂ as in TwoStepsByHand, θ₂ = θ₁ − 0.05 m̂₂/(√v̂₂ + ε)
  // = (0.8598479541923258, −1.8744486974952472), half the second step of lr 0.1.
  Adam adam(2, {.learning_rate = 0.1, .beta1 = 0.9, .beta2 = 0.999, .epsilon = 1e-8});
  theta = theta0;
  adam.step(theta, g1);
  adam.set_learning_rate(0.05);
  EXPECT_EQ(adam.learning_rate(), 0.05);
  EXPECT_EQ(adam.options().learning_rate, 0.05);
  adam.step(theta, g2);
  EXPECT_NEAR(adam.first_moment()[0], 0.055, 1e-16);
  EXPECT_NEAR(theta[0], 0.8598479541923258, 1e-15);
  EXPECT_NEAR(theta[1], -1.8744486974952472, 1e-15);
  EXPECT_EQ(adam.steps_done(), 2);
  // At 0 a step leaves the parameters where they are, and the moments still move.
  Optimizer& optimizer = adam;  // through the base class
  optimizer.set_learning_rate(0.0);
  const Eigen::VectorXd before = theta;
  optimizer.step(theta, g1);
  EXPECT_EQ(theta, before);
  EXPECT_NEAR(adam.first_moment()[0], 0.9 * 0.055 + 0.1 * 0.5, 1e-16);
  EXPECT_THROW(adam.set_learning_rate(-1e-3), InvalidOption);
  EXPECT_THROW(sgd.set_learning_rate(std::nan("")), InvalidOption);
  EXPECT_THROW(rms.set_learning_rate(INFINITY), InvalidOption);
  EXPECT_EQ(adam.learning_rate(), 0.0);  // unchanged by the rejected values
}

TEST(Optimizers, ResetStartsOver) {
  Adam adam(2, {.learning_rate = 0.1});
  Eigen::VectorXd theta = theta0;
  adam.step(theta, g2);
  adam.reset();
  EXPECT_EQ(adam.steps_done(), 0);
  theta = theta0;
  adam.step(theta, g1);
  EXPECT_NEAR(theta[0], 0.900000002, 1e-15);  // as the first step above
  RmsProp rms(2);
  rms.step(theta, g1);
  rms.reset();
  EXPECT_TRUE(rms.mean_square().isZero(0.0));
  Sgd sgd(2);
  sgd.step(theta, g1);
  sgd.reset();
  EXPECT_TRUE(sgd.velocity().isZero(0.0));
}

TEST(Optimizers, StepOnAnMlpUpdatesItsParameters) {
  Rng rng = make_rng(1);
  Mlp net({.layer_sizes = {2, 3, 1}}, rng);
  net.gradients().setConstant(1.0);
  const Eigen::VectorXd before = net.parameters();
  Sgd sgd(net.num_parameters(), {.learning_rate = 0.25, .momentum = 0.0});
  Optimizer& optimizer = sgd;  // through the base class
  optimizer.step(net);
  EXPECT_TRUE(net.parameters().isApprox((before.array() - 0.25).matrix(), 1e-15));
  Adam wrong(net.num_parameters() + 1);
  EXPECT_THROW(wrong.step(net), InvalidOption);
}

TEST(ClipGradientNorm, ScalesOnlyAboveTheLimit) {
  Eigen::VectorXd g(2);
  g << 3.0, 4.0;
  EXPECT_DOUBLE_EQ(clip_gradient_norm(g, 10.0), 5.0);
  EXPECT_EQ(g, vec2(3.0, 4.0));
  EXPECT_DOUBLE_EQ(clip_gradient_norm(g, 1.0), 5.0);
  EXPECT_NEAR(g[0], 0.6, 1e-15);
  EXPECT_NEAR(g[1], 0.8, 1e-15);
  EXPECT_NEAR(g.norm(), 1.0, 1e-15);
  EXPECT_THROW(clip_gradient_norm(g, 0.0), InvalidOption);
  EXPECT_THROW(clip_gradient_norm(g, -1.0), InvalidOption);
}

TEST(Optimizers, InvalidOptionsThrowNamingTheOption) {
  auto message = [](auto make) {
    try {
      make();
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  using ::testing::HasSubstr;
  EXPECT_THAT(message([] { Sgd(2, {.learning_rate = -0.1}); }),
              HasSubstr("SgdOptions.learning_rate = -0.1: allowed: a finite number > 0"));
  EXPECT_THAT(message([] { Sgd(2, {.momentum = 1.0}); }),
              HasSubstr("SgdOptions.momentum = 1: allowed: [0, 1)"));
  EXPECT_THAT(message([] { RmsProp(2, {.learning_rate = 0.0}); }),
              HasSubstr("RmsPropOptions.learning_rate"));
  EXPECT_THAT(message([] { RmsProp(2, {.decay = 1.0}); }), HasSubstr("RmsPropOptions.decay"));
  EXPECT_THAT(message([] { RmsProp(2, {.epsilon = 0.0}); }), HasSubstr("RmsPropOptions.epsilon"));
  EXPECT_THAT(message([] { Adam(2, {.learning_rate = -1e-3}); }),
              HasSubstr("AdamOptions.learning_rate"));
  EXPECT_THAT(message([] { Adam(2, {.beta1 = 1.0}); }),
              HasSubstr("AdamOptions.beta1 = 1: allowed: [0, 1)"));
  EXPECT_THAT(message([] { Adam(2, {.beta2 = -0.1}); }), HasSubstr("AdamOptions.beta2 = -0.1"));
  EXPECT_THAT(message([] { Adam(2, {.epsilon = -1.0}); }), HasSubstr("AdamOptions.epsilon"));
  EXPECT_THAT(message([] { Adam(0); }), HasSubstr("num_parameters = 0"));
  EXPECT_THAT(message([] { Adam(2, {.learning_rate = std::nan("")}); }),
              HasSubstr("AdamOptions.learning_rate = nan"));
}

}  // namespace
}  // namespace rl::deep
