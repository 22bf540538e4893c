#include "tabular/policy_evaluation.hpp"

#include <string>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {
namespace {

using mdp::TabularPolicy;
using ::testing::HasSubstr;

void expect_values(const Values& v, const std::vector<double>& expected, double tolerance) {
  ASSERT_EQ(v.size(), static_cast<Eigen::Index>(expected.size()));
  for (std::size_t s = 0; s < expected.size(); ++s) {
    EXPECT_NEAR(v[static_cast<Eigen::Index>(s)], expected[s], tolerance) << "state " << s;
  }
}

// --- Exact v_π from the book (PROBLEMS.md), by both methods. ---------------------------------

TEST(ExactPolicyEvaluation, SmallGridworld41MatchesFigure41) {
  const auto mdp = mdp::small_gridworld_4_1();
  // The book's values are whole numbers; the LU solve is good to rounding.
  expect_values(evaluate_policy_exact(mdp, TabularPolicy::uniform(mdp), 1.0),
                testing::kGridworld41RandomValues, 1e-9);
}

TEST(ExactPolicyEvaluation, Gridworld35MatchesFigure32) {
  const auto mdp = mdp::sutton_barto_gridworld_3_5();
  // The book prints 4 decimals, so agreement within half a unit of the last digit.
  expect_values(evaluate_policy_exact(mdp, TabularPolicy::uniform(mdp), 0.9),
                testing::kGridworld35RandomValues, 5e-5 + 1e-12);
}

TEST(IterativePolicyEvaluation, SmallGridworld41BothSweepModes) {
  const auto mdp = mdp::small_gridworld_4_1();
  for (SweepMode mode : {SweepMode::Synchronous, SweepMode::InPlace}) {
    const EvaluationResult r = evaluate_policy(mdp, TabularPolicy::uniform(mdp),
                                               {.gamma = 1.0, .theta = 1e-12, .mode = mode});
    EXPECT_TRUE(r.converged);
    // The error after a sweep with max |Δ| < θ is below θ / (1 − ρ) with ρ the spectral radius
    // of P^π (about 0.97 here), so 1e-12 leaves a wide margin below 1e-8.
    expect_values(r.values, testing::kGridworld41RandomValues, 1e-8);
  }
}

TEST(IterativePolicyEvaluation, Gridworld35BothSweepModes) {
  const auto mdp = mdp::sutton_barto_gridworld_3_5();
  for (SweepMode mode : {SweepMode::Synchronous, SweepMode::InPlace}) {
    const EvaluationResult r = evaluate_policy(mdp, TabularPolicy::uniform(mdp),
                                               {.gamma = 0.9, .theta = 1e-12, .mode = mode});
    EXPECT_TRUE(r.converged);
    expect_values(r.values, testing::kGridworld35RandomValues, 5e-5 + 1e-9);
  }
}

TEST(IterativePolicyEvaluation, FirstSweepsOfFigure41) {
  const auto mdp = mdp::small_gridworld_4_1();
  std::vector<Values> after;
  evaluate_policy(mdp, TabularPolicy::uniform(mdp), {.gamma = 1.0, .max_sweeps = 2},
                  [&](const SweepInfo& info) { after.push_back(info.values); });
  ASSERT_EQ(after.size(), 2u);
  // k = 1: every non-terminal state is −1.
  for (State s = 1; s < 15; ++s) EXPECT_DOUBLE_EQ(after[0][s], -1.0) << s;
  // k = 2: −1.75 next to a terminal ((0,1) (1,0) (2,3) (3,2)), −2 elsewhere (Fig 4.1).
  const std::vector<double> k2 = {0,  -1.75, -2, -2,    -1.75, -2, -2,    -2,
                                  -2, -2,    -2, -1.75, -2,    -2, -1.75, 0};
  expect_values(after[1], k2, 1e-15);
}

TEST(IterativePolicyEvaluation, InPlaceNeedsFewerSweepsThanSynchronous) {
  // S&B §4.1: the in-place version "usually converges faster". On Example 4.1 with θ = 1e-4 it
  // must need strictly fewer sweeps (both counts are deterministic).
  const auto mdp = mdp::small_gridworld_4_1();
  const auto pi = TabularPolicy::uniform(mdp);
  const EvaluationResult sync = evaluate_policy(mdp, pi, {.theta = 1e-4});
  const EvaluationResult in_place =
      evaluate_policy(mdp, pi, {.theta = 1e-4, .mode = SweepMode::InPlace});
  EXPECT_TRUE(sync.converged);
  EXPECT_TRUE(in_place.converged);
  EXPECT_LT(in_place.sweeps, sync.sweeps);
}

TEST(PolicyEvaluation, ExactAndIterativeAgreeWithDenseSolveOnRandomModels) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto mdp = testing::random_test_mdp(30, 3, seed, 2);
    const auto pi = testing::random_policy(mdp, seed + 100);
    const Eigen::VectorXd reference = testing::dense_policy_values(mdp, pi, 0.9);
    EXPECT_LT((evaluate_policy_exact(mdp, pi, 0.9) - reference).lpNorm<Eigen::Infinity>(), 1e-10);
    for (SweepMode mode : {SweepMode::Synchronous, SweepMode::InPlace}) {
      const EvaluationResult r =
          evaluate_policy(mdp, pi, {.gamma = 0.9, .theta = 1e-12, .mode = mode});
      // ‖v − v_π‖ ≤ γθ/(1−γ) = 9e-12 after a sweep with max |Δ| < θ.
      EXPECT_LT((r.values - reference).lpNorm<Eigen::Infinity>(), 1e-10) << seed;
    }
  }
}

TEST(IterativePolicyEvaluation, GivenSweepOrderIsUsedAsIs) {
  // The order passed in gives the sweeps of the order the evaluation would compute itself.
  const auto mdp = mdp::small_gridworld_4_1();
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  const EvaluationOptions options{
      .gamma = 1.0, .mode = SweepMode::InPlace, .order = StateOrder::BackwardFromTerminals};
  IterativePolicyEvaluation own(mdp, pi, options);
  IterativePolicyEvaluation given(mdp, pi, options, Values::Zero(16),
                                  sweep_order(mdp, StateOrder::BackwardFromTerminals));
  for (int k = 0; k < 5; ++k) EXPECT_EQ(own.sweep(), given.sweep());
  EXPECT_EQ(own.values(), given.values());
  // An order that does not list every state is an error.
  EXPECT_THROW(IterativePolicyEvaluation(mdp, pi, options, Values::Zero(16), {0, 1, 2}),
               InvalidModel);
}

TEST(IterativePolicyEvaluation, RenumberedSweepsEqualThePlainInPlaceSweep) {
  // The fast in-place sweep (the chain renumbered in sweep order) against the plain loop of
  // eq. 4.5 over the chain in that order: the same arithmetic, so the same doubles.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto mdp = testing::random_test_mdp(30, 3, seed, 2);
    const TabularPolicy pi = testing::random_policy(mdp, seed);
    for (StateOrder order : {StateOrder::Index, StateOrder::BackwardFromTerminals}) {
      const PolicyChain chain(mdp, pi);
      const std::vector<State> states = sweep_order(mdp, order);
      Values plain = Values::Zero(30);
      IterativePolicyEvaluation fast(mdp, pi,
                                     {.gamma = 0.9, .mode = SweepMode::InPlace, .order = order});
      for (int k = 0; k < 6; ++k) {
        const double plain_delta = sweep_in_place(chain, 0.9, plain, states);
        EXPECT_EQ(fast.sweep(), plain_delta);
        EXPECT_EQ(std::as_const(fast).values(), plain);
      }
      // Values changed between sweeps are taken up by the next sweep.
      fast.values()[0] = 5.0;
      plain[0] = 5.0;
      EXPECT_EQ(fast.sweep(), sweep_in_place(chain, 0.9, plain, states));
      EXPECT_EQ(std::as_const(fast).values(), plain);
    }
  }
}

TEST(IterativePolicyEvaluation, TwoThreadsGiveIdenticalValues) {
  const auto mdp = testing::random_test_mdp(500, 4, 7, 10);
  const auto pi = testing::random_policy(mdp, 8);
  const EvaluationResult one = evaluate_policy(mdp, pi, {.gamma = 0.9, .theta = 1e-8});
  const EvaluationResult two =
      evaluate_policy(mdp, pi, {.gamma = 0.9, .theta = 1e-8, .threads = 2});
  EXPECT_EQ(one.sweeps, two.sweeps);
  EXPECT_EQ(one.residuals, two.residuals);
  EXPECT_TRUE(one.values == two.values);  // bit for bit
}

TEST(IterativePolicyEvaluation, ObserverSeesEverySweep) {
  const auto mdp = mdp::small_gridworld_4_1();
  std::vector<double> deltas;
  int last_sweep = 0;
  const EvaluationResult r =
      evaluate_policy(mdp, TabularPolicy::uniform(mdp), {.theta = 1e-3}, [&](const SweepInfo& i) {
        EXPECT_EQ(i.sweep, last_sweep + 1);
        last_sweep = i.sweep;
        deltas.push_back(i.delta);
      });
  EXPECT_EQ(static_cast<int>(deltas.size()), r.sweeps);
  EXPECT_EQ(deltas, r.residuals);
  EXPECT_EQ(r.delta, deltas.back());
  EXPECT_LT(r.delta, 1e-3);
  EXPECT_GE(deltas[deltas.size() - 2], 1e-3);  // it stopped at the first sweep below θ
  EXPECT_EQ(r.backups_per_sweep, 14 * 4);
}

TEST(PolicyEvaluation, BellmanExpectationBackupByHand) {
  // π(stay|0) = 0.25, π(go|0) = 0.75, γ = 0.5, v(0) = 4:
  //   (B^π v)(0) = 0.25 (1 + 0.5·4) + 0.75 (2 + 0) = 0.75 + 1.5 = 2.25
  const auto mdp = testing::two_state_model();
  TabularPolicy pi(2, 2);
  pi.set(0, 0, 0.25);
  pi.set(0, 1, 0.75);
  Values v(2);
  v << 4.0, 7.0;  // the terminal's entry is ignored (v(terminal) = 0)
  const Values out = bellman_expectation_backup(mdp, pi, v, 0.5);
  EXPECT_DOUBLE_EQ(out[0], 2.25);
  EXPECT_DOUBLE_EQ(out[1], 0.0);
  // Exact: v(0) = 0.25 (1 + 0.5 v(0)) + 1.5  →  v(0) = 1.75 / 0.875 = 2.
  EXPECT_NEAR(evaluate_policy_exact(mdp, pi, 0.5)[0], 2.0, 1e-14);
}

// --- A policy that never terminates, with γ = 1. ---------------------------------------------

TabularPolicy always_stay(const mdp::FiniteMdp& mdp) {
  return TabularPolicy::deterministic(mdp, std::vector<Action>(2, 0));
}

TEST(PolicyEvaluation, NeverTerminatingPolicyIsReportedByTheExactSolve) {
  const auto mdp = testing::two_state_model();
  EXPECT_EQ(states_never_terminating(mdp, always_stay(mdp)), std::vector<State>{0});
  try {
    evaluate_policy_exact(mdp, always_stay(mdp), 1.0);
    FAIL() << "expected InvalidModel";
  } catch (const InvalidModel& e) {
    EXPECT_THAT(e.what(), HasSubstr("never terminates from state 0"));
    EXPECT_THAT(e.what(), HasSubstr("γ = 1"));
  }
  // With γ < 1 the same policy is fine: v(0) = 1 / (1 − 0.5) = 2.
  EXPECT_NEAR(evaluate_policy_exact(mdp, always_stay(mdp), 0.5)[0], 2.0, 1e-14);
}

TEST(PolicyEvaluation, NeverTerminatingPolicyStopsIterativeEvaluationAfterMaxSweeps) {
  const auto mdp = testing::two_state_model();
  const EvaluationResult r =
      evaluate_policy(mdp, always_stay(mdp), {.gamma = 1.0, .theta = 1e-6, .max_sweeps = 1000});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.sweeps, 1000);
  EXPECT_DOUBLE_EQ(r.values[0], 1000.0);  // one reward of +1 per sweep, without end
  EXPECT_DOUBLE_EQ(r.delta, 1.0);
}

TEST(PolicyEvaluation, GridworldPolicyIntoTheWallNeverTerminates) {
  // Example 4.1 with "always up": the top row bumps into the edge for ever.
  const auto mdp = mdp::small_gridworld_4_1();
  const auto up = TabularPolicy::deterministic(mdp, std::vector<Action>(16, 0));
  const std::vector<State> stuck = states_never_terminating(mdp, up);
  EXPECT_EQ(stuck, (std::vector<State>{1, 2, 3, 5, 6, 7, 9, 10, 11, 13, 14}));
  EXPECT_THROW(evaluate_policy_exact(mdp, up, 1.0), InvalidModel);
}

// --- Options. ---------------------------------------------------------------------------------

TEST(PolicyEvaluation, BadOptionsNameTheOptionAndRange) {
  const auto mdp = mdp::small_gridworld_4_1();
  const auto pi = TabularPolicy::uniform(mdp);
  try {
    evaluate_policy(mdp, pi, {.gamma = 1.5});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(), HasSubstr("gamma = 1.5"));
    EXPECT_THAT(e.what(), HasSubstr("[0, 1]"));
  }
  EXPECT_THROW(evaluate_policy(mdp, pi, {.theta = -1.0}), InvalidOption);
  EXPECT_THROW(evaluate_policy(mdp, pi, {.max_sweeps = 0}), InvalidOption);
  EXPECT_THROW(evaluate_policy(mdp, pi, {.threads = 0}), InvalidOption);
  EXPECT_THROW(evaluate_policy(mdp, pi, {.mode = SweepMode::InPlace, .threads = 2}), InvalidOption);
  EXPECT_THROW(evaluate_policy_exact(mdp, pi, -0.1), InvalidOption);
  EXPECT_THROW(evaluate_policy(mdp, pi, {}, Values(Values::Zero(3))), InvalidModel);
  EXPECT_THROW(evaluate_policy(mdp, TabularPolicy(16, 4), {}), InvalidModel);  // rows sum to 0
}

}  // namespace
}  // namespace rl::tabular
