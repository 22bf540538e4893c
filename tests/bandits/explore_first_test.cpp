#include "bandits/explore_first.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

TEST(ExploreFirst, PullsEachArmExactlyNTimesThenCommitsToTheBest) {
  // 4 arms, N = 3: the first 12 pulls visit every arm 3 times (round robin), whatever the
  // rewards; then the agent stays on the arm with the best sample average.
  ExploreFirst agent(4, {.pulls_per_arm = 3});
  Rng rng = make_rng(1);
  const std::vector<double> reward_of_arm = {0.1, 0.9, 0.4, 0.2};
  std::vector<int> count(4, 0);
  for (int t = 0; t < 12; ++t) {
    EXPECT_TRUE(agent.exploring());
    const int arm = agent.select(rng);
    EXPECT_EQ(arm, t % 4);
    ++count[arm];
    agent.update(arm, reward_of_arm[arm]);
  }
  EXPECT_EQ(count, (std::vector<int>{3, 3, 3, 3}));
  EXPECT_FALSE(agent.exploring());
  EXPECT_EQ(agent.committed_arm(), -1);
  for (int t = 0; t < 50; ++t) {
    const int arm = agent.select(rng);
    EXPECT_EQ(arm, 1);
    agent.update(arm, 0.0);  // even bad luck afterwards does not change the commitment
  }
  EXPECT_EQ(agent.committed_arm(), 1);
  EXPECT_EQ(agent.counts()[1], 53);
}

TEST(ExploreFirst, CommitmentTieIsBrokenAtRandomOnce) {
  // Arms 0 and 2 tie at the end of exploration: across fresh agents each is chosen about half
  // the time (400 agents: 200 ± 10 expected, ±60 is 6 SD); each agent then sticks to its choice.
  Rng rng = make_rng(2);
  int zero = 0;
  for (int trial = 0; trial < 400; ++trial) {
    ExploreFirst agent(3, {.pulls_per_arm = 1});
    agent.update(agent.select(rng), 1.0);
    agent.update(agent.select(rng), 0.0);
    agent.update(agent.select(rng), 1.0);
    const int first = agent.select(rng);
    ASSERT_TRUE(first == 0 || first == 2);
    for (int t = 0; t < 5; ++t) ASSERT_EQ(agent.select(rng), first);
    zero += first == 0 ? 1 : 0;
  }
  EXPECT_NEAR(zero, 200, 60);
}

TEST(ExploreFirst, ResetStartsExploringAgain) {
  ExploreFirst agent(2, {.pulls_per_arm = 1});
  Rng rng = make_rng(3);
  agent.update(agent.select(rng), 1.0);
  agent.update(agent.select(rng), 0.0);
  EXPECT_EQ(agent.select(rng), 0);
  agent.reset();
  EXPECT_TRUE(agent.exploring());
  EXPECT_EQ(agent.committed_arm(), -1);
  EXPECT_EQ(agent.counts(), (std::vector<int>{0, 0}));
  EXPECT_EQ(agent.name(), "explore-first N=1");
  EXPECT_THROW(ExploreFirst(2, {.pulls_per_arm = 0}), InvalidOption);
}

}  // namespace
}  // namespace rl::bandits
