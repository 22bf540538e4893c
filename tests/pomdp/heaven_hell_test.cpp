#include "pomdp/heaven_hell.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pomdp/belief.hpp"
#include "pomdp/evaluation.hpp"
#include "pomdp/pbvi.hpp"
#include "pomdp/qmdp.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::pomdp {
namespace {

constexpr int kStart = 4;   // cell index of (2,2)
constexpr int kPriest = 5;  // cell index of (3,2)

Belief at_cell(int cell, double p_left) {
  Belief b = Belief::Zero(2 * kHeavenHellCells + 1);
  b(cell) = p_left;
  b(kHeavenHellCells + cell) = 1.0 - p_left;
  return b;
}

TEST(HeavenHell, ModelHasTheStatedNumbers) {
  const HeavenHell hh = heaven_hell();
  const FinitePomdp& p = hh.pomdp;
  EXPECT_EQ(p.num_states(), 13);
  EXPECT_EQ(p.num_actions(), 5);
  EXPECT_EQ(p.num_observations(), 4);
  EXPECT_EQ(p.gamma(), 0.95);
  EXPECT_EQ(p.find_action("sense"), kHeavenHellSense);
  EXPECT_TRUE((p.initial_belief() - at_cell(kStart, 0.5)).isZero(0.0));
  // From (0,1), left enters the left exit: heaven when heaven is on the left.
  EXPECT_EQ(p.reward(0, kHeavenHellLeft), 1.0);
  EXPECT_EQ(p.reward(kHeavenHellCells + 0, kHeavenHellLeft), -1.0);
  EXPECT_EQ(p.transition(0, kHeavenHellLeft, kHeavenHellDone), 1.0);
  EXPECT_EQ(p.reward(kPriest, kHeavenHellSense), -0.1);
  // The layout: the priest below the start, two hidden exits.
  EXPECT_EQ(hh.layout.start_cell, 2 * 5 + 2);
  EXPECT_EQ(hh.layout.priest_cell, 3 * 5 + 2);
  EXPECT_EQ(hh.layout.grid.cell_label[0], "?");
  EXPECT_EQ(hh.layout.grid.cell_label[4], "?");
  EXPECT_TRUE(hh.layout.grid.wall[1 * 5 + 1]);
  EXPECT_EQ(hh.layout.state_cell[kHeavenHellCells + kPriest], 3 * 5 + 2);
  EXPECT_EQ(hh.layout.heaven_side[kHeavenHellCells + kPriest], 1);
  EXPECT_EQ(hh.layout.state_cell[kHeavenHellDone], -1);
}

TEST(HeavenHell, SensingAtThePriestRevealsHeavenAndElsewhereNothing) {
  const FinitePomdp p = heaven_hell().pomdp;
  // b′(L) = Z(left|L) ½ / (Z(left|L) ½ + Z(left|R) ½) = 1·½ / (1·½ + 0·½) = 1, P(o) = ½.
  const BeliefUpdate told =
      update_belief(p, at_cell(kPriest, 0.5), kHeavenHellSense, kHeavenHellSaysLeft);
  EXPECT_NEAR(told.probability, 0.5, 1e-15);
  EXPECT_TRUE((told.belief - at_cell(kPriest, 1.0)).isZero(1e-15));
  // A priest right 80% of the time: b′(L) = 0.8·½ / (0.8·½ + 0.2·½) = 0.8.
  const FinitePomdp noisy = heaven_hell({.priest_accuracy = 0.8}).pomdp;
  const BeliefUpdate maybe =
      update_belief(noisy, at_cell(kPriest, 0.5), kHeavenHellSense, kHeavenHellSaysLeft);
  EXPECT_NEAR(maybe.belief(kPriest), 0.8, 1e-15);
  EXPECT_NEAR(maybe.belief(kHeavenHellCells + kPriest), 0.2, 1e-15);
  // Asking at the start gives "none" for sure and leaves the belief where it was.
  const BeliefUpdate nothing =
      update_belief(p, at_cell(kStart, 0.5), kHeavenHellSense, kHeavenHellNone);
  EXPECT_NEAR(nothing.probability, 1.0, 1e-15);
  EXPECT_TRUE((nothing.belief - at_cell(kStart, 0.5)).isZero(1e-15));
  EXPECT_THROW(update_belief(p, at_cell(kStart, 0.5), kHeavenHellSense, kHeavenHellSaysLeft),
               ImpossibleObservation);
}

// QMDP from the underlying MDP by value iteration: Q_MDP(b,a) = Σ_s b(s) Q*(s,a).
TEST(HeavenHell, QmdpNeverSensesAtAnyBeliefThatKnowsTheCell) {
  const FinitePomdp p = heaven_hell().pomdp;
  const tabular::ValueIterationResult vi =
      tabular::value_iteration(p.underlying_mdp(), {.gamma = p.gamma(), .theta = 1e-12});
  ASSERT_TRUE(vi.converged);
  // Q*((2,2) L, up) = γ³ (up, up, left, left into heaven): the MDP knows where heaven is.
  EXPECT_NEAR(vi.q(kStart, kHeavenHellUp), std::pow(0.95, 3), 1e-9);
  for (int cell = 0; cell < kHeavenHellCells; ++cell) {
    for (double p_left : {0.5, 0.0, 1.0, 0.3, 0.9}) {
      const Eigen::VectorXd qmdp = vi.q.transpose() * at_cell(cell, p_left);
      Eigen::Index best = 0;
      qmdp.maxCoeff(&best);
      EXPECT_NE(best, kHeavenHellSense) << "cell " << cell << ", b(L) = " << p_left;
      // Bumping into a wall beats sensing by c = 0.1: the same γ Σ b V*, without the cost.
      EXPECT_LT(qmdp(kHeavenHellSense), qmdp.maxCoeff() - 0.1 + 1e-9);
    }
  }
  // At b₀ QMDP walks up (both sides agree on it): γ³ against sensing's −0.1 + γ·γ³.
  const Eigen::VectorXd at_b0 = vi.q.transpose() * p.initial_belief();
  Eigen::Index best = 0;
  at_b0.maxCoeff(&best);
  EXPECT_EQ(best, kHeavenHellUp);
  EXPECT_NEAR(at_b0(kHeavenHellSense), -0.1 + 0.95 * std::pow(0.95, 3), 1e-9);
}

// The plan "down, sense, then to heaven" is worth −0.1·γ + γ⁶ = 0.6401, and exiting without
// asking 0 whichever way: the value of the priest's information.
TEST(HeavenHell, AskingThePriestIsWorthMoreThanGuessing) {
  const FinitePomdp p = heaven_hell().pomdp;
  const BeliefPolicy ask = [](const Belief& b, Rng&) -> Action {
    const double left = b.head(kHeavenHellCells).sum();
    int cell = 0;
    for (int c = 0; c < kHeavenHellCells; ++c) {
      if (b(c) + b(kHeavenHellCells + c) > 0.5) cell = c;
    }
    if (left > 0.0 && left < 1.0) return cell == kPriest ? kHeavenHellSense : kHeavenHellDown;
    if (cell == kPriest || cell == kStart || cell == 3) return kHeavenHellUp;
    return left == 1.0 ? kHeavenHellLeft : kHeavenHellRight;
  };
  const EvaluationResult asked = evaluate_policy(p, ask, {.episodes = 20, .horizon = 30});
  const double g = 0.95;
  EXPECT_NEAR(asked.mean, -0.1 * g + std::pow(g, 6), 1e-12);
  EXPECT_NEAR(asked.standard_error, 0.0, 1e-12);
  // Up, up, left, left: heaven or hell with ½ each, γ³ · (±1).
  const BeliefPolicy guess = [](const Belief& b, Rng&) -> Action {
    const bool top = b(0) + b(1) + b(2) + b(kHeavenHellCells) + b(kHeavenHellCells + 1) +
                         b(kHeavenHellCells + 2) >
                     0.5;
    return top ? kHeavenHellLeft : kHeavenHellUp;
  };
  const EvaluationResult guessed =
      evaluate_policy(p, guess, {.episodes = 400, .horizon = 30, .keep_episodes = true});
  for (const EpisodeSummary& e : guessed.per_episode) {
    EXPECT_NEAR(std::abs(e.discounted_return), std::pow(g, 3), 1e-12);
    EXPECT_TRUE(e.absorbed);
    EXPECT_EQ(e.steps, 4);
  }
  EXPECT_NEAR(guessed.mean, 0.0, 4 * guessed.standard_error);  // 4 standard errors
}

// The solvers in belief space: PBVI (with enough expansions to reach the beliefs after the
// priest's answer) finds the asking plan and its value −0.1·γ + γ⁶ = 0.640092; QMDP's policy,
// run for 30 steps, never asks: it walks up, one step left, and bumps into the wall above (0,1)
// for ever (γ·½(1 + γ²) = 0.9037 for bumping against γ² = 0.9025 for a step right), worth 0.
TEST(HeavenHell, PbviAsksThePriestAndQmdpNeverDoes) {
  const FinitePomdp p = heaven_hell().pomdp;
  const double asked = -0.1 * 0.95 + std::pow(0.95, 6);
  const PbviResult solved = pbvi(p, {.expansions = 10});
  EXPECT_NEAR(solved.value.value(p.initial_belief()), asked, 1e-6);
  const ValueFunction pbvi_value = solved.value;
  const BeliefPolicy by_pbvi = [pbvi_value](const Belief& b, Rng&) { return pbvi_value.action(b); };
  const EpisodeTrace pbvi_trace = trace_episode(p, by_pbvi, {.horizon = 30});
  ASSERT_GE(pbvi_trace.steps.size(), 2u);
  EXPECT_EQ(pbvi_trace.steps[0].action, kHeavenHellDown);
  EXPECT_EQ(pbvi_trace.steps[1].action, kHeavenHellSense);
  EXPECT_NEAR(evaluate_policy(p, by_pbvi, {.episodes = 20, .horizon = 30}).mean, asked, 1e-6);

  const ValueFunction qmdp_value = qmdp(p).value;
  const BeliefPolicy by_qmdp = [qmdp_value](const Belief& b, Rng&) { return qmdp_value.action(b); };
  for (std::uint64_t episode = 0; episode < 4; ++episode) {
    const EpisodeTrace trace = trace_episode(p, by_qmdp, {.horizon = 30}, episode);
    for (const TraceStep& step : trace.steps) {
      EXPECT_NE(step.action, kHeavenHellSense) << "step " << step.t;
    }
    EXPECT_EQ(trace.summary.discounted_return, 0.0);
  }
}

TEST(HeavenHell, BadOptionsThrowNamingTheOptionAndItsRange) {
  using ::testing::HasSubstr;
  const auto message = [](const HeavenHellOptions& o) {
    try {
      heaven_hell(o);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message({.sense_cost = 0.0}),
              HasSubstr("HeavenHellOptions.sense_cost = 0: allowed: a finite number > 0"));
  EXPECT_THAT(message({.priest_accuracy = 0.4}),
              HasSubstr("HeavenHellOptions.priest_accuracy = 0.4: allowed: [0.5, 1]"));
  EXPECT_THAT(message({.gamma = 1.0}), HasSubstr("HeavenHellOptions.gamma = 1: allowed: [0, 1)"));
  EXPECT_THAT(message({.heaven_reward = -2.0}), HasSubstr("HeavenHellOptions.hell_reward = -1"));
}

}  // namespace
}  // namespace rl::pomdp
