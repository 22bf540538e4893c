#include "pomdp/evaluation.hpp"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pomdp/belief.hpp"
#include "pomdp/problems.hpp"

namespace rl::pomdp {
namespace {

constexpr Action kListen = 0;
constexpr Action kOpenLeft = 1;

// "Always listen" on tiger costs 1 a step whatever the tiger does:
//   Σ_{t<H} γ^t (−1) = −(1 − γ^H)/(1 − γ)   in every episode, so the standard error is 0.
TEST(Evaluation, AlwaysListenOnTigerIsTheTruncatedGeometricSum) {
  const FinitePomdp tiger_pomdp = tiger();
  ASSERT_EQ(tiger_pomdp.action_name(kListen), "listen");
  const double g = 0.95;
  for (int horizon : {1, 10, 50}) {
    const EvaluationResult r = evaluate_policy(tiger_pomdp, constant_policy(tiger_pomdp, kListen),
                                               {.episodes = 30, .horizon = horizon, .seed = 3});
    EXPECT_NEAR(r.mean, -(1.0 - std::pow(g, horizon)) / (1.0 - g), 1e-12) << horizon;
    EXPECT_NEAR(r.standard_error, 0.0, 1e-12);
    EXPECT_NEAR(r.mean_total_reward, -horizon, 1e-12);
    EXPECT_EQ(r.episodes, 30);
  }
}

// "Always open left": each opening resets the tiger to either door with ½, so every step pays
// −100 or +10 with ½ each, E = −45, and V = −45 (1 − γ^H)/(1 − γ) = −45 · 8.0253 for H = 40.
// 2000 episodes: the estimate is within 4 of its standard errors (a 1-in-15000 miss).
TEST(Evaluation, AlwaysOpenLeftOnTigerMatchesItsExpectedValue) {
  const FinitePomdp p = tiger();
  ASSERT_EQ(p.action_name(kOpenLeft), "open-left");
  const double g = 0.95;
  const EvaluationResult r =
      evaluate_policy(p, constant_policy(p, kOpenLeft), {.episodes = 2000, .horizon = 40});
  const double exact = -45.0 * (1.0 - std::pow(g, 40)) / (1.0 - g);
  EXPECT_NEAR(r.mean, exact, 4.0 * r.standard_error);
  // The standard error of a sum of 40 independent ±55 rewards weighted by γ^t:
  //   sd = 55 sqrt(Σ γ^{2t}) = 55 sqrt((1 − γ^80)/(1 − γ²)), over sqrt(2000).
  const double sd = 55.0 * std::sqrt((1.0 - std::pow(g, 80)) / (1.0 - g * g));
  EXPECT_NEAR(r.standard_error, sd / std::sqrt(2000.0), 0.1 * sd / std::sqrt(2000.0));
}

TEST(Evaluation, SameNumbersOnOneAndTwoThreads) {
  const FinitePomdp p = tiger();
  const BeliefPolicy policy = uniform_random_policy(p);
  const EvaluationOptions one = {
      .episodes = 101, .horizon = 25, .seed = 11, .threads = 1, .keep_episodes = true};
  EvaluationOptions two = one;
  two.threads = 2;
  const EvaluationResult a = evaluate_policy(p, policy, one);
  const EvaluationResult b = evaluate_policy(p, policy, two);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.standard_error, b.standard_error);
  ASSERT_EQ(a.per_episode.size(), 101u);
  for (std::size_t i = 0; i < a.per_episode.size(); ++i) {
    EXPECT_EQ(a.per_episode[i].discounted_return, b.per_episode[i].discounted_return);
  }
  EvaluationOptions other_seed = one;
  other_seed.seed = 12;
  EXPECT_NE(evaluate_policy(p, policy, other_seed).mean, a.mean);
}

TEST(Evaluation, TraceReplaysTheEvaluatedEpisodeStepByStep) {
  const FinitePomdp p = tiger();
  const BeliefPolicy policy = uniform_random_policy(p);
  const EvaluationOptions options = {
      .episodes = 5, .horizon = 12, .seed = 4, .keep_episodes = true};
  const EvaluationResult r = evaluate_policy(p, policy, options);
  const EpisodeTrace trace = trace_episode(p, policy, options, 3);
  ASSERT_EQ(trace.steps.size(), 12u);
  EXPECT_EQ(trace.summary.discounted_return, r.per_episode[3].discounted_return);
  EXPECT_TRUE((trace.steps[0].belief - p.initial_belief()).isZero(0.0));
  double g = 0.0;
  double discount = 1.0;
  for (std::size_t t = 0; t < trace.steps.size(); ++t) {
    const TraceStep& step = trace.steps[t];
    EXPECT_EQ(step.t, static_cast<int>(t));
    EXPECT_EQ(step.reward, p.reward(step.state, step.action));
    const BeliefUpdate u = update_belief(p, step.belief, step.action, step.observation);
    EXPECT_TRUE((u.belief - step.next_belief).isZero(0.0));
    EXPECT_EQ(u.probability, step.observation_probability);
    if (t + 1 < trace.steps.size()) {
      EXPECT_TRUE((trace.steps[t + 1].belief - step.next_belief).isZero(0.0));
      EXPECT_EQ(trace.steps[t + 1].state, step.next_state);
    }
    g += discount * step.reward;
    discount *= 0.95;
  }
  EXPECT_NEAR(g, trace.summary.discounted_return, 1e-12);
}

TEST(Evaluation, AbsorbingZeroRewardStatesAreFound) {
  PomdpBuilder b(3, 2, 1);
  for (Action a = 0; a < 2; ++a) {
    b.set_transition(0, a, 1, 1.0);
    b.set_transition(1, a, 1, 1.0);
    b.set_transition(2, a, 2, 1.0);
    b.set_observation(a, 0, 0, 1.0).set_observation(a, 1, 0, 1.0).set_observation(a, 2, 0, 1.0);
  }
  b.set_reward(0, 0, 1.0).set_reward(2, 1, -1.0);  // state 2 is absorbing but not free
  b.set_initial_belief({1.0, 0.0, 0.0});
  const FinitePomdp p = b.build();
  EXPECT_EQ(absorbing_zero_reward_states(p), (std::vector<bool>{false, true, false}));
  const EvaluationResult r = evaluate_policy(p, constant_policy(p, 0),
                                             {.episodes = 2, .horizon = 10, .keep_episodes = true});
  EXPECT_EQ(r.mean, 1.0);
  EXPECT_EQ(r.per_episode[0].steps, 1);
  EXPECT_TRUE(r.per_episode[0].absorbed);
}

TEST(Evaluation, BadOptionsThrowNamingTheOptionAndItsRange) {
  using ::testing::HasSubstr;
  const FinitePomdp p = tiger();
  const BeliefPolicy listen = constant_policy(p, kListen);
  const auto message = [&](const EvaluationOptions& o) {
    try {
      evaluate_policy(p, listen, o);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message({.episodes = 0}), HasSubstr("EvaluationOptions.episodes = 0: allowed: >= 1"));
  EXPECT_THAT(message({.horizon = -1}), HasSubstr("EvaluationOptions.horizon = -1: allowed: >= 1"));
  EXPECT_THAT(message({.gamma = 1.5}), HasSubstr("EvaluationOptions.gamma = 1.5: allowed: [0, 1]"));
  EXPECT_THAT(message({.threads = 0}),
              HasSubstr("EvaluationOptions.threads = 0: allowed: 1 to 256"));
  EXPECT_THROW(constant_policy(p, 3), InvalidModel);
}

}  // namespace
}  // namespace rl::pomdp
