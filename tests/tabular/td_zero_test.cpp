// TD(0) prediction (S&B eq. 6.2): hand-computed updates, Exercise 6.3's first episode, and the
// estimates approaching the exact v_π on the random walk and the 4×4 gridworld of Example 4.1.
#include "tabular/td_zero.hpp"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/random_walk.hpp"
#include "prediction_test_util.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/policy_evaluation.hpp"

namespace rl::tabular {
namespace {

TEST(TdZero, UpdateByHand) {
  // α = 0.5, γ = 0.9, V(1) = 2: (s=0, r=1, s′=1) has target 1 + 0.9·2 = 2.8, δ = 2.8,
  // V(0) = 0 + 0.5·2.8 = 1.4.
  TdZero td(3, {.alpha = 0.5, .gamma = 0.9});
  td.set_v(1, 2.0);
  const Update u = td.update({0, 0, 1.0, 1, false, false});
  EXPECT_EQ(u.kind, Target::StateValue);
  EXPECT_EQ(u.state, 0);
  EXPECT_EQ(u.action, kNoAction);
  EXPECT_EQ(u.next, 1);
  EXPECT_DOUBLE_EQ(u.old_value, 0.0);
  EXPECT_DOUBLE_EQ(u.bootstrap, 2.0);
  EXPECT_DOUBLE_EQ(u.discount, 0.9);
  EXPECT_DOUBLE_EQ(u.target, 2.8);
  EXPECT_DOUBLE_EQ(u.td_error, 2.8);
  EXPECT_DOUBLE_EQ(u.alpha, 0.5);
  EXPECT_DOUBLE_EQ(u.new_value, 1.4);
  EXPECT_EQ(u.count, 1);
  EXPECT_DOUBLE_EQ(td.v()(0), 1.4);
  // (s=1, r=−2, terminal): target −2 (V(terminal) = 0 even though V(2) is set), δ = −4,
  // V(1) = 2 + 0.5·(−4) = 0.
  td.set_v(2, 7.0);
  const Update end = td.update({1, 0, -2.0, 2, true, false});
  EXPECT_EQ(end.kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(end.target, -2.0);
  EXPECT_DOUBLE_EQ(end.td_error, -4.0);
  EXPECT_DOUBLE_EQ(td.v()(1), 0.0);
  // A truncated step still bootstraps: V(0) = 1.4 + 0.5·(0 + 0.9·0 − 1.4) = 0.7.
  const Update cut = td.update({0, 0, 0.0, 1, false, true});
  EXPECT_EQ(cut.kind, Target::StateValue);
  EXPECT_DOUBLE_EQ(td.v()(0), 0.7);
}

TEST(TdZero, FirstEpisodeOfExample62ChangesOnlyA) {
  // Exercise 6.3: V = 0.5 everywhere, α = 0.1; an episode C → B → A → left end (all rewards 0)
  // leaves V(C) and V(B) at 0.5 (target 0 + V(next) = 0.5) and lowers V(A) by 0.1·0.5 = 0.05.
  TdZero td(7, {.alpha = 0.1, .initial_value = 0.5});
  td.update({3, 0, 0.0, 2, false, false});
  td.update({2, 0, 0.0, 1, false, false});
  const Update last = td.update({1, 0, 0.0, 0, true, false});
  EXPECT_DOUBLE_EQ(last.target, 0.0);
  EXPECT_DOUBLE_EQ(td.v()(1), 0.45);
  EXPECT_DOUBLE_EQ(td.v()(2), 0.5);
  EXPECT_DOUBLE_EQ(td.v()(3), 0.5);
  EXPECT_DOUBLE_EQ(td.v()(4), 0.5);
}

TEST(TdZero, InverseCountStepSizeAveragesTheTargets) {
  // α = 1/N(s): the first update of a state takes its target (α = 1), the second the mean.
  TdZero td(2, {.alpha = StepSize::inverse_count(), .initial_value = 9.0});
  EXPECT_DOUBLE_EQ(td.update({0, 0, 4.0, 1, true, false}).alpha, 1.0);
  EXPECT_DOUBLE_EQ(td.v()(0), 4.0);
  const Update second = td.update({0, 0, 2.0, 1, true, false});
  EXPECT_DOUBLE_EQ(second.alpha, 0.5);
  EXPECT_DOUBLE_EQ(td.v()(0), 3.0);
}

TEST(TdZero, ApproachesTheTrueValuesOfTheRandomWalk) {
  // Example 6.2: v = 1/6 .. 5/6, checked against the exact linear solve too. With constant α the
  // estimate keeps fluctuating around v_π with a standard deviation of about √(α/2)·σ(target)
  // ≈ 0.03 here; over seeds 1..20 the largest error after 4000 episodes was 0.02–0.052.
  const mdp::FiniteMdp walk = mdp::random_walk();
  const mdp::TabularPolicy pi = mdp::TabularPolicy::uniform(walk);
  const Values exact = evaluate_policy_exact(walk, pi, 1.0);
  for (State s = 1; s <= 5; ++s) ASSERT_NEAR(exact(s), s / 6.0, 1e-12);
  mdp::MdpEnvironment env(walk);
  TdZero td(pi, {.alpha = 0.01, .initial_value = 0.5});
  Rng rng = make_rng(1);
  run_episodes(env, td, rng, 4000);
  EXPECT_LT(testing::max_error(walk, td.v(), exact), 0.08);
}

TEST(TdZero, ApproachesTheTrueValuesOfGridworld41) {
  // Example 4.1 under the equiprobable random policy, v_π from PROBLEMS.md (= the exact solve).
  // From V = 0 (an error of up to 22), the information of the terminal states spreads slowly
  // with a small α; with α = 0.004 the largest error over the 14 states after 16,000 episodes
  // was 0.37–1.03 over seeds 1..20 (mean 0.71; after 8000 episodes still 2.0–2.7).
  const mdp::FiniteMdp grid = mdp::small_gridworld_4_1();
  const mdp::TabularPolicy pi = mdp::TabularPolicy::uniform(grid);
  const Values book =
      (Values(16) << 0, -14, -20, -22, -14, -18, -20, -20, -20, -20, -18, -14, -22, -20, -14, 0)
          .finished();
  const Values exact = evaluate_policy_exact(grid, pi, 1.0);
  ASSERT_LT((exact - book).cwiseAbs().maxCoeff(), 1e-9);
  mdp::MdpEnvironment env(grid);
  TdZero td(pi, {.alpha = 0.004});
  Rng rng = make_rng(1);
  run_episodes(env, td, rng, 16000);
  EXPECT_LT(testing::max_error(grid, td.v(), book), 1.5);
}

TEST(TdZero, RejectsBadOptionsAndStates) {
  EXPECT_THROW(TdZero(3, {.alpha = 0.0}), InvalidOption);
  EXPECT_THROW(TdZero(3, {.alpha = 1.5}), InvalidOption);
  EXPECT_THROW(TdZero(3, {.gamma = -0.1}), InvalidOption);
  EXPECT_THROW(TdZero(3, {.initial_value = std::numeric_limits<double>::infinity()}),
               InvalidOption);
  EXPECT_THROW(TdZero(0), InvalidOption);
  mdp::TabularPolicy bad(2, 2);
  bad.set(0, 0, 0.7);  // a row summing to 0.7
  EXPECT_THROW(TdZero(bad, {}), InvalidOption);
  TdZero td(3);
  EXPECT_THROW(td.update({3, 0, 0.0, 1, false, false}), std::invalid_argument);
  EXPECT_THROW(td.update({0, 0, 0.0, -1, false, false}), std::invalid_argument);
  EXPECT_NO_THROW(td.update({0, 0, 0.0, -1, true, false}));  // a terminal next is not read
}

}  // namespace
}  // namespace rl::tabular
