// Checks of exercise 01, from one update by hand to Figure 2.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "bandits/epsilon_greedy.hpp"
#include "bandits/experiment.hpp"
#include "exercises/01-sample-average/sample_average.hpp"
#include "exercises/01-sample-average/student_agent.hpp"
#include "exercises/support/exercise.hpp"

namespace rl::exercises {
namespace {

TEST(SampleAverage, TheFirstRewardIsTheEstimate) {
  EXPECT_DOUBLE_EQ(sample_average_update(0.0, 3.0, 1), 3.0)
      << hint("after one reward the sample average is that reward: with n = 1 the step 1/n is 1");
}

TEST(SampleAverage, TheStepSizeIsOneOverN) {
  // 2 + (5 − 2)/3 = 3, by hand.
  EXPECT_DOUBLE_EQ(sample_average_update(2.0, 5.0, 3), 3.0)
      << hint("Q + (1/n)(R − Q) with n = 3: the error R − Q is divided by n, not by n + 1");
}

TEST(SampleAverage, EqualsTheMeanOfTheRewards) {
  const std::vector<double> rewards = {1.0, 4.0, -2.0, 7.0, 0.5};
  double q = 123.0;  // Q_1 is forgotten after the first reward
  for (int n = 1; n <= static_cast<int>(rewards.size()); ++n) {
    q = sample_average_update(q, rewards[n - 1], n);
  }
  EXPECT_NEAR(q, std::accumulate(rewards.begin(), rewards.end(), 0.0) / 5.0, 1e-12)
      << hint("eq. 2.3 is the mean of the rewards so far, computed one reward at a time");
}

TEST(EpsilonGreedy, IsGreedyWhenEpsilonIsZero) {
  Rng rng = make_rng(1);
  const std::vector<double> q = {0.1, 0.5, 0.2, -1.0};
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(epsilon_greedy(q, 0.0, rng), 1)
        << hint("with epsilon = 0 the arm is always one of the largest estimates");
  }
}

// Frequencies of the arms over `draws` selections.
std::vector<double> frequencies(const std::vector<double>& q, double epsilon, int draws) {
  Rng rng = make_rng(7);
  std::vector<double> f(q.size(), 0.0);
  for (int i = 0; i < draws; ++i) {
    const int a = epsilon_greedy(q, epsilon, rng);
    if (a < 0 || a >= static_cast<int>(q.size())) {
      ADD_FAILURE() << "epsilon_greedy returned arm " << a << " of " << q.size()
                    << hint("arms are numbered 0 .. k − 1");
      return f;
    }
    f[a] += 1.0 / draws;
  }
  return f;
}

TEST(EpsilonGreedy, BreaksTiesAtRandom) {
  // 40,000 draws: each frequency has a standard deviation of sqrt(0.25 / 40000) = 0.0025, and
  // the tolerance of 0.015 is six of them.
  const std::vector<double> f = frequencies({1.0, 0.0, 1.0}, 0.0, 40'000);
  EXPECT_NEAR(f[0], 0.5, 0.015) << hint(
      "arms 0 and 2 tie for the largest estimate: each should be picked half of the time "
      "(rl::bandits::argmax_random_tie does this)");
  EXPECT_NEAR(f[2], 0.5, 0.015) << hint("the last of the tied arms must be picked too");
  EXPECT_EQ(f[1], 0.0) << hint("arm 1 is not greedy, and epsilon is 0");
}

TEST(EpsilonGreedy, ExploresWithProbabilityEpsilonOverAllArms) {
  // P(greedy arm) = 1 − ε + ε/k = 0.85 and P(other) = ε/k = 0.05 for ε = 0.2, k = 4. With
  // 100,000 draws the standard deviations are 0.0011 and 0.0007; the tolerance 0.006 is > 5 of
  // them.
  const std::vector<double> f = frequencies({0.0, 1.0, 0.0, 0.0}, 0.2, 100'000);
  EXPECT_NEAR(f[1], 0.85, 0.006) << hint(
      "the greedy arm is picked with probability 1 − ε + ε/k: the random arm is drawn from all "
      "k arms, the greedy one included");
  for (int a : {0, 2, 3}) {
    EXPECT_NEAR(f[a], 0.05, 0.006) << "arm " << a << hint("each other arm has probability ε/k");
  }
}

TEST(Figure2_2, TheAgentLearnsLikeTheBook) {
  // S&B Figure 2.2 on 2000 testbeds of 1000 steps: ε = 0.1 reaches an average reward of about
  // 1.4 and picks the optimal arm in about 80% of the runs by the end; greedy levels off near 1
  // (about a third optimal). The means over the last 100 steps have standard errors below 0.01,
  // so bands of ±0.08 are the book's reading, not the noise.
  const bandits::ExperimentResult r =
      bandits::run_experiment({}, {StudentEpsilonGreedy(10, 0.1), StudentEpsilonGreedy(10, 0.0)},
                              {.runs = 2000, .steps = 1000, .seed = 1});
  auto last100 = [](const std::vector<double>& v) {
    return std::accumulate(v.end() - 100, v.end(), 0.0) / 100.0;
  };
  EXPECT_NEAR(last100(r.agents[0].reward.mean), 1.4, 0.08)
      << hint("ε = 0.1 should reach about 1.4: check the update and the greedy choice");
  EXPECT_NEAR(last100(r.agents[0].optimal.mean), 0.8, 0.08)
      << hint("ε = 0.1 should pick the optimal arm about 80% of the time by step 1000");
  EXPECT_NEAR(last100(r.agents[1].reward.mean), 1.0, 0.1)
      << hint("greedy (ε = 0) gets stuck near an average reward of 1");
}

}  // namespace
}  // namespace rl::exercises
