// Off-policy Monte Carlo (S&B §5.5–5.7): ordinary and weighted importance sampling by hand
// (eqs. 5.5–5.8), coverage checks, Example 5.4 / Figure 5.3 on blackjack against the exact value
// from the model, and off-policy control (weighted IS) by hand and on blackjack.
#include "tabular/off_policy_mc.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/blackjack.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/mc_exploring_starts.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

namespace bj = mdp::blackjack;

// States 0 and 1, terminal 2 (zero rows). π: s0 → a0; s1: a0, a1 with 1/2 each.
// b: s0: a0 1/4, a1 3/4; s1: 1/2 each. So π/b = 4 for (s0,a0), 0 for (s0,a1), 1 in s1.
mdp::TabularPolicy target_policy() {
  mdp::TabularPolicy pi(3, 2);
  pi.set(0, 0, 1.0);
  pi.set(1, 0, 0.5);
  pi.set(1, 1, 0.5);
  return pi;
}
mdp::TabularPolicy behaviour_policy() {
  mdp::TabularPolicy b(3, 2);
  b.set(0, 0, 0.25);
  b.set(0, 1, 0.75);
  b.set(1, 0, 0.5);
  b.set(1, 1, 0.5);
  return b;
}

// Three episodes, γ = 1:
//   1: (s0, a0, r 0) → (s1, a1, r 2) → end:  from s1 G = 2, ρ = 1;  from s0 G = 2, ρ = 4·1 = 4
//   2: (s0, a1, r −1) → end:                  from s0 G = −1, ρ = 0
//   3: (s0, a0, r 1) → end:                   from s0 G = 1, ρ = 4
void feed_three_episodes(OffPolicyMcPrediction& mc, std::vector<double>& v0_after_each) {
  mc.update({0, 0, 0.0, 1, false, false});
  mc.update({1, 1, 2.0, 2, true, false});
  v0_after_each.push_back(mc.v()(0));
  mc.update({0, 1, -1.0, 2, true, false});
  v0_after_each.push_back(mc.v()(0));
  mc.update({0, 0, 1.0, 2, true, false});
  v0_after_each.push_back(mc.v()(0));
}

TEST(OffPolicyMcPrediction, OrdinaryImportanceSamplingByHand) {
  // eq. 5.5, V(s0) = Σ ρG / |T(s0)|: 4·2/1 = 8, (8 + 0·(−1))/2 = 4, (8 + 0 + 4·1)/3 = 4.
  OffPolicyMcPrediction mc(target_policy(), behaviour_policy(),
                           {.sampling = ImportanceSampling::Ordinary});
  std::vector<double> v0;
  feed_three_episodes(mc, v0);
  EXPECT_DOUBLE_EQ(v0[0], 8.0);
  EXPECT_DOUBLE_EQ(v0[1], 4.0);
  EXPECT_DOUBLE_EQ(v0[2], 4.0);
  EXPECT_DOUBLE_EQ(mc.v()(1), 2.0);
  EXPECT_DOUBLE_EQ(mc.weight_sum(0), 3.0);  // N(s0)
  // The last episode's update: target ρG = 4, α = 1/3, 4 → 4.
  ASSERT_EQ(mc.last_updates().size(), 1u);
  const ImportanceSampledUpdate& r = mc.last_updates()[0];
  EXPECT_DOUBLE_EQ(r.ratio, 4.0);
  EXPECT_DOUBLE_EQ(r.g, 1.0);              // G
  EXPECT_DOUBLE_EQ(r.update.reward, 4.0);  // the sample ρG ...
  EXPECT_DOUBLE_EQ(r.update.target, 4.0);  // ... is the target
  EXPECT_DOUBLE_EQ(r.update.alpha, 1.0 / 3.0);
  EXPECT_EQ(r.update.kind, Target::Return);
}

TEST(OffPolicyMcPrediction, WeightedImportanceSamplingByHand) {
  // eq. 5.6, V(s0) = Σ ρG / Σ ρ: 8/4 = 2, (8 + 0)/(4 + 0) = 2, (8 + 0 + 4)/(4 + 0 + 4) = 1.5;
  // incrementally (5.7, 5.8): C = 4, V = 0 + (4/4)(2 − 0) = 2; C = 4, α = 0; C = 8,
  // V = 2 + (4/8)(1 − 2) = 1.5.
  OffPolicyMcPrediction mc(target_policy(), behaviour_policy(),
                           {.sampling = ImportanceSampling::Weighted});
  std::vector<double> v0;
  feed_three_episodes(mc, v0);
  EXPECT_DOUBLE_EQ(v0[0], 2.0);
  EXPECT_DOUBLE_EQ(v0[1], 2.0);
  EXPECT_DOUBLE_EQ(v0[2], 1.5);
  EXPECT_DOUBLE_EQ(mc.v()(1), 2.0);
  EXPECT_DOUBLE_EQ(mc.weight_sum(0), 8.0);  // C(s0)
  const ImportanceSampledUpdate& r = mc.last_updates()[0];
  EXPECT_DOUBLE_EQ(r.update.target, 1.0);  // G itself
  EXPECT_DOUBLE_EQ(r.g, 1.0);
  EXPECT_DOUBLE_EQ(r.update.alpha, 0.5);  // W / C = 4 / 8
  EXPECT_DOUBLE_EQ(r.weight_sum, 8.0);
}

TEST(OffPolicyMcPrediction, FirstEpisodeRecordsBothVisitsBackwards) {
  OffPolicyMcPrediction mc(target_policy(), behaviour_policy());
  EXPECT_EQ(mc.update({0, 0, 0.0, 1, false, false}).count, 0);
  const Update last = mc.update({1, 1, 2.0, 2, true, false});
  EXPECT_EQ(last.count, 2);
  EXPECT_EQ(last.state, 0);
  ASSERT_EQ(mc.last_updates().size(), 2u);
  EXPECT_EQ(mc.last_updates()[0].time, 1);
  EXPECT_DOUBLE_EQ(mc.last_updates()[0].ratio, 1.0);
  EXPECT_EQ(mc.last_updates()[1].time, 0);
  EXPECT_DOUBLE_EQ(mc.last_updates()[1].ratio, 4.0);
}

TEST(OffPolicyMcPrediction, DropsTruncatedEpisodes) {
  OffPolicyMcPrediction mc(target_policy(), behaviour_policy());
  mc.update({0, 0, 5.0, 1, false, false});
  EXPECT_EQ(mc.update({1, 0, 5.0, 0, false, true}).count, 0);
  EXPECT_EQ(mc.episodes_dropped(), 1);
  EXPECT_DOUBLE_EQ(mc.v()(0), 0.0);
  mc.update({0, 0, 1.0, 2, true, false});  // a fresh episode: only its own return counts
  EXPECT_DOUBLE_EQ(mc.v()(0), 1.0);
  EXPECT_EQ(mc.episodes_learned(), 1);
}

TEST(OffPolicyMcPrediction, RejectsPoliciesWithoutCoverageAndBadSteps) {
  mdp::TabularPolicy b = behaviour_policy();
  b.set(0, 0, 0.0);  // π(a0|s0) = 1 but b(a0|s0) = 0
  b.set(0, 1, 1.0);
  try {
    OffPolicyMcPrediction(target_policy(), b);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("cover"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OffPolicyMcPrediction(target_policy(), mdp::TabularPolicy(4, 2)), InvalidOption);
  mdp::TabularPolicy bad = behaviour_policy();
  bad.set(1, 1, 0.7);  // row sums to 1.2
  EXPECT_THROW(OffPolicyMcPrediction(target_policy(), bad), InvalidOption);
  EXPECT_THROW(OffPolicyMcPrediction(target_policy(), behaviour_policy(), {.gamma = 1.1}),
               InvalidOption);

  OffPolicyMcPrediction mc(behaviour_policy(), behaviour_policy());
  EXPECT_THROW(mc.update({7, 0, 0.0, 1, true, false}), std::invalid_argument);
  EXPECT_THROW(mc.update({2, 0, 0.0, 1, true, false}), std::invalid_argument);  // b = 0 there
}

// Example 5.4: the blackjack state with player sum 13, a usable ace and dealer showing 2; target
// policy: stick only on 20 or 21; behaviour: hit or stick with probability 1/2.
struct Example54 {
  mdp::FiniteMdp model = mdp::blackjack_model();
  State start = bj::encode(13, 2, true);
  mdp::TabularPolicy target = stick_on_20(model);
  mdp::TabularPolicy behaviour = mdp::TabularPolicy::uniform(model);

  static mdp::TabularPolicy stick_on_20(const mdp::FiniteMdp& m) {
    std::vector<Action> actions(static_cast<std::size_t>(m.num_states()), bj::kStick);
    for (State s = 0; s < bj::kDecisionStates; ++s) {
      actions[static_cast<std::size_t>(s)] = bj::decode(s).player_sum >= 20 ? bj::kStick : bj::kHit;
    }
    return mdp::TabularPolicy::deterministic(m, actions);
  }
};

TEST(OffPolicyMcPrediction, Example54ExactValue) {
  // The book: "approximately −0.27726", the average over 100 million episodes, whose standard
  // error is at most 1/√1e8 = 1e-4 (|return| ≤ 1): the exact value must lie within 3e-4.
  // Exact by a sparse LU solve and, as a cross-check, by iterative policy evaluation.
  const Example54 ex;
  const Values exact = evaluate_policy_exact(ex.model, ex.target, 1.0);
  const EvaluationResult iterative = evaluate_policy(ex.model, ex.target, {.theta = 1e-14});
  ASSERT_TRUE(iterative.converged);
  EXPECT_NEAR(iterative.values(ex.start), exact(ex.start), 1e-12);
  EXPECT_NEAR(exact(ex.start), -0.27726, 3e-4);
  EXPECT_NEAR(exact(ex.start), -0.2772042, 1e-7);  // the model's value, to pin it down
}

// The squared error of V(start) after each episode, averaged over runs (Figure 5.3). Both
// estimators learn from the same episodes, as in the book.
struct ErrorCurves {
  std::vector<double> ordinary;
  std::vector<double> weighted;
};
ErrorCurves error_curves(const Example54& ex, int runs, int episodes, std::uint64_t seed) {
  const double exact = evaluate_policy_exact(ex.model, ex.target, 1.0)(ex.start);
  mdp::MdpEnvironment env(with_start_state(ex.model, ex.start));
  ErrorCurves curves{std::vector<double>(static_cast<std::size_t>(episodes), 0.0),
                     std::vector<double>(static_cast<std::size_t>(episodes), 0.0)};
  for (int run = 0; run < runs; ++run) {
    OffPolicyMcPrediction ordinary(ex.target, ex.behaviour,
                                   {.sampling = ImportanceSampling::Ordinary});
    OffPolicyMcPrediction weighted(ex.target, ex.behaviour,
                                   {.sampling = ImportanceSampling::Weighted});
    Rng rng = make_rng(seed, static_cast<std::uint64_t>(run));
    for (int e = 0; e < episodes; ++e) {
      State s = env.reset(rng);
      for (;;) {  // by hand, in the order of tabular/episode_loop.hpp: act, step, update
        const Action a = ordinary.act(s, rng);
        const mdp::StepResult r = env.step(a, rng);
        const Transition t{s, a, r.reward, r.next, r.terminated, r.truncated};
        ordinary.update(t);
        weighted.update(t);
        if (r.terminated || r.truncated) break;
        s = r.next;
      }
      const double eo = ordinary.v()(ex.start) - exact;
      const double ew = weighted.v()(ex.start) - exact;
      curves.ordinary[static_cast<std::size_t>(e)] += eo * eo / runs;
      curves.weighted[static_cast<std::size_t>(e)] += ew * ew / runs;
    }
  }
  return curves;
}

double mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

TEST(OffPolicyMcPrediction, WeightedHasLowerErrorEarlyOn) {
  // 100 runs of 100 episodes. Averaged over the 100 episodes, the mean squared error of
  // ordinary IS was 0.39–0.70 and that of weighted IS 0.21–0.26 over seeds 1..8 (ratio
  // weighted/ordinary 0.37–0.62); asserting a ratio below 0.8 leaves a margin for the seed.
  const ErrorCurves c = error_curves(Example54{}, 100, 100, 7);
  EXPECT_LT(mean(c.weighted), 0.8 * mean(c.ordinary));
  // After the first episode: ordinary IS multiplies G by ρ up to 2^k, weighted IS takes G as is.
  EXPECT_LT(c.weighted[0], c.ordinary[0]);
  EXPECT_LT(c.weighted[9], c.ordinary[9]);
}

TEST(OffPolicyMcPrediction, BothEstimatesApproachTheExactValue) {
  // 100 runs of 10,000 episodes: MSE ≈ 0.0009–0.0011 for both over seeds 1..3 (Var(ρG) ≈ 10
  // per episode). With 100 runs the MSE estimate has a relative error of ~15%, so 0.002 is many
  // standard errors above the expected value; the error must also have fallen by 30 times
  // since episode 100 (expected: 100 times).
  const ErrorCurves c = error_curves(Example54{}, 100, 10'000, 3);
  EXPECT_LT(c.ordinary.back(), 0.002);
  EXPECT_LT(c.weighted.back(), 0.002);
  EXPECT_LT(c.ordinary.back(), c.ordinary[99] / 30.0);
  EXPECT_LT(c.weighted.back(), c.weighted[99] / 30.0);
}

// ---------------------------------------------------------------------------------------------

TEST(OffPolicyMcControl, UpdatesByHand) {
  // ε = 0.5 and two actions: b gives π's action 0.75 and the other 0.25. π_0 = a0, Q = 0, γ = 1.
  OffPolicyMcControl agent(3, 2, {.epsilon = 0.5});
  EXPECT_DOUBLE_EQ(agent.behaviour_probability(0, 0), 0.75);
  EXPECT_DOUBLE_EQ(agent.behaviour_probability(0, 1), 0.25);

  // Episode 1: (s0, a0, r 0) → (s1, a1, r 1) → end. b = 0.75, then 0.25.
  //   t = 1: G = 1, W = 1: C(1,a1) = 1, Q(1,a1) = 1; π(1) = a1 = A_1, W = 1/0.25 = 4.
  //   t = 0: G = 1, C(0,a0) = 4, Q(0,a0) = (4/4)·1 = 1; π(0) = a0 = A_0, W = 4/0.75.
  agent.update({0, 0, 0.0, 1, false, false});
  Update last = agent.update({1, 1, 1.0, 2, true, false});
  EXPECT_EQ(last.count, 2);
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(agent.weight_sum(0, 0), 4.0);
  EXPECT_EQ(agent.policy(1), 1);
  EXPECT_DOUBLE_EQ(agent.last_updates()[1].ratio, 4.0);

  // Episode 2: (s0, a1, r 0) → (s1, a1, r 2) → end. b = 0.25 (π(0) = a0), then 0.75 (π(1) = a1).
  //   t = 1: G = 2, C(1,a1) = 2, Q(1,a1) = 1 + (1/2)(2 − 1) = 1.5; W = 1/0.75 = 4/3.
  //   t = 0: G = 2, C(0,a1) = 4/3, Q(0,a1) = 0 + 1·(2 − 0) = 2; π(0) = a1 now = A_0.
  agent.update({0, 1, 0.0, 1, false, false});
  agent.update({1, 1, 2.0, 2, true, false});
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 1.5);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(agent.weight_sum(0, 1), 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(agent.last_updates()[1].update.alpha, 1.0);  // W/C = (4/3)/(4/3)
  EXPECT_EQ(agent.policy(0), 1);

  // Episode 3: (s0, a0, r 5) → end. C(0,a0) = 4 + 1 = 5, Q(0,a0) = 1 + (1/5)(5 − 1) = 1.8;
  // π(0) stays a1 (Q = 2 > 1.8).
  agent.update({0, 0, 5.0, 2, true, false});
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 1.8);
  EXPECT_EQ(agent.policy(0), 1);

  // Episode 4: (s0, a1, r 3) → (s1, a0, r 0) → end. t = 1: Q(1,a0) = 0 (C = 1), π(1) stays a1
  // ≠ A_1: the pass stops, and (0, a1) is not updated (its weight π/b would be 0).
  agent.update({0, 1, 3.0, 1, false, false});
  last = agent.update({1, 0, 0.0, 2, true, false});
  EXPECT_EQ(last.count, 1);
  EXPECT_EQ(agent.last_updates().size(), 1u);
  EXPECT_DOUBLE_EQ(agent.weight_sum(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(agent.weight_sum(0, 1), 4.0 / 3.0);
  EXPECT_EQ(agent.episodes_done(), 4);
}

TEST(OffPolicyMcControl, ActsEpsilonGreedyWithRespectToPi) {
  OffPolicyMcControl agent(1, 2, {.epsilon = 0.4});
  agent.set_policy(0, 1);
  // b(a0) = 0.2: 5,000 draws have sd 0.0057 for the share, so [0.17, 0.23] is over 5 sd.
  Rng rng = make_rng(8);
  int zeros = 0;
  for (int i = 0; i < 5000; ++i) zeros += agent.act(0, rng) == 0 ? 1 : 0;
  EXPECT_GT(zeros, 850);
  EXPECT_LT(zeros, 1150);
  EXPECT_THROW(agent.set_policy(0, 5), InvalidOption);
  EXPECT_THROW(OffPolicyMcControl(1, 2, {.epsilon = -0.1}), InvalidOption);
  EXPECT_THROW(OffPolicyMcControl(1, 2, {.gamma = 3.0}), InvalidOption);
}

TEST(OffPolicyMcControl, LearnsANearOptimalBlackjackPolicy) {
  // The Blackjack environment, b ε-greedy with ε = 0.3, 500,000 games. Over seeds 1..3 the
  // greedy π agreed with π* (value iteration on the exact model) on 192–196 of the 200 states
  // and its exact expected return was J = −0.0941..−0.0937, with J* = −0.0926.
  const mdp::FiniteMdp model = mdp::blackjack_model();
  const ValueIterationResult exact = value_iteration(model, {.theta = 1e-12});
  mdp::Blackjack env;
  OffPolicyMcControl agent(env, {.epsilon = 0.3});
  Rng rng = make_rng(1);
  for (int e = 0; e < 500'000; ++e) run_episode(env, agent, rng);
  std::vector<Action> greedy(static_cast<std::size_t>(model.num_states()), bj::kStick);
  int agree = 0;
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    greedy[static_cast<std::size_t>(s)] = agent.policy(s);
    agree += exact.optimal_actions.contains(s, agent.policy(s)) ? 1 : 0;
  }
  EXPECT_GE(agree, 185);
  const double j = model.start_distribution().dot(
      evaluate_policy_exact(model, mdp::TabularPolicy::deterministic(model, greedy), 1.0));
  const double j_star = model.start_distribution().dot(exact.values);
  EXPECT_GT(j, j_star - 0.005);
}

}  // namespace
}  // namespace rl::tabular
