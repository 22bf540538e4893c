// Double Q-learning (S&B §6.7, eq. 6.10): hand-computed updates of either table, a fair coin,
// and the maximization-bias experiment of Example 6.7 / Figure 6.5.
#include "tabular/double_q_learning.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/maximization_bias.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/q_learning.hpp"

namespace rl::tabular {
namespace {

namespace mb = mdp::maximization_bias;

TEST(DoubleQLearning, UpdateByHandOfWhicheverTableTheCoinPicks) {
  // α = 0.5, γ = 1; Q1(1,·) = (5, 1), Q2(1,·) = (2, 7); transition (s=0, a=0, r=0, s′=1).
  //   Q1 updated: A* = argmax Q1(1,·) = 0, valued by Q2: target = 2, Q1(0,0) = 0.5·2 = 1.
  //   Q2 updated: A* = argmax Q2(1,·) = 1, valued by Q1: target = 1, Q2(0,0) = 0.5·1 = 0.5.
  // Plain Q-learning on either table would use its own max (5 or 7).
  bool saw_table[3] = {false, false, false};
  Rng rng = make_rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    DoubleQLearning agent(2, 2, {.alpha = 0.5, .gamma = 1.0});
    agent.set_q(1, 1, 0, 5.0);
    agent.set_q(1, 1, 1, 1.0);
    agent.set_q(2, 1, 0, 2.0);
    agent.set_q(2, 1, 1, 7.0);
    const Update u = agent.update({0, 0, 0.0, 1, false, false}, rng);
    ASSERT_TRUE(u.table == 1 || u.table == 2);
    saw_table[u.table] = true;
    if (u.table == 1) {
      EXPECT_EQ(u.kind, Target::DoubleQ1);
      EXPECT_EQ(u.next_action, 0);
      EXPECT_DOUBLE_EQ(u.target, 2.0);
      EXPECT_DOUBLE_EQ(agent.q1()(0, 0), 1.0);
      EXPECT_DOUBLE_EQ(agent.q2()(0, 0), 0.0);
      EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.5);  // (Q1 + Q2) / 2
    } else {
      EXPECT_EQ(u.kind, Target::DoubleQ2);
      EXPECT_EQ(u.next_action, 1);
      EXPECT_DOUBLE_EQ(u.target, 1.0);
      EXPECT_DOUBLE_EQ(agent.q2()(0, 0), 0.5);
      EXPECT_DOUBLE_EQ(agent.q1()(0, 0), 0.0);
    }
  }
  EXPECT_TRUE(saw_table[1]);  // P(one table 20 times) = 2·2^−20
  EXPECT_TRUE(saw_table[2]);
}

TEST(DoubleQLearning, TheCoinIsFair) {
  // 20,000 flips: 4 standard errors of a fair coin's frequency = 4·0.5/√20000 ≈ 0.014.
  DoubleQLearning agent(2, 1);
  Rng rng = make_rng(10);
  int first = 0;
  for (int i = 0; i < 20000; ++i)
    first += agent.update({0, 0, 0.0, 1, true, false}, rng).table == 1;
  EXPECT_NEAR(first / 20000.0, 0.5, 0.014);
}

TEST(DoubleQLearning, ActsGreedilyOnTheSumOfBothTables) {
  // Q1(0,·) = (3, 0), Q2(0,·) = (0, 4): the sum (3, 4) makes action 1 greedy though Q1 prefers 0.
  DoubleQLearning agent(1, 2, {.epsilon = 0.0});
  agent.set_q(1, 0, 0, 3.0);
  agent.set_q(2, 0, 1, 4.0);
  Rng rng = make_rng(1);
  EXPECT_EQ(agent.act(0, rng), 1);
}

// The fraction of runs that go left in A, per episode, for S&B's settings (α = ε = 0.1, γ = 1,
// 10 actions in B with rewards N(−0.1, 1)); run r uses the stream derive_seed(2024, r).
template <class Learner>
std::vector<double> left_fraction(int runs, int episodes) {
  std::vector<double> left(static_cast<std::size_t>(episodes), 0.0);
  for (int r = 0; r < runs; ++r) {
    mdp::MaximizationBiasEnv run_env;
    Learner agent(run_env, {.alpha = 0.1, .gamma = 1.0, .epsilon = 0.1});
    Rng rng = make_rng(2024, static_cast<std::uint64_t>(r));
    for (int e = 0; e < episodes; ++e) {
      run_episode_with(run_env, agent, rng, [&](const StepInfo& step) {
        if (step.transition.state == mb::kA && step.transition.action == mb::kLeft) {
          left[static_cast<std::size_t>(e)] += 1.0 / runs;
        }
      });
    }
  }
  return left;
}

TEST(DoubleQLearning, MaximizationBiasDoubleQGoesLeftFarLessOftenThanQLearning) {
  // After 100 episodes (the mean over episodes 91..100 of 1000 runs), Q-learning still goes left
  // about 47% of the time, Double Q about 8% (the best ε-greedy policy: ε/2 = 5%, Fig 6.5).
  // A run's 10-episode mean has standard deviation ≤ 0.5, so the mean over 1000 runs is within
  // ±0.05 (3 standard errors of 0.016) of its expectation; the bounds below leave that margin.
  const std::vector<double> q = left_fraction<QLearning>(1000, 100);
  const std::vector<double> double_q = left_fraction<DoubleQLearning>(1000, 100);
  double q_late = 0.0;
  double double_q_late = 0.0;
  for (int e = 90; e < 100; ++e) {
    q_late += q[static_cast<std::size_t>(e)] / 10.0;
    double_q_late += double_q[static_cast<std::size_t>(e)] / 10.0;
  }
  EXPECT_GT(q_late, 0.35);
  EXPECT_LT(double_q_late, 0.15);
  EXPECT_GT(double_q_late, 0.03);  // it still explores: ε/2 = 0.05 at best
  EXPECT_GT(q_late, 3.0 * double_q_late);
  // Early on both go left half the time (ties at Q = 0 and ε), and Q-learning's bias peaks above
  // 70% within the first 20 episodes (Fig 6.5).
  EXPECT_NEAR(q[0], 0.5, 0.05);
  double q_peak = 0.0;
  for (int e = 0; e < 20; ++e) q_peak = std::max(q_peak, q[static_cast<std::size_t>(e)]);
  EXPECT_GT(q_peak, 0.7);
}

TEST(DoubleQLearning, RejectsBadOptions) {
  EXPECT_THROW(DoubleQLearning(2, 2, {.alpha = 0.0}), InvalidOption);
  EXPECT_THROW(DoubleQLearning(2, 2, {.gamma = 1.1}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
