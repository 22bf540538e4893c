// SARSA(λ) (S&B §12.7): a hand-computed episode with accumulating and with replacing traces,
// λ = 0 equals SARSA exactly, traces are cleared between episodes.
#include "tabular/sarsa_lambda.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/sarsa.hpp"

namespace rl::tabular {
namespace {

// The episode (0,a0) → r 0 → (1,a0) → r 0 → (0,a0) → r 1 → terminal, with γ = 1, λ = 0.5,
// α = 0.5 and Q(1,0) = 1 initially (everything else 0).
//   step 1: δ = 0 + Q(1,0) − Q(0,0) = 1; e(0,0) = 1;  Q(0,0) = 0.5
//   step 2: δ = 0 + Q(0,0) − Q(1,0) = −0.5; e(0,0) = 0.5, e(1,0) = 1;
//           Q(0,0) = 0.5 − 0.125 = 0.375, Q(1,0) = 1 − 0.25 = 0.75
//   step 3: δ = 1 − Q(0,0) = 0.625; e(1,0) = 0.5, e(0,0) = 0.25 + 1 = 1.25 (accumulating) or 1;
//           accumulating: Q(0,0) = 0.375 + 0.3125·1.25 = 0.765625, Q(1,0) = 0.75 + 0.15625
//           replacing:    Q(0,0) = 0.375 + 0.3125 = 0.6875,        Q(1,0) = 0.90625
SarsaLambda run_hand_episode(TraceKind trace) {
  SarsaLambda agent(3, 1, {.lambda = 0.5, .trace = trace, .alpha = 0.5, .gamma = 1.0});
  agent.set_q(1, 0, 1.0);
  const Update u1 = agent.update({0, 0, 0.0, 1, false, false}, 0);
  EXPECT_DOUBLE_EQ(u1.td_error, 1.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.5);
  const Update u2 = agent.update({1, 0, 0.0, 0, false, false}, 0);
  EXPECT_DOUBLE_EQ(u2.td_error, -0.5);
  EXPECT_EQ(u2.count, 2);
  EXPECT_DOUBLE_EQ(agent.traces()(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.375);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 0.75);
  const Update u3 = agent.update({0, 0, 1.0, 2, true, false}, kNoAction);
  EXPECT_DOUBLE_EQ(u3.td_error, 0.625);
  EXPECT_DOUBLE_EQ(u3.old_value, 0.375);
  EXPECT_DOUBLE_EQ(u3.new_value, agent.q()(0, 0));
  EXPECT_EQ(agent.traces().active_pairs(), 0);  // cleared at the end of the episode
  EXPECT_DOUBLE_EQ(agent.traces()(0, 0), 0.0);
  return agent;
}

TEST(SarsaLambda, AccumulatingTracesByHand) {
  const SarsaLambda agent = run_hand_episode(TraceKind::Accumulating);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.765625);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 0.90625);
}

TEST(SarsaLambda, ReplacingTracesByHand) {
  const SarsaLambda agent = run_hand_episode(TraceKind::Replacing);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.6875);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 0.90625);
}

TEST(SarsaLambda, WithLambdaZeroItIsSarsaExactly) {
  mdp::MdpEnvironment env(mdp::windy_gridworld({.stochastic_wind = true}), {.time_limit = 40});
  SarsaLambda traced(env, {.lambda = 0.0, .alpha = 0.5, .gamma = 0.9, .epsilon = 0.1});
  Sarsa sarsa(env, {.alpha = 0.5, .gamma = 0.9, .epsilon = 0.1});
  Rng rng_a = make_rng(5);
  Rng rng_b = make_rng(5);
  run_episodes(env, traced, rng_a, 200);
  run_episodes(env, sarsa, rng_b, 200);
  EXPECT_TRUE((traced.q().array() == sarsa.q().array()).all());
  EXPECT_TRUE(rng_a == rng_b);
}

TEST(SarsaLambda, LearnsTheWindyGridworldFasterThanSarsaInItsFirstEpisodes) {
  // With a small α = 0.1, λ = 0.9 propagates each update back along the whole path, so the first
  // 20 episodes take far fewer steps in total than with one-step SARSA (same α, ε and seeds,
  // 20 runs: about 3,800 against 7,100 steps a run; asserted: at least 20 % fewer).
  mdp::MdpEnvironment env(mdp::windy_gridworld());
  long sarsa_steps = 0;
  long lambda_steps = 0;
  for (int run = 0; run < 20; ++run) {
    Sarsa sarsa(env, {.alpha = 0.1, .epsilon = 0.1});
    SarsaLambda traced(env, {.lambda = 0.9, .alpha = 0.1, .epsilon = 0.1});
    Rng rng_a = make_rng(8, static_cast<std::uint64_t>(run));
    Rng rng_b = make_rng(8, static_cast<std::uint64_t>(run));
    for (const EpisodeStats& e : run_episodes(env, sarsa, rng_a, 20)) sarsa_steps += e.steps;
    for (const EpisodeStats& e : run_episodes(env, traced, rng_b, 20)) lambda_steps += e.steps;
  }
  EXPECT_LT(lambda_steps * 5, sarsa_steps * 4);  // at least 20 % fewer steps
}

TEST(SarsaLambda, DivergedValuesAreReportedNotPropagated) {
  // A target that overflows to +inf (r = Q(1,0) = DBL_MAX): the TD error is not finite, and the
  // update throws instead of filling the table with inf/NaN (with which greedy episodes could
  // run forever).
  SarsaLambda agent(2, 1, {.lambda = 0.5, .alpha = 1.0, .gamma = 1.0});
  agent.set_q(1, 0, std::numeric_limits<double>::max());
  EXPECT_THROW(agent.update({0, 0, std::numeric_limits<double>::max(), 1, false, false}, 0),
               InvalidOption);
}

TEST(SarsaLambda, RejectsBadOptions) {
  EXPECT_THROW(SarsaLambda(2, 2, {.lambda = 1.5}), InvalidOption);
  EXPECT_THROW(SarsaLambda(2, 2, {.lambda = -0.1}), InvalidOption);
  EXPECT_THROW(SarsaLambda(2, 2, {.alpha = 0.0}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
