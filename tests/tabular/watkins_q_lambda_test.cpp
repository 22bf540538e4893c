// Watkins' Q(λ) (S&B §12.10): a hand-computed episode in which an exploratory action cuts the
// traces, λ = 0 equals Q-learning exactly.
#include "tabular/watkins_q_lambda.hpp"

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/q_learning.hpp"
#include "tabular/sarsa_lambda.hpp"

namespace rl::tabular {
namespace {

// γ = 1, λ = 0.5, α = 0.5, Q(1,·) = (1, 0) initially, everything else 0. The episode:
//   step 1: (0, a0, r 0, s′ 1); a0 ties for the max in s0, so it is greedy: no cut.
//           δ = 0 + max Q(1,·) − Q(0,0) = 1; e(0,0) = 1; Q(0,0) = 0.5
//   step 2: (1, a1, r 0, s′ 0); a1 is not greedy in s1 (Q(1,·) = (1, 0)): the traces are cut.
//           δ = 0 + max(0.5, 0) − 0 = 0.5; e(1,1) = 1; Q(1,1) = 0.25; Q(0,0) stays 0.5
//   step 3: (0, a0, r 1, terminal); a0 is greedy in s0 (0.5 > 0): e(1,1) = 0.5.
//           δ = 1 − 0.5 = 0.5; e(0,0) = 1; Q(0,0) = 0.75, Q(1,1) = 0.25 + 0.125 = 0.375
// SARSA(λ) on the same episode (with A′ = the next action) would not cut at step 2, and Q(0,0)
// would become 0.5 + 0.5·0.5·0.5 = 0.625 there.
TEST(WatkinsQLambda, AnExploratoryActionCutsTheTracesByHand) {
  WatkinsQLambda agent(3, 2, {.lambda = 0.5, .alpha = 0.5, .gamma = 1.0});
  agent.set_q(1, 0, 1.0);
  const Update u1 = agent.update({0, 0, 0.0, 1, false, false});
  EXPECT_EQ(u1.kind, Target::Max);
  EXPECT_DOUBLE_EQ(u1.td_error, 1.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.5);
  EXPECT_EQ(agent.cuts(), 0);
  const Update u2 = agent.update({1, 1, 0.0, 0, false, false});
  EXPECT_EQ(agent.cuts(), 1);
  EXPECT_EQ(u2.count, 1);  // only (1,1) is traced after the cut
  EXPECT_DOUBLE_EQ(u2.td_error, 0.5);
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 0.25);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.5);
  agent.update({0, 0, 1.0, 2, true, false});
  EXPECT_EQ(agent.cuts(), 1);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.75);
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 0.375);
  EXPECT_EQ(agent.traces().active_pairs(), 0);

  SarsaLambda sarsa(3, 2, {.lambda = 0.5, .alpha = 0.5, .gamma = 1.0});
  sarsa.set_q(1, 0, 1.0);
  sarsa.update({0, 0, 0.0, 1, false, false}, 1);  // bootstraps on Q(1,1) = 0 instead
  sarsa.set_q(0, 0, 0.5);                         // align with Q(λ) after step 1
  sarsa.update({1, 1, 0.0, 0, false, false}, 0);
  EXPECT_DOUBLE_EQ(sarsa.q()(0, 0), 0.625);  // the trace of (0,0) was not cut
}

TEST(WatkinsQLambda, WithLambdaZeroItIsQLearningExactly) {
  mdp::MdpEnvironment env(mdp::windy_gridworld({.stochastic_wind = true}), {.time_limit = 40});
  WatkinsQLambda traced(env, {.lambda = 0.0, .alpha = 0.5, .gamma = 0.9, .epsilon = 0.1});
  QLearning q(env, {.alpha = 0.5, .gamma = 0.9, .epsilon = 0.1});
  Rng rng_a = make_rng(6);
  Rng rng_b = make_rng(6);
  run_episodes(env, traced, rng_a, 200);
  run_episodes(env, q, rng_b, 200);
  EXPECT_TRUE((traced.q().array() == q.q().array()).all());
  EXPECT_TRUE(rng_a == rng_b);
  EXPECT_GT(traced.cuts(), 0);
}

TEST(WatkinsQLambda, GreedyEpisodesNeverCut) {
  mdp::MdpEnvironment env(mdp::cliff_walking());
  WatkinsQLambda agent(env, {.lambda = 0.8, .alpha = 0.5, .epsilon = 0.0});
  Rng rng = make_rng(2);
  run_episodes(env, agent, rng, 50);
  EXPECT_EQ(agent.cuts(), 0);
}

TEST(WatkinsQLambda, RejectsBadOptions) {
  EXPECT_THROW(WatkinsQLambda(2, 2, {.lambda = 2.0}), InvalidOption);
  EXPECT_THROW(WatkinsQLambda(2, 2, {.gamma = -1.0}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
