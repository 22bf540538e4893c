// The dynamics ensemble against numbers from outside it: the normalisation statistics of a small
// dataset by hand; a linear network set by hand to s′ = A s + B u predicts exactly and has zero
// k-step error; trained members fit known linear dynamics to a small error on held-out data; the
// planning model runs member k on its own block of columns; bad options name the option.
#include "deep/dynamics_ensemble.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/model_based_rl.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

// s′ = A s + B u with a stable rotation-like A.
const Eigen::Matrix2d kA = (Eigen::Matrix2d() << 0.98, 0.1, -0.2, 0.95).finished();
const Eigen::Vector2d kB(0.0, 0.3);

TransitionDataset linear_data(int count, Rng& rng) {
  TransitionDataset data(2, 1);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d s(-2.0 + 4.0 * uniform01(rng), -2.0 + 4.0 * uniform01(rng));
    const double u = -1.0 + 2.0 * uniform01(rng);
    const Eigen::Vector2d s2 = kA * s + kB * u;
    data.add({s.data(), 2}, {&u, 1}, {s2.data(), 2});
  }
  return data;
}

TEST(DynamicsEnsemble, NormalizationStatisticsByHand) {
  TransitionDataset data(2, 1);
  // (s, a, s′): s = (1, 10), (3, 10), (5, 10), (7, 10); a = 0, 1, 0, 1; s′ − s = (1, 2), (1, 0),
  // (3, 2), (3, 0).
  const double s[4][2] = {{1, 10}, {3, 10}, {5, 10}, {7, 10}};
  const double a[4] = {0, 1, 0, 1};
  const double ds[4][2] = {{1, 2}, {1, 0}, {3, 2}, {3, 0}};
  for (int i = 0; i < 4; ++i) {
    const double s2[2] = {s[i][0] + ds[i][0], s[i][1] + ds[i][1]};
    data.add(s[i], {&a[i], 1}, s2);
  }
  const Normalization norm = compute_normalization(data);
  // Means: s₁ (1+3+5+7)/4 = 4, s₂ 10, a 0.5. Population std of s₁: sqrt((9+1+1+9)/4) = sqrt 5;
  // s₂ is constant (std 0, so 1 is used); a: 0.5.
  EXPECT_DOUBLE_EQ(norm.input_mean(0), 4.0);
  EXPECT_DOUBLE_EQ(norm.input_mean(1), 10.0);
  EXPECT_DOUBLE_EQ(norm.input_mean(2), 0.5);
  EXPECT_DOUBLE_EQ(norm.input_std(0), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(norm.input_std(1), 1.0);
  EXPECT_DOUBLE_EQ(norm.input_std(2), 0.5);
  // Δ: means (2, 1), population stds (1, 1).
  EXPECT_DOUBLE_EQ(norm.delta_mean(0), 2.0);
  EXPECT_DOUBLE_EQ(norm.delta_mean(1), 1.0);
  EXPECT_DOUBLE_EQ(norm.delta_std(0), 1.0);
  EXPECT_DOUBLE_EQ(norm.delta_std(1), 1.0);
  EXPECT_THROW(compute_normalization(TransitionDataset(2, 1)), InvalidOption);
}

// A member with identity activations and one hidden layer of n + d units, W₁ = I and
// W₂ = [A − I, B], under the identity normalisation: Δ = (A − I) s + B u exactly.
void set_exact_linear(DynamicsEnsemble& ensemble, int member) {
  Mlp& net = ensemble.member(member);
  net.weights(0) = Eigen::Matrix3d::Identity();
  net.biases(0).setZero();
  net.weights(1).leftCols(2) = kA - Eigen::Matrix2d::Identity();
  net.weights(1).col(2) = kB;
  net.biases(1).setZero();
}

TEST(DynamicsEnsemble, AnExactLinearMemberHasNoOpenLoopError) {
  Rng rng = make_rng(1);
  DynamicsEnsemble ensemble(2, 1, {.members = 2, .hidden = {3}, .activation = Activation::identity},
                            rng);
  set_exact_linear(ensemble, 0);
  set_exact_linear(ensemble, 1);
  // A real trajectory of 30 steps.
  Eigen::MatrixXd obs(2, 31), act(1, 30);
  obs.col(0) << 1.0, -0.5;
  for (int t = 0; t < 30; ++t) {
    act(0, t) = std::sin(0.3 * t);
    obs.col(t + 1) = kA * obs.col(t) + kB * act(0, t);
  }
  const std::vector<double> exact = open_loop_rmse(ensemble, obs, act, 10);
  ASSERT_EQ(exact.size(), 10u);
  for (double e : exact) EXPECT_LT(e, 1e-12);
  // Member 1 off by +0.1 in its Δ₁ bias: after k steps its prediction of s₁ differs by
  // 0.1·Σ_{i<k} (A^i)₁₁-ish terms; check k = 1 by hand: the mean of the members is off by 0.05
  // in s₁ and 0 in s₂, so the RMS over both components is sqrt(0.05²/2).
  ensemble.member(1).biases(1)(0) = 0.1;
  const std::vector<double> off = open_loop_rmse(ensemble, obs, act, 10);
  EXPECT_NEAR(off[0], std::sqrt(0.05 * 0.05 / 2.0), 1e-12);
  for (std::size_t k = 1; k < off.size(); ++k) EXPECT_GT(off[k], off[k - 1]);  // errors compound
  EXPECT_THROW(open_loop_rmse(ensemble, obs, act, 31), InvalidOption);
}

// Trains on 500 transitions of s′ = A s + B u and returns each member's RMS error of s′ on 200
// held-out ones, as a fraction of the spread (RMS about the mean) of s′ − s itself.
std::vector<double> held_out_error(const DynamicsEnsembleOptions& options, int steps) {
  Rng rng = make_rng(2);
  const TransitionDataset data = linear_data(500, rng);
  DynamicsEnsemble ensemble(2, 1, options, rng);
  const EnsembleTraining fit = ensemble.train(data, steps, rng);
  EXPECT_EQ(fit.last_losses.size(), 2u);
  // The training recomputed the statistics from the data.
  const Normalization expected = compute_normalization(data);
  EXPECT_EQ(ensemble.normalization().input_mean, expected.input_mean);
  EXPECT_EQ(ensemble.normalization().delta_std, expected.delta_std);
  const TransitionDataset test = linear_data(200, rng);
  const Eigen::MatrixXd delta = test.next_states() - test.states();
  const double spread = std::sqrt((delta.colwise() - delta.rowwise().mean()).squaredNorm() / 400.0);
  std::vector<double> errors;
  Eigen::MatrixXd prediction(2, 200);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(fit.last_losses[static_cast<std::size_t>(k)],
              0.1 * fit.first_losses[static_cast<std::size_t>(k)]);
    ensemble.predict(k, test.states(), test.actions(), prediction);
    errors.push_back(std::sqrt((prediction - test.next_states()).squaredNorm() / 400.0) / spread);
  }
  return errors;
}

TEST(DynamicsEnsemble, ALinearNetworkFitsLinearDynamicsExactly) {
  // Identity activations: the members are linear maps, so Adam's least squares can reach the
  // dynamics themselves (measured: 5e-16 of the spread after 1500 steps).
  for (double e : held_out_error(
           {.members = 2, .hidden = {8}, .activation = Activation::identity, .learning_rate = 3e-3},
           1500))
    EXPECT_LT(e, 1e-8);
}

TEST(DynamicsEnsemble, ATanhNetworkFitsLinearDynamicsClosely) {
  // 16 tanh units only approximate a linear map on [−2, 2]²×[−1, 1] (measured: 3.2 % and 4.1 % of
  // the spread after 1500 steps); 8 % is twice the worse member.
  for (double e : held_out_error(
           {.members = 2, .hidden = {16}, .activation = Activation::tanh, .learning_rate = 3e-3},
           1500))
    EXPECT_LT(e, 0.08);
}

TEST(EnsembleModel, RunsMemberKOnItsBlockOfColumnsAndAddsTheReward) {
  Rng rng = make_rng(3);
  DynamicsEnsemble ensemble(3, 1, {.members = 3, .hidden = {8}}, rng);
  EnsembleModel model(ensemble, pendulum_observation_reward());
  EXPECT_EQ(model.particles(), 3);
  const int p = 4;
  Eigen::MatrixXd s = Eigen::MatrixXd::Random(3, 3 * p), a = Eigen::MatrixXd::Random(1, 3 * p);
  Eigen::MatrixXd next(3, 3 * p), one(3, p);
  Eigen::VectorXd r(3 * p), r_expected(3 * p);
  model.step(s, a, next, r);
  for (int k = 0; k < 3; ++k) {
    ensemble.predict(k, s.middleCols(k * p, p), a.middleCols(k * p, p), one);
    EXPECT_EQ(next.middleCols(k * p, p), one) << "member " << k;
  }
  pendulum_observation_reward()(s, a, next, r_expected);
  EXPECT_EQ(r, r_expected);
}

TEST(DynamicsEnsemble, BadOptionsNameTheOption) {
  Rng rng = make_rng(4);
  try {
    DynamicsEnsemble(2, 1, {.members = 0}, rng);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("DynamicsEnsembleOptions.members = 0: allowed: a whole number >= 1"));
  }
  EXPECT_THROW(DynamicsEnsemble(2, 1, {.learning_rate = 0.0}, rng), InvalidOption);
  EXPECT_THROW(DynamicsEnsemble(2, 1, {.hidden = {0}}, rng), InvalidOption);
  EXPECT_THROW(DynamicsEnsemble(2, 1, {.batch_size = 0}, rng), InvalidOption);
  DynamicsEnsemble ok(2, 1, {}, rng);
  EXPECT_THROW(ok.train(TransitionDataset(2, 1), 1, rng), InvalidOption);  // empty
  TransitionDataset data(2, 1);
  const double x[2] = {0, 0}, u = 0;
  EXPECT_THROW(data.add(x, {&u, 1}, {&u, 1}), InvalidOption);
}

}  // namespace
}  // namespace rl::deep
