// n-step TD prediction (S&B §7.1, eq. 7.2): updates by hand (terminated and truncated episodes),
// n = 1 equal to TD(0) and n ≥ T equal to constant-α every-visit Monte Carlo, exactly.
#include "tabular/n_step_td.hpp"

#include <algorithm>
#include <stdexcept>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/random_walk.hpp"
#include "prediction_test_util.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/mc_prediction.hpp"
#include "tabular/td_zero.hpp"

namespace rl::tabular {
namespace {

// n = 2, γ = 0.5, α = 0.5, V = 1 everywhere; the episode 1 → 2 → 3 → 4 with rewards 1, 2, 4.
NStepTd hand_learner() {
  return NStepTd(5, {.n = 2, .alpha = 0.5, .gamma = 0.5, .initial_value = 1.0});
}

TEST(NStepTd, TerminatedEpisodeByHand) {
  NStepTd td = hand_learner();
  EXPECT_EQ(td.update({1, 0, 1.0, 2, false, false}).count, 0);  // t = 0: nothing yet
  // t = 1, τ = 0: G = 1 + 0.5·2 + 0.25·V(3) = 2.25, V(1) = 1 + 0.5·1.25 = 1.625.
  const Update u = td.update({2, 0, 2.0, 3, false, false});
  EXPECT_EQ(u.count, 1);
  EXPECT_EQ(u.state, 1);
  EXPECT_EQ(u.kind, Target::StateValue);
  EXPECT_DOUBLE_EQ(u.reward, 2.0);  // R_1 + γ R_2
  EXPECT_DOUBLE_EQ(u.discount, 0.25);
  EXPECT_EQ(u.next, 3);
  EXPECT_DOUBLE_EQ(u.bootstrap, 1.0);
  EXPECT_DOUBLE_EQ(u.target, 2.25);
  EXPECT_DOUBLE_EQ(u.new_value, 1.625);
  // t = 2 ends the episode: τ = 1, G = 2 + 0.5·4 = 4, V(2) = 1 + 0.5·3 = 2.5; τ = 2, G = 4,
  // V(3) = 2.5.
  const Update end = td.update({3, 0, 4.0, 4, true, false});
  EXPECT_EQ(end.count, 2);
  ASSERT_EQ(td.last_updates().size(), 2u);
  EXPECT_EQ(td.last_updates()[0].kind, Target::Return);
  EXPECT_DOUBLE_EQ(td.last_updates()[0].target, 4.0);
  EXPECT_EQ(td.last_updates()[1].kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(td.v()(1), 1.625);
  EXPECT_DOUBLE_EQ(td.v()(2), 2.5);
  EXPECT_DOUBLE_EQ(td.v()(3), 2.5);
  EXPECT_DOUBLE_EQ(td.v()(4), 1.0);
}

TEST(NStepTd, TruncatedEpisodeBootstrapsFromTheLastState) {
  NStepTd td = hand_learner();
  td.update({1, 0, 1.0, 2, false, false});
  td.update({2, 0, 2.0, 3, false, false});
  // Cut at S_3 = 4 (V = 1): τ = 1, G = 2 + 0.5·4 + 0.25·1 = 4.25, V(2) = 1 + 0.5·3.25 = 2.625;
  // τ = 2, G = 4 + 0.5·1 = 4.5, V(3) = 1 + 0.5·3.5 = 2.75.
  EXPECT_EQ(td.update({3, 0, 4.0, 4, false, true}).count, 2);
  EXPECT_DOUBLE_EQ(td.v()(2), 2.625);
  EXPECT_DOUBLE_EQ(td.v()(3), 2.75);
  // The next episode starts afresh.
  EXPECT_EQ(td.update({4, 0, 0.0, 3, false, false}).count, 0);
}

TEST(NStepTd, OneStepEqualsTdZeroExactly) {
  // Same episodes, same order: identical numbers (not just close) at every step.
  for (const bool grid : {false, true}) {
    const mdp::FiniteMdp mdp = grid ? mdp::small_gridworld_4_1() : mdp::random_walk_19();
    const std::vector<mdp::Episode> episodes = testing::random_policy_episodes(mdp, 50, 11, 500);
    NStepTd n_step(mdp.num_states(), {.n = 1, .alpha = 0.1, .gamma = 0.9, .initial_value = 0.3});
    TdZero td(mdp.num_states(), {.alpha = 0.1, .gamma = 0.9, .initial_value = 0.3});
    for (const mdp::Episode& ep : episodes) {
      for (int t = 0; t < ep.length(); ++t) {
        const Update a = n_step.update(testing::step_of(ep, t));
        const Update b = td.update(testing::step_of(ep, t));
        ASSERT_EQ(a.count, 1);
        ASSERT_EQ(a.target, b.target);
        ASSERT_EQ(a.new_value, b.new_value);
      }
      ASSERT_TRUE(n_step.v() == td.v());
    }
  }
}

TEST(NStepTd, LongerThanTheEpisodeEqualsConstantAlphaMonteCarloExactly) {
  // The gridworld's random-policy episodes revisit states, so every-visit and time order matter.
  const mdp::FiniteMdp grid = mdp::small_gridworld_4_1();
  const std::vector<mdp::Episode> episodes = testing::random_policy_episodes(grid, 50, 12);
  int longest = 0;
  for (const mdp::Episode& ep : episodes) {
    ASSERT_TRUE(ep.terminated);
    longest = std::max(longest, ep.length());
  }
  for (const int n : {longest, 2 * longest}) {
    NStepTd n_step(grid.num_states(), {.n = n, .alpha = 0.1, .gamma = 0.9});
    McPrediction mc(grid.num_states(), {.visits = Visits::Every, .alpha = 0.1, .gamma = 0.9});
    for (const mdp::Episode& ep : episodes) {
      for (int t = 0; t < ep.length(); ++t) n_step.update(testing::step_of(ep, t));
      mc.update_episode(ep);
      ASSERT_TRUE(n_step.v() == mc.v()) << "n = " << n;
    }
  }
}

TEST(NStepTd, ApproachesTheTrueValuesOfThe19StateWalk) {
  // v(i) = i/10 − 1. n = 4, α = 0.01: the largest error over the 19 states after 5000 episodes
  // was at most 0.123 over seeds 1..20 (from 0.9 at the start).
  const mdp::FiniteMdp walk = mdp::random_walk_19();
  mdp::MdpEnvironment env(walk);
  NStepTd td(mdp::TabularPolicy::uniform(walk), {.n = 4, .alpha = 0.01});
  Rng rng = make_rng(1);
  run_episodes(env, td, rng, 5000);
  for (State s = 1; s <= 19; ++s) EXPECT_NEAR(td.v()(s), s / 10.0 - 1.0, 0.2) << s;
}

TEST(NStepTd, RejectsBadOptionsAndSteps) {
  EXPECT_THROW(NStepTd(3, {.n = 0}), InvalidOption);
  EXPECT_THROW(NStepTd(3, {.n = NStepTd::kMaxN + 1}), InvalidOption);
  EXPECT_THROW(NStepTd(3, {.alpha = -1.0}), InvalidOption);
  EXPECT_THROW(NStepTd(3, {.gamma = 2.0}), InvalidOption);
  NStepTd td(3);
  td.update({0, 0, 0.0, 1, false, false});
  EXPECT_THROW(td.update({2, 0, 0.0, 1, false, false}), std::logic_error);
  EXPECT_THROW(td.update({1, 0, 0.0, 7, false, false}), std::invalid_argument);
}

}  // namespace
}  // namespace rl::tabular
