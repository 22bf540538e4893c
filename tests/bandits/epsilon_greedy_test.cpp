#include "bandits/epsilon_greedy.hpp"

#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

TEST(EpsilonGreedy, SampleAverageByHand) {
  // Rewards 1, 3, 8 on one arm: averages 1, 2, 4 (eq. 2.1); step sizes 1, 1/2, 1/3 (eq. 2.3).
  EpsilonGreedy agent(3, {.epsilon = 0.1});
  ArmUpdate u = agent.update(2, 1.0);
  EXPECT_DOUBLE_EQ(u.old_estimate, 0.0);
  EXPECT_DOUBLE_EQ(u.new_estimate, 1.0);
  EXPECT_DOUBLE_EQ(u.step_size, 1.0);
  u = agent.update(2, 3.0);
  EXPECT_DOUBLE_EQ(u.new_estimate, 2.0);
  EXPECT_DOUBLE_EQ(u.step_size, 0.5);
  u = agent.update(2, 8.0);
  EXPECT_DOUBLE_EQ(u.old_estimate, 2.0);
  EXPECT_DOUBLE_EQ(u.new_estimate, 4.0);
  EXPECT_DOUBLE_EQ(u.step_size, 1.0 / 3.0);
  EXPECT_EQ(agent.counts(), (std::vector<int>{0, 0, 3}));
  EXPECT_EQ(agent.estimates()[0], 0.0);
  EXPECT_EQ(agent.steps(), 3);
}

TEST(EpsilonGreedy, IncrementalMeanEqualsBatchMean) {
  // Eq. 2.3 computes eq. 2.1 incrementally: after 1000 rewards Q equals their plain average.
  EpsilonGreedy agent(1, {.epsilon = 0.0});
  Rng rng = make_rng(9);
  std::vector<double> rewards;
  for (int i = 0; i < 1000; ++i) {
    rewards.push_back(uniform01(rng) * 10.0 - 3.0);
    agent.update(0, rewards.back());
  }
  const double batch = std::accumulate(rewards.begin(), rewards.end(), 0.0) / rewards.size();
  EXPECT_NEAR(agent.estimates()[0], batch, 1e-12);
}

TEST(EpsilonGreedy, ConstantStepIsTheExponentialRecencyWeightedAverage) {
  // Eq. 2.6: Q_{n+1} = (1−α)^n Q_1 + Σ_i α (1−α)^{n−i} R_i, here with Q_1 = 5 (optimistic).
  const double alpha = 0.1;
  const double q1 = 5.0;
  EpsilonGreedy agent(2, {.epsilon = 0.0, .alpha = alpha, .initial_value = q1});
  // By hand: 5 + 0.1 (0 − 5) = 4.5; 4.5 + 0.1 (1 − 4.5) = 4.15.
  EXPECT_DOUBLE_EQ(agent.update(0, 0.0).new_estimate, 4.5);
  EXPECT_DOUBLE_EQ(agent.update(0, 1.0).new_estimate, 4.15);
  const std::vector<double> more = {2.0, -1.0, 0.5, 3.0};
  for (double r : more) agent.update(0, r);
  const std::vector<double> all = {0.0, 1.0, 2.0, -1.0, 0.5, 3.0};
  const int n = static_cast<int>(all.size());
  double expected = std::pow(1 - alpha, n) * q1;
  for (int i = 1; i <= n; ++i) expected += alpha * std::pow(1 - alpha, n - i) * all[i - 1];
  EXPECT_NEAR(agent.estimates()[0], expected, 1e-12);
  EXPECT_EQ(agent.estimates()[1], q1);  // the untouched arm keeps its optimistic value
}

TEST(EpsilonGreedy, SelectionProbabilitiesByFrequency) {
  // After one reward of 1 on arm 3 the greedy arm is 3 (the others sit at 0). With ε = 0.1 and
  // k = 10, P(arm 3) = 1 − ε + ε/k = 0.91 and every other arm has ε/k = 0.01. 100 000 draws:
  // SE 0.0009 and 0.0003; tolerances are 5 SE.
  EpsilonGreedy agent(10, {.epsilon = 0.1});
  agent.update(3, 1.0);
  Rng rng = make_rng(10);
  std::vector<int> count(10, 0);
  const int n = 100000;
  for (int i = 0; i < n; ++i) ++count[agent.select(rng)];
  EXPECT_NEAR(count[3] / static_cast<double>(n), 0.91, 0.0045);
  for (int a = 0; a < 10; ++a) {
    if (a != 3) {
      EXPECT_NEAR(count[a] / static_cast<double>(n), 0.01, 0.0015) << "arm " << a;
    }
  }
}

TEST(EpsilonGreedy, GreedyBreaksInitialTiesUniformly) {
  // All Q_1 = 0: the first greedy choice is uniform over the 10 arms. Chi-square, 9 degrees of
  // freedom, 27.9 at p = 0.001 (a first-index arg-max gives 90 000).
  EpsilonGreedy agent(10, {.epsilon = 0.0});
  Rng rng = make_rng(11);
  std::vector<int> count(10, 0);
  for (int i = 0; i < 10000; ++i) ++count[agent.select(rng)];
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - 1000.0) * (c - 1000.0) / 1000.0;
  EXPECT_LT(chi2, 27.9);
}

TEST(EpsilonGreedy, SchedulesByHand) {
  EpsilonGreedy inverse(10,
                        {.epsilon = 0.5, .schedule = EpsilonDecay::InverseTime, .decay_steps = 10});
  EXPECT_DOUBLE_EQ(inverse.epsilon_at(5), 0.5);    // t ≤ τ: ε
  EXPECT_DOUBLE_EQ(inverse.epsilon_at(20), 0.25);  // ε τ / t
  EpsilonGreedy linear(10, {.epsilon = 0.4, .schedule = EpsilonDecay::Linear, .decay_steps = 100});
  EXPECT_DOUBLE_EQ(linear.epsilon_at(1), 0.4);
  EXPECT_DOUBLE_EQ(linear.epsilon_at(51), 0.2);
  EXPECT_DOUBLE_EQ(linear.epsilon_at(101), 0.0);
  EXPECT_DOUBLE_EQ(linear.epsilon_at(5000), 0.0);
  EpsilonGreedy notes(10, {.epsilon = 1.0, .schedule = EpsilonDecay::CourseNotes});
  // (K ln t / t)^(1/3) with K = 10: t = 100 gives (10 · 4.60517 / 100)^(1/3) = 0.772233;
  // t = 2 gives (10 · 0.693 / 2)^(1/3) > 1, capped at 1; t = 1 gives ln 1 = 0.
  EXPECT_NEAR(notes.epsilon_at(100), 0.7722334, 1e-6);
  EXPECT_DOUBLE_EQ(notes.epsilon_at(2), 1.0);
  EXPECT_DOUBLE_EQ(notes.epsilon_at(1), 0.0);
  EpsilonGreedy constant(10, {.epsilon = 0.1});
  EXPECT_DOUBLE_EQ(constant.epsilon_at(1000000), 0.1);
}

TEST(EpsilonGreedy, ResetRestoresTheStart) {
  EpsilonGreedy agent(2, {.epsilon = 0.1, .initial_value = 2.0});
  agent.update(0, 10.0);
  agent.reset();
  EXPECT_EQ(agent.estimates(), (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(agent.counts(), (std::vector<int>{0, 0}));
  EXPECT_EQ(agent.steps(), 0);
}

TEST(EpsilonGreedy, NamesAndValidation) {
  EXPECT_EQ(EpsilonGreedy(10, {.epsilon = 0.0}).name(), "greedy");
  EXPECT_EQ(EpsilonGreedy(10, {.epsilon = 0.1}).name(), "eps-greedy 0.1");
  EXPECT_EQ(EpsilonGreedy(10, {.epsilon = 1.0}).name(), "uniform");
  EXPECT_EQ(EpsilonGreedy(10, {.epsilon = 0.0, .alpha = 0.1, .initial_value = 5}).name(),
            "greedy Q1=5 alpha=0.1");
  EXPECT_THROW(EpsilonGreedy(10, {.epsilon = 1.5}), InvalidOption);
  EXPECT_THROW(EpsilonGreedy(10, {.epsilon = -0.1}), InvalidOption);
  EXPECT_THROW(EpsilonGreedy(10, {.alpha = 2.0}), InvalidOption);
  EXPECT_THROW(EpsilonGreedy(0, {}), InvalidOption);
  EXPECT_THROW(EpsilonGreedy(10, {.decay_steps = 0}), InvalidOption);
  try {
    EpsilonGreedy(10, {.epsilon = 1.5});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_STREQ(e.what(), "EpsilonGreedyOptions.epsilon = 1.5: allowed: a probability in [0, 1]");
  }
  EpsilonGreedy agent(3, {});
  EXPECT_THROW(agent.update(3, 1.0), std::out_of_range);
  EXPECT_THROW(agent.update(-1, 1.0), std::out_of_range);
}

}  // namespace
}  // namespace rl::bandits
