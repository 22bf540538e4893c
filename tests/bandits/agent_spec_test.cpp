#include "bandits/agent_spec.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace rl::bandits {
namespace {

TEST(AgentSpec, ParsesEveryForm) {
  const std::vector<Agent> agents = parse_agents(
      "greedy, uniform,eps:0.1,eps:0.1@0.1,eps-1/t:0.5,eps-linear:0.2,eps-notes,eps-notes:0.5,"
      "optimistic:5,etc:50,ucb:2,ucb1,gradient:0.1,gradient-nb:0.4,softmax:0.2,softmax:0.2@0.1,"
      "ts-beta,ts-gauss",
      10, 1000);
  std::vector<std::string> names;
  for (const Agent& a : agents) names.push_back(name(a));
  const std::vector<std::string> expected = {"greedy",
                                             "uniform",
                                             "eps-greedy 0.1",
                                             "eps-greedy 0.1 alpha=0.1",
                                             "eps-greedy 0.5 1/t tau=10",
                                             "eps-greedy 0.2 linear tau=1000",
                                             "eps-greedy (K ln t/t)^1/3",
                                             "eps-greedy 0.5(K ln t/t)^1/3",
                                             "greedy Q1=5 alpha=0.1",
                                             "explore-first N=50",
                                             "UCB c=2",
                                             "UCB1",
                                             "gradient alpha=0.1",
                                             "gradient alpha=0.4 no baseline",
                                             "softmax tau=0.2",
                                             "softmax tau=0.2 alpha=0.1",
                                             "Thompson Beta(1,1)",
                                             "Thompson Gaussian"};
  EXPECT_EQ(names, expected);
  for (const Agent& a : agents) EXPECT_EQ(arms(a), 10);
}

TEST(AgentSpec, BadItemsNameTheItemAndTheForms) {
  EXPECT_THROW(parse_agents("eps:0.1,,ucb:2", 10, 100), InvalidOption);
  EXPECT_THROW(parse_agent("eps", 10, 100), InvalidOption);
  EXPECT_THROW(parse_agent("etc:2.5", 10, 100), InvalidOption);
  EXPECT_THROW(parse_agent("ucb1:3", 10, 100), InvalidOption);
  EXPECT_THROW(parse_agent("ucb:x", 10, 100), InvalidOption);
  EXPECT_THROW(parse_agent("ucb:2@0.1", 10, 100), InvalidOption);
  try {
    parse_agent("eps:1.5", 10, 100);
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_STREQ(
        e.what(),
        "agent 'eps:1.5': EpsilonGreedyOptions.epsilon = 1.5: allowed: a probability in [0, 1]");
  }
  try {
    parse_agent("bogus:1", 10, 100);
    FAIL();
  } catch (const InvalidOption& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown agent 'bogus'"), std::string::npos) << what;
    EXPECT_NE(what.find("ucb:C"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rl::bandits
