// Behaviour cloning: exact counts on hand-made demonstrations, the expert's actions where it acted,
// the documented uniform fallback where it did not.
#include "tabular/behaviour_cloning.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "tabular/irl_problem.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

using ::testing::HasSubstr;

constexpr Action kUp = 0, kDown = 1, kLeft = 2, kRight = 3;

TEST(BehaviourCloning, CountsByHand) {
  const FeatureGridworld world = feature_gridworld();
  // Through (3,1) = 31 three times: up, up, left. (2,1) = 21 once: up.
  const std::vector<Demonstration> demos = {Demonstration{{31, 21, 11}, {kUp, kUp}},
                                            Demonstration{{31, 21}, {kUp}},
                                            Demonstration{{31, 30}, {kLeft}}};
  const BehaviourCloning bc = behaviour_cloning(world.mdp, demos);
  EXPECT_EQ(bc.counts(31, kUp), 2.0);
  EXPECT_EQ(bc.counts(31, kLeft), 1.0);
  EXPECT_NEAR(bc.policy.prob(31, kUp), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(bc.policy.prob(31, kLeft), 1.0 / 3.0, 1e-15);
  EXPECT_EQ(bc.policy.prob(31, kDown), 0.0);
  EXPECT_EQ(bc.policy.prob(21, kUp), 1.0);
  EXPECT_EQ(bc.acted_states, 2);  // 31 and 21; the last states 11 and 30 take no action
  EXPECT_TRUE(bc.acted[31]);
  EXPECT_FALSE(bc.acted[11]);
  // Unvisited and last states: uniform over the four moves.
  for (const State s : {11, 30, 99}) {
    for (const Action a : {kUp, kDown, kLeft, kRight}) EXPECT_EQ(bc.policy.prob(s, a), 0.25);
  }
  bc.policy.validate(world.mdp);

  // With a pseudo-count c = 1: (n(s,a) + 1) / (n(s) + 4).
  const BehaviourCloning smooth = behaviour_cloning(world.mdp, demos, {.pseudo_count = 1.0});
  EXPECT_NEAR(smooth.policy.prob(31, kUp), 3.0 / 7.0, 1e-15);
  EXPECT_NEAR(smooth.policy.prob(31, kRight), 1.0 / 7.0, 1e-15);
  EXPECT_NEAR(smooth.policy.prob(99, kRight), 0.25, 1e-15);
}

// Cloning the gridworld's expert: where the demonstrations act, the clone takes only the
// expert's optimal actions; at (9,9), where they never go, it is the uniform random walk.
TEST(BehaviourCloning, CopiesTheExpertWhereItActedAndFallsBackElsewhere) {
  const FeatureGridworld world = feature_gridworld();
  const ValueIterationResult expert = value_iteration(
      state_reward_mdp(world.mdp, world.features * world.true_theta), {.gamma = 1.0});
  Rng rng(11);
  const std::vector<Demonstration> demos =
      sample_demonstrations(world.mdp, expert.policy, world.demo_starts, 50, 30, rng);
  const BehaviourCloning bc = behaviour_cloning(world.mdp, demos);
  int acted = 0;
  for (State s = 0; s < world.mdp.num_states(); ++s) {
    if (!bc.acted[static_cast<std::size_t>(s)]) continue;
    ++acted;
    for (const Action a : world.mdp.legal_actions(s)) {
      if (bc.policy.prob(s, a) > 0.0) {
        EXPECT_TRUE(expert.optimal_actions.contains(s, a)) << world.mdp.state_name(s);
      }
    }
  }
  EXPECT_EQ(acted, bc.acted_states);
  EXPECT_GE(acted, 25);     // at least every start
  const State corner = 99;  // (9,9)
  ASSERT_FALSE(bc.acted[corner]);
  for (const Action a : world.mdp.legal_actions(corner)) EXPECT_EQ(bc.policy.prob(corner, a), 0.25);
}

TEST(BehaviourCloning, RejectsBadOptionsAndDemonstrations) {
  const FeatureGridworld world = feature_gridworld();
  const std::vector<Demonstration> ok = {Demonstration{{31, 21}, {kUp}}};
  EXPECT_THROW(behaviour_cloning(world.mdp, ok, {.pseudo_count = -1.0}), InvalidOption);
  try {
    behaviour_cloning(world.mdp, ok, {.pseudo_count = -1.0});
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("BehaviourCloningOptions.pseudo_count = -1: allowed: [0, 1e9]"));
  }
  EXPECT_THROW(behaviour_cloning(world.mdp, {}), InvalidOption);
  // (3,1) up is (2,1), not (1,1).
  EXPECT_THROW(behaviour_cloning(world.mdp, std::vector{Demonstration{{31, 11}, {kUp}}}),
               InvalidModel);
  EXPECT_THROW(behaviour_cloning(world.mdp, std::vector{Demonstration{{31, 21}, {}}}),
               InvalidModel);
  EXPECT_THROW(behaviour_cloning(world.mdp, std::vector{Demonstration{{31, 100}, {kUp}}}),
               InvalidModel);
}

}  // namespace
}  // namespace rl::tabular
