#include "tabular/policy_improvement.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"

namespace rl::tabular {
namespace {

using mdp::TabularPolicy;
using ::testing::ElementsAre;

TEST(ActionValues, ByHandOnTwoStates) {
  // q(0, stay) = 1 + γ v(0) = 1 + 0.5·4 = 3;  q(0, go) = 2 + γ·0 = 2 (terminal successor).
  const auto mdp = testing::two_state_model();
  Values v(2);
  v << 4.0, 100.0;  // v(terminal) is taken as 0 whatever the vector holds
  const ActionValues q = action_values(mdp, v, 0.5);
  EXPECT_DOUBLE_EQ(q(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(q(0, 1), 2.0);
  EXPECT_TRUE(std::isinf(q(1, 0)) && q(1, 0) < 0);  // terminal: no actions
}

TEST(ActionValues, Gridworld41FromTheBookValues) {
  // From (1,1) (state 5) under v_π of Fig 4.1: up → (0,1) = −14, left → (1,0) = −14,
  // down → (2,1) = −20, right → (1,2) = −20; each plus the −1 step.
  const auto mdp = mdp::small_gridworld_4_1();
  const Values v = Eigen::Map<const Eigen::VectorXd>(testing::kGridworld41RandomValues.data(), 16);
  const ActionValues q = action_values(mdp, v, 1.0);
  EXPECT_DOUBLE_EQ(q(5, 0), -15.0);  // up
  EXPECT_DOUBLE_EQ(q(5, 1), -21.0);  // down
  EXPECT_DOUBLE_EQ(q(5, 2), -15.0);  // left
  EXPECT_DOUBLE_EQ(q(5, 3), -21.0);  // right
}

TEST(GreedyPolicy, KeepsEveryTiedActionWithAnEqualShare) {
  // Fig 4.1 (k = ∞, right column): (1,1) has two greedy actions, up and left; (0,1) only left;
  // (0,3) and (1,2) down and left. Each tie gets an equal share of the probability.
  const auto mdp = mdp::small_gridworld_4_1();
  const Values v = Eigen::Map<const Eigen::VectorXd>(testing::kGridworld41RandomValues.data(), 16);
  const GreedyPolicy g = improve_policy(mdp, v, 1.0);
  EXPECT_THAT(g.actions[5], ElementsAre(0, 2));  // up, left
  EXPECT_DOUBLE_EQ(g.policy.prob(5, 0), 0.5);
  EXPECT_DOUBLE_EQ(g.policy.prob(5, 2), 0.5);
  EXPECT_DOUBLE_EQ(g.policy.prob(5, 1), 0.0);
  EXPECT_THAT(g.actions[1], ElementsAre(2));     // (0,1): left into the terminal
  EXPECT_THAT(g.actions[3], ElementsAre(1, 2));  // (0,3): down and left to −20
  EXPECT_THAT(g.actions[6], ElementsAre(1, 2));  // (1,2): down and left to −18
  EXPECT_TRUE(g.actions[0].empty());             // terminal
  EXPECT_NO_THROW(g.policy.validate(mdp));
}

TEST(GreedyPolicy, TieToleranceIsRelativeForLargeValues) {
  const auto mdp = testing::two_state_model();
  ActionValues q = ActionValues::Zero(2, 2);
  q(0, 0) = 1000.0;
  q(0, 1) = 1000.0 - 5e-7;  // within 1e-9 · 1000 = 1e-6: tied
  EXPECT_THAT(greedy_policy(mdp, q, 1e-9).actions[0], ElementsAre(0, 1));
  q(0, 1) = 1000.0 - 2e-6;  // beyond: only action 0
  EXPECT_THAT(greedy_policy(mdp, q, 1e-9).actions[0], ElementsAre(0));
  q(0, 0) = 0.5;
  q(0, 1) = 0.5 - 5e-10;  // small values: absolute tolerance 1e-9
  EXPECT_THAT(greedy_policy(mdp, q, 1e-9).actions[0], ElementsAre(0, 1));
  EXPECT_THAT(greedy_policy(mdp, q, 0.0).actions[0], ElementsAre(0));
  EXPECT_THROW(greedy_policy(mdp, q, -1.0), InvalidOption);
  EXPECT_THROW(greedy_policy(mdp, ActionValues::Zero(3, 2)), InvalidModel);
}

TEST(PolicyStable, SwitchingBetweenTiedActionsIsNotAChange) {
  const auto mdp = mdp::small_gridworld_4_1();
  const Values v = Eigen::Map<const Eigen::VectorXd>(testing::kGridworld41RandomValues.data(), 16);
  const GreedyPolicy g = improve_policy(mdp, v, 1.0);
  // The greedy policy itself, and any deterministic choice among its ties, is stable.
  EXPECT_TRUE(is_policy_stable(mdp, g.policy, g.actions));
  std::vector<Action> first(16, 0), last(16, 0);
  for (State s = 0; s < 16; ++s) {
    if (g.actions[s].empty()) continue;
    first[static_cast<std::size_t>(s)] = g.actions[s].front();
    last[static_cast<std::size_t>(s)] = g.actions[s].back();
  }
  EXPECT_TRUE(is_policy_stable(mdp, TabularPolicy::deterministic(mdp, first), g.actions));
  EXPECT_TRUE(is_policy_stable(mdp, TabularPolicy::deterministic(mdp, last), g.actions));
  // The random policy takes non-greedy actions in all 14 non-terminal states.
  EXPECT_EQ(count_changed_states(mdp, TabularPolicy::uniform(mdp), g.actions), 14);
  // One non-greedy action: one changed state.
  std::vector<Action> one_bad = first;
  one_bad[5] = 1;  // down from (1,1)
  EXPECT_EQ(count_changed_states(mdp, TabularPolicy::deterministic(mdp, one_bad), g.actions), 1);
}

TEST(IsGreedyFor, ByHandOnTheBookValues) {
  // Figure 4.1: w.r.t. v_random of Example 4.1 the greedy actions of (1,1) are up and left.
  const auto mdp = mdp::small_gridworld_4_1();
  const Values v = Eigen::Map<const Eigen::VectorXd>(testing::kGridworld41RandomValues.data(), 16);
  EXPECT_FALSE(is_greedy_for(mdp, TabularPolicy::uniform(mdp), v, 1.0));
  // One greedy action per state, read off the table by hand: the neighbour (or, off the grid,
  // the state itself) with the largest v_random; the terminal corners' entries are ignored.
  const std::vector<Action> greedy_choice = {0, 2, 2, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 3, 3, 0};
  EXPECT_TRUE(is_greedy_for(mdp, TabularPolicy::deterministic(mdp, greedy_choice), v, 1.0));
  std::vector<Action> one_bad = greedy_choice;
  one_bad[5] = 1;  // down from (1,1): q = −1 + v(2,1) = −21 < −15
  EXPECT_FALSE(is_greedy_for(mdp, TabularPolicy::deterministic(mdp, one_bad), v, 1.0));
}

TEST(IsGreedyFor, AgreesWithCountingChangedStates) {
  // The shortcut must give the answer of the plain route: improve, then count changed states.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto mdp = testing::random_test_mdp(30, 3, seed, 2);
    Rng rng = make_rng(seed + 100);
    Values v(30);
    for (int s = 0; s < 30; ++s) v[s] = std::round(4.0 * uniform01(rng));  // many ties
    const GreedyPolicy g = improve_policy(mdp, v, 0.9);
    std::vector<Action> first(30, 0);
    for (State s = 0; s < 30; ++s) {
      if (!g.actions[s].empty()) first[static_cast<std::size_t>(s)] = g.actions[s].front();
    }
    for (const TabularPolicy& pi : {TabularPolicy::uniform(mdp), testing::random_policy(mdp, seed),
                                    g.policy, TabularPolicy::deterministic(mdp, first)}) {
      EXPECT_EQ(is_greedy_for(mdp, pi, v, 0.9), count_changed_states(mdp, pi, g.actions) == 0);
    }
    EXPECT_TRUE(is_greedy_for(mdp, g.policy, v, 0.9));
  }
}

}  // namespace
}  // namespace rl::tabular
