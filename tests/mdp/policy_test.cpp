// TabularPolicy, P^π and r^π against hand-computed matrices and a hand-solved chain.
#include "mdp/policy.hpp"

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/SparseLU>

#include "core/rng.hpp"

namespace rl::mdp {
namespace {

void expect_invalid_model(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "expected rl::InvalidModel(\"" << message << "\"), nothing was thrown";
  } catch (const InvalidModel& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

// A 3-state chain with a terminal state 3; actions 0 = left, 1 = right.
//   s0: left  → s0, r = -1;   right → s1, r = 0
//   s1: right → {0.5: s2 r=2, 0.3: s2 r=0, 0.2: s1 r=0}      (r(s1,right) = 1)
//   s2: right → s3 (terminal), r = +1
// Legal actions: s0 {left, right}, s1 {right}, s2 {right}.
FiniteMdp chain() {
  MdpBuilder b(4, 2);
  b.set_action_name(0, "left").set_action_name(1, "right");
  b.add_transition(0, 0, 1.0, 0, -1.0);
  b.add_transition(0, 1, 1.0, 1, 0.0);
  b.add_transition(1, 1, 0.5, 2, 2.0);
  b.add_transition(1, 1, 0.3, 2, 0.0);
  b.add_transition(1, 1, 0.2, 1, 0.0);
  b.add_transition(2, 1, 1.0, 3, 1.0);
  b.set_terminal(3).set_start(0);
  return b.build();
}

// π(left|s0) = π(right|s0) = 1/2; right elsewhere.
TabularPolicy chain_policy(const FiniteMdp& mdp) {
  return TabularPolicy::uniform(mdp);
}

TEST(TabularPolicy, UniformOverLegalActions) {
  const FiniteMdp mdp = chain();
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  Eigen::MatrixXd expected(4, 2);
  expected << 0.5, 0.5,  //
      0, 1,              //
      0, 1,              //
      0, 0;              // terminal row: unused, zero
  EXPECT_EQ(pi.matrix(), expected);
  EXPECT_NO_THROW(pi.validate(mdp));
}

TEST(TabularPolicy, Deterministic) {
  const FiniteMdp mdp = chain();
  const TabularPolicy pi =
      TabularPolicy::deterministic(mdp, {0, 1, 1, 99});  // 99: terminal, ignored
  EXPECT_DOUBLE_EQ(pi.prob(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(pi.prob(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(pi.prob(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(pi.matrix().row(3).sum(), 0.0);
  expect_invalid_model(
      [&] {
        TabularPolicy::deterministic(mdp, {0, 0, 1, 0});
      },
      "deterministic policy: action 0 is not legal in state 1 (s1)");
  expect_invalid_model(
      [&] {
        TabularPolicy::deterministic(mdp, {0, 1});
      },
      "deterministic policy: 2 actions given, expected 4 (one per state)");
}

TEST(TabularPolicy, InvalidPoliciesAreRejected) {
  const FiniteMdp mdp = chain();
  expect_invalid_model([&] { TabularPolicy(3, 2).validate(mdp); },
                       "policy: has 3 states x 2 actions, the model has 4 states x 2 actions");

  TabularPolicy negative = TabularPolicy::uniform(mdp);
  negative.set(0, 0, -0.5);
  negative.set(0, 1, 1.5);
  expect_invalid_model([&] { negative.validate(mdp); },
                       "policy: state 0 (s0), action 0 (left): probability -0.5 is negative");

  TabularPolicy nan = TabularPolicy::uniform(mdp);
  nan.set(2, 1, std::numeric_limits<double>::quiet_NaN());
  expect_invalid_model([&] { nan.validate(mdp); },
                       "policy: state 2 (s2), action 1 (right): probability nan is not finite");

  TabularPolicy sum = TabularPolicy::uniform(mdp);
  sum.set(0, 1, 0.4);
  expect_invalid_model([&] { sum.validate(mdp); },
                       "policy: state 0 (s0): probabilities sum to 0.9, expected 1 (within 1e-9)");

  TabularPolicy illegal = TabularPolicy::uniform(mdp);
  illegal.set(1, 0, 0.5);
  illegal.set(1, 1, 0.5);
  expect_invalid_model(
      [&] { illegal.validate(mdp); },
      "policy: state 1 (s1), action 0 (left) is not legal but has probability 0.5");

  TabularPolicy empty(4, 2);  // all zero: non-terminal rows sum to 0
  expect_invalid_model([&] { empty.validate(mdp); },
                       "policy: state 0 (s0): probabilities sum to 0, expected 1 (within 1e-9)");
  // transition_matrix and expected_rewards validate too.
  expect_invalid_model([&] { transition_matrix(mdp, empty); },
                       "policy: state 0 (s0): probabilities sum to 0, expected 1 (within 1e-9)");
  expect_invalid_model([&] { expected_rewards(mdp, empty); },
                       "policy: state 0 (s0): probabilities sum to 0, expected 1 (within 1e-9)");
}

TEST(TabularPolicy, SampleFollowsTheRow) {
  const FiniteMdp mdp = chain();
  TabularPolicy pi(4, 2);
  pi.set(0, 0, 0.25);
  pi.set(0, 1, 0.75);
  pi.set(1, 1, 1.0);
  pi.set(2, 1, 1.0);
  Rng rng = make_rng(11);
  constexpr int kDraws = 100000;
  int left = 0;
  for (int i = 0; i < kDraws; ++i) left += pi.sample(0, rng) == 0 ? 1 : 0;
  // Binomial: standard error sqrt(p(1-p)/N) = sqrt(0.25·0.75/1e5) ≈ 0.00137; allow 4 of them.
  EXPECT_NEAR(static_cast<double>(left) / kDraws, 0.25, 4 * std::sqrt(0.25 * 0.75 / kDraws));
  for (int i = 0; i < 100; ++i) EXPECT_EQ(pi.sample(1, rng), 1);
  expect_invalid_model([&] { pi.sample(3, rng); },
                       "policy sample: state 3 has no action with positive probability");
  expect_invalid_model([&] { pi.sample(4, rng); }, "policy sample: state 4 is out of range [0, 4)");
}

TEST(PolicyInduced, TransitionMatrixHandComputed) {
  const FiniteMdp mdp = chain();
  const SparseMatrix p = transition_matrix(mdp, chain_policy(mdp));
  Eigen::MatrixXd expected(4, 4);
  expected << 0.5, 0.5, 0, 0,  // s0: ½ left (stay), ½ right (to s1)
      0, 0.2, 0.8, 0,          // s1: the two outcomes into s2 add up: 0.5 + 0.3
      0, 0, 0, 0,              // s2: its only successor is terminal, omitted
      0, 0, 0, 0;              // terminal
  EXPECT_TRUE(Eigen::MatrixXd(p).isApprox(expected, 1e-15)) << Eigen::MatrixXd(p);
  EXPECT_EQ(p.nonZeros(), 4);
}

TEST(PolicyInduced, ExpectedRewardsHandComputed) {
  const FiniteMdp mdp = chain();
  const Eigen::VectorXd r = expected_rewards(mdp, chain_policy(mdp));
  // r^π(s0) = ½(−1) + ½(0); r^π(s1) = 0.5·2 + 0.3·0 + 0.2·0; r^π(s2) = 1; terminal 0.
  EXPECT_TRUE(r.isApprox((Eigen::VectorXd(4) << -0.5, 1.0, 1.0, 0.0).finished(), 1e-15)) << r;
}

// v_π = (I − γ P^π)^{-1} r^π (S&B eq. 4.4 in matrix form), solved with SparseLU.
Eigen::VectorXd solve_v(const FiniteMdp& mdp, const TabularPolicy& pi, double gamma) {
  SparseMatrix i(mdp.num_states(), mdp.num_states());
  i.setIdentity();
  const Eigen::SparseMatrix<double> a = i - gamma * transition_matrix(mdp, pi);
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  EXPECT_EQ(lu.info(), Eigen::Success);
  return lu.solve(expected_rewards(mdp, pi));
}

TEST(PolicyInduced, ValueOfTheChainSolvedByHand) {
  const FiniteMdp mdp = chain();
  const TabularPolicy pi = chain_policy(mdp);
  // γ = 0.9:  v2 = 1
  //           v1 = 1 + 0.9(0.8 v2 + 0.2 v1)        ⇒ v1 = 1.72 / 0.82 = 86/41
  //           v0 = ½(−1 + 0.9 v0) + ½(0.9 v1)       ⇒ v0 = (−0.5 + 0.45·86/41) / 0.55 = 364/451
  const Eigen::VectorXd v = solve_v(mdp, pi, 0.9);
  EXPECT_NEAR(v[0], 364.0 / 451.0, 1e-12);
  EXPECT_NEAR(v[1], 86.0 / 41.0, 1e-12);
  EXPECT_NEAR(v[2], 1.0, 1e-12);
  EXPECT_NEAR(v[3], 0.0, 1e-12);
  // γ = 1 (proper termination, terminal transitions omitted from P^π):
  //   v2 = 1, v1 = 1 + 0.8 + 0.2 v1 ⇒ 2.25, v0 = ½(−1 + v0) + ½ v1 ⇒ 1.25.
  const Eigen::VectorXd v1 = solve_v(mdp, pi, 1.0);
  EXPECT_NEAR(v1[0], 1.25, 1e-12);
  EXPECT_NEAR(v1[1], 2.25, 1e-12);
  EXPECT_NEAR(v1[2], 1.0, 1e-12);
}

}  // namespace
}  // namespace rl::mdp
