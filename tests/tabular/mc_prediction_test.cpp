// Monte Carlo prediction (S&B §5.1, eq. 6.1): first- and every-visit updates by hand, sample
// averages and constant α, step and episode interfaces, and the estimates approaching the exact
// v_π on the random walk and the 4×4 gridworld of Example 4.1.
#include "tabular/mc_prediction.hpp"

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

// S_0..S_3 = 0, 1, 0, 2 with R_1..R_4 = 1, 2, 3, 4, then the terminal state 3. With γ = 0.5,
// backwards: G_3 = 4, G_2 = 3 + 0.5·4 = 5, G_1 = 2 + 0.5·5 = 4.5, G_0 = 1 + 0.5·4.5 = 3.25.
mdp::Episode hand_episode() {
  mdp::Episode ep;
  ep.states = {0, 1, 0, 2};
  ep.actions = {0, 0, 0, 0};
  ep.rewards = {1.0, 2.0, 3.0, 4.0};
  ep.terminated = true;
  ep.final_state = 3;
  return ep;
}

TEST(McPrediction, FirstVisitSampleAverageByHand) {
  McPrediction mc(4, {.visits = Visits::First, .gamma = 0.5, .initial_value = 7.0});
  const std::span<const Update> updates = mc.update_episode(hand_episode());
  ASSERT_EQ(updates.size(), 3u);  // t = 0, 1, 3; t = 2 revisits state 0
  EXPECT_EQ(updates[0].state, 0);
  EXPECT_EQ(updates[0].kind, Target::Return);
  EXPECT_DOUBLE_EQ(updates[0].old_value, 7.0);
  EXPECT_DOUBLE_EQ(updates[0].target, 3.25);
  EXPECT_DOUBLE_EQ(updates[0].alpha, 1.0);  // 1/N with N = 1
  EXPECT_EQ(updates[1].state, 1);
  EXPECT_DOUBLE_EQ(updates[1].target, 4.5);
  EXPECT_EQ(updates[2].state, 2);
  EXPECT_DOUBLE_EQ(updates[2].target, 4.0);
  EXPECT_DOUBLE_EQ(mc.v()(0), 3.25);
  EXPECT_DOUBLE_EQ(mc.v()(1), 4.5);
  EXPECT_DOUBLE_EQ(mc.v()(2), 4.0);
  EXPECT_DOUBLE_EQ(mc.v()(3), 7.0);  // the terminal state is never updated
  // A second identical episode: the averages stay, N(0) = 2.
  mc.update_episode(hand_episode());
  EXPECT_DOUBLE_EQ(mc.v()(0), 3.25);
  EXPECT_EQ(mc.count(0), 2);
}

TEST(McPrediction, EveryVisitSampleAverageByHand) {
  // V(0) averages G_0 = 3.25 and G_2 = 5: 4.125.
  McPrediction mc(4, {.visits = Visits::Every, .gamma = 0.5});
  EXPECT_EQ(mc.update_episode(hand_episode()).size(), 4u);
  EXPECT_DOUBLE_EQ(mc.v()(0), 4.125);
  EXPECT_DOUBLE_EQ(mc.v()(1), 4.5);
  EXPECT_DOUBLE_EQ(mc.v()(2), 4.0);
  EXPECT_EQ(mc.count(0), 2);
}

TEST(McPrediction, ConstantAlphaEveryVisitInTimeOrderByHand) {
  // α = 0.5 from V = 0, t = 0..3: V(0) = 0.5·3.25 = 1.625; V(1) = 2.25;
  // V(0) = 1.625 + 0.5·(5 − 1.625) = 3.3125; V(2) = 2.
  McPrediction mc(4, {.visits = Visits::Every, .alpha = 0.5, .gamma = 0.5});
  const std::span<const Update> u = mc.update_episode(hand_episode());
  ASSERT_EQ(u.size(), 4u);
  EXPECT_DOUBLE_EQ(u[2].old_value, 1.625);
  EXPECT_DOUBLE_EQ(u[2].td_error, 3.375);
  EXPECT_DOUBLE_EQ(u[2].new_value, 3.3125);
  EXPECT_DOUBLE_EQ(mc.v()(0), 3.3125);
  EXPECT_DOUBLE_EQ(mc.v()(1), 2.25);
  EXPECT_DOUBLE_EQ(mc.v()(2), 2.0);
  EXPECT_EQ(mc.count(0), 0);  // no counts with a constant α
}

TEST(McPrediction, StepByStepLearnsAtTheEndLikeTheEpisodeInterface) {
  McPrediction by_step(4, {.visits = Visits::Every, .alpha = 0.5, .gamma = 0.5});
  const mdp::Episode ep = hand_episode();
  for (int t = 0; t < 3; ++t) {
    EXPECT_EQ(by_step.update(testing::step_of(ep, t)).count, 0);  // nothing before the end
  }
  EXPECT_DOUBLE_EQ(by_step.v()(0), 0.0);
  const Update first = by_step.update(testing::step_of(ep, 3));
  EXPECT_EQ(first.count, 4);
  EXPECT_DOUBLE_EQ(first.target, 3.25);
  ASSERT_EQ(by_step.last_updates().size(), 4u);
  EXPECT_DOUBLE_EQ(by_step.v()(0), 3.3125);
  EXPECT_EQ(by_step.episodes_learned(), 1);
}

TEST(McPrediction, DropsTruncatedEpisodes) {
  McPrediction mc(4, {.initial_value = 1.0});
  mdp::Episode ep = hand_episode();
  ep.terminated = false;
  ep.truncated = true;
  EXPECT_TRUE(mc.update_episode(ep).empty());
  for (int t = 0; t < ep.length(); ++t) EXPECT_EQ(mc.update(testing::step_of(ep, t)).count, 0);
  EXPECT_EQ(mc.episodes_dropped(), 2);
  EXPECT_EQ(mc.episodes_learned(), 0);
  EXPECT_EQ(mc.v(), Values::Constant(4, 1.0));
}

TEST(McPrediction, RejectsStepsThatDoNotContinueTheEpisode) {
  McPrediction mc(4);
  mc.update({0, 0, 0.0, 1, false, false});
  EXPECT_THROW(mc.update({2, 0, 0.0, 1, false, false}), std::logic_error);
  mc.begin_episode();
  EXPECT_NO_THROW(mc.update({2, 0, 0.0, 1, false, false}));
}

TEST(McPrediction, ApproachesTheTrueValuesOfTheRandomWalk) {
  // Sample averages of 4000 episodes (≈ 2000–4000 first visits per state, returns 0 or 1, so a
  // standard error below 0.011): the largest error over seeds 1..20 was 0.005–0.016 (first
  // visit) and 0.003–0.031 (every visit, whose returns within an episode are correlated).
  const mdp::FiniteMdp walk = mdp::random_walk();
  const mdp::TabularPolicy pi = mdp::TabularPolicy::uniform(walk);
  const Values exact = evaluate_policy_exact(walk, pi, 1.0);
  mdp::MdpEnvironment env(walk);
  McPrediction first(pi, {.visits = Visits::First});
  McPrediction every(pi, {.visits = Visits::Every});
  Rng rng = make_rng(1);
  run_episodes(env, first, rng, 4000);
  run_episodes(env, every, rng, 4000);
  for (State s = 1; s <= 5; ++s) EXPECT_NEAR(first.v()(s), s / 6.0, 0.03) << s;
  EXPECT_LT(testing::max_error(walk, every.v(), exact), 0.05);
}

TEST(McPrediction, ApproachesTheTrueValuesOfGridworld41) {
  // Example 4.1 (PROBLEMS.md): returns of the random policy from a state have a standard
  // deviation of about 10–14; 8000 episodes give each state ≥ 1300 first visits, a standard
  // error ≤ 0.4. Largest errors over seeds 1..20: 0.28–0.98 (first), 0.47–1.34 (every visit).
  const mdp::FiniteMdp grid = mdp::small_gridworld_4_1();
  const mdp::TabularPolicy pi = mdp::TabularPolicy::uniform(grid);
  const Values book =
      (Values(16) << 0, -14, -20, -22, -14, -18, -20, -20, -20, -20, -18, -14, -22, -20, -14, 0)
          .finished();
  mdp::MdpEnvironment env(grid);
  McPrediction first(pi, {.visits = Visits::First});
  McPrediction every(pi, {.visits = Visits::Every});
  Rng rng = make_rng(1);
  run_episodes(env, first, rng, 8000);
  run_episodes(env, every, rng, 8000);
  EXPECT_LT(testing::max_error(grid, first.v(), book), 1.5);
  EXPECT_LT(testing::max_error(grid, every.v(), book), 1.5);
}

TEST(McPrediction, RejectsBadOptionsAndInput) {
  EXPECT_THROW(McPrediction(3, {.alpha = 2.0}), InvalidOption);
  EXPECT_THROW(McPrediction(3, {.gamma = 1.5}), InvalidOption);
  EXPECT_THROW(McPrediction(-1), InvalidOption);
  McPrediction mc(3);
  mdp::Episode ep = hand_episode();
  ep.states[3] = 5;  // out of range for 3 states
  EXPECT_THROW(mc.update_episode(ep), std::invalid_argument);
  ep.states = {0, 1};
  EXPECT_THROW(mc.update_episode(ep), std::invalid_argument);  // 2 states, 4 rewards
}

}  // namespace
}  // namespace rl::tabular
