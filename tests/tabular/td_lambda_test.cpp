// TD(λ) prediction (S&B §12.2, eqs. 12.5–12.7): accumulating and replacing traces by hand,
// λ = 0 equal to TD(0) exactly, and the estimates approaching v on the 19-state walk.
#include "tabular/td_lambda.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/random_walk.hpp"
#include "prediction_test_util.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/td_zero.hpp"

namespace rl::tabular {
namespace {

// λ = 0.5, γ = 1, α = 0.5, V = 0; the episode 1 → 2 → 1 → terminal 3 with rewards 1, 0, 2.
TEST(TdLambda, AccumulatingTracesByHand) {
  TdLambda td(4, {.lambda = 0.5, .alpha = 0.5});
  // z(1) = 1; δ = 1 + V(2) − V(1) = 1; V(1) = 0.5.
  Update u = td.update({1, 0, 1.0, 2, false, false});
  EXPECT_DOUBLE_EQ(u.td_error, 1.0);
  EXPECT_DOUBLE_EQ(td.v()(1), 0.5);
  // z = (z(1), z(2)) = (0.5, 1); δ = 0 + V(1) − V(2) = 0.5; V(1) = 0.5 + 0.5·0.5·0.5 = 0.625,
  // V(2) = 0.5·0.5·1 = 0.25.
  u = td.update({2, 0, 0.0, 1, false, false});
  EXPECT_DOUBLE_EQ(td.trace(1), 0.5);
  EXPECT_DOUBLE_EQ(td.trace(2), 1.0);
  EXPECT_DOUBLE_EQ(u.target, 0.5);
  EXPECT_DOUBLE_EQ(td.v()(1), 0.625);
  EXPECT_DOUBLE_EQ(td.v()(2), 0.25);
  EXPECT_EQ(u.count, 2);
  // z = (0.25 + 1, 0.5) = (1.25, 0.5); δ = 2 − V(1) = 1.375 (terminal);
  // V(1) = 0.625 + 0.5·1.375·1.25 = 1.484375, V(2) = 0.25 + 0.5·1.375·0.5 = 0.59375.
  u = td.update({1, 0, 2.0, 3, true, false});
  EXPECT_EQ(u.kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(u.old_value, 0.625);
  EXPECT_DOUBLE_EQ(u.target, 2.0);
  EXPECT_DOUBLE_EQ(u.td_error, 1.375);
  EXPECT_DOUBLE_EQ(u.new_value, 1.484375);
  EXPECT_DOUBLE_EQ(td.v()(1), 1.484375);
  EXPECT_DOUBLE_EQ(td.v()(2), 0.59375);
  // The episode is over: the traces are cleared.
  EXPECT_DOUBLE_EQ(td.trace(1), 0.0);
  EXPECT_DOUBLE_EQ(td.trace(2), 0.0);
}

TEST(TdLambda, ReplacingTracesByHand) {
  // As above, but the revisit of state 1 sets z(1) = 1 instead of 1.25:
  // V(1) = 0.625 + 0.5·1.375·1 = 1.3125; V(2) is the same 0.59375.
  TdLambda td(4, {.lambda = 0.5, .alpha = 0.5, .traces = TraceKind::Replacing});
  td.update({1, 0, 1.0, 2, false, false});
  td.update({2, 0, 0.0, 1, false, false});
  td.update({1, 0, 2.0, 3, true, false});
  EXPECT_DOUBLE_EQ(td.v()(1), 1.3125);
  EXPECT_DOUBLE_EQ(td.v()(2), 0.59375);
}

TEST(TdLambda, DiscountAndLambdaBothDecayTheTrace) {
  // γ = 0.5, λ = 0.5, so traces fade by γλ = 0.25 a step: the walk 0 → 1 → 2 → 0 → 1.
  TdLambda td(4, {.lambda = 0.5, .alpha = 0.1, .gamma = 0.5});
  td.update({0, 0, 0.0, 1, false, false});
  td.update({1, 0, 0.0, 2, false, false});
  EXPECT_DOUBLE_EQ(td.trace(0), 0.25);
  td.update({2, 0, 0.0, 0, false, false});
  EXPECT_DOUBLE_EQ(td.trace(0), 0.0625);
  EXPECT_DOUBLE_EQ(td.trace(1), 0.25);
  EXPECT_DOUBLE_EQ(td.trace(2), 1.0);
  td.update({0, 0, 0.0, 1, false, false});
  EXPECT_DOUBLE_EQ(td.trace(0), 1.015625);  // 0.015625 + 1 (accumulating)
  td.begin_episode();
  EXPECT_DOUBLE_EQ(td.trace(0), 0.0);
  EXPECT_DOUBLE_EQ(td.trace(2), 0.0);
}

TEST(TdLambda, LambdaZeroEqualsTdZeroExactly) {
  for (const TraceKind kind : {TraceKind::Accumulating, TraceKind::Replacing}) {
    const mdp::FiniteMdp grid = mdp::small_gridworld_4_1();
    const std::vector<mdp::Episode> episodes = testing::random_policy_episodes(grid, 50, 13);
    TdLambda lambda(grid.num_states(), {.lambda = 0.0, .alpha = 0.1, .gamma = 0.9, .traces = kind});
    TdZero td(grid.num_states(), {.alpha = 0.1, .gamma = 0.9});
    for (const mdp::Episode& ep : episodes) {
      for (int t = 0; t < ep.length(); ++t) {
        const Update a = lambda.update(testing::step_of(ep, t));
        const Update b = td.update(testing::step_of(ep, t));
        ASSERT_EQ(a.target, b.target);
        ASSERT_EQ(a.new_value, b.new_value);
      }
      ASSERT_TRUE(lambda.v() == td.v());
    }
  }
}

TEST(TdLambda, ApproachesTheTrueValuesOfThe19StateWalk) {
  // v(i) = i/10 − 1. λ = 0.8, α = 0.01: the largest error over the 19 states after 5000
  // episodes was at most 0.105 (accumulating) and 0.094 (replacing) over seeds 1..20, from 0.9.
  const mdp::FiniteMdp walk = mdp::random_walk_19();
  mdp::MdpEnvironment env(walk);
  for (const TraceKind kind : {TraceKind::Accumulating, TraceKind::Replacing}) {
    TdLambda td(mdp::TabularPolicy::uniform(walk), {.lambda = 0.8, .alpha = 0.01, .traces = kind});
    Rng rng = make_rng(1);
    run_episodes(env, td, rng, 5000);
    for (State s = 1; s <= 19; ++s) EXPECT_NEAR(td.v()(s), s / 10.0 - 1.0, 0.2) << s;
  }
}

TEST(TdLambda, RejectsBadOptions) {
  EXPECT_THROW(TdLambda(3, {.lambda = 1.5}), InvalidOption);
  EXPECT_THROW(TdLambda(3, {.lambda = -0.1}), InvalidOption);
  EXPECT_THROW(TdLambda(3, {.alpha = 0.0}), InvalidOption);
  EXPECT_THROW(TdLambda(3, {.gamma = 1.1}), InvalidOption);
  TdLambda td(3);
  EXPECT_THROW(td.update({-1, 0, 0.0, 1, false, false}), std::invalid_argument);
}

}  // namespace
}  // namespace rl::tabular
