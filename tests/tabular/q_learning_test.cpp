// Q-learning (S&B eq. 6.8): a hand-computed update, convergence to q* with 1/N step sizes,
// option checks.
#include "tabular/q_learning.hpp"

#include <gtest/gtest.h>

#include "control_test_models.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/q_value_iteration.hpp"

namespace rl::tabular {
namespace {

TEST(QLearning, UpdateByHand) {
  // α = 0.5, γ = 0.9, Q(1,·) = (2, 4).
  QLearning agent(3, 2, {.alpha = 0.5, .gamma = 0.9});
  agent.set_q(1, 0, 2.0);
  agent.set_q(1, 1, 4.0);
  // (s=0, a=1, r=1, s′=1): target = 1 + 0.9·max(2, 4) = 4.6, δ = 4.6, Q(0,1) = 0 + 0.5·4.6 = 2.3
  const Update u = agent.update({0, 1, 1.0, 1, false, false});
  EXPECT_EQ(u.kind, Target::Max);
  EXPECT_DOUBLE_EQ(u.old_value, 0.0);
  EXPECT_DOUBLE_EQ(u.bootstrap, 4.0);
  EXPECT_DOUBLE_EQ(u.target, 4.6);
  EXPECT_DOUBLE_EQ(u.td_error, 4.6);
  EXPECT_DOUBLE_EQ(u.new_value, 2.3);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 2.3);
  EXPECT_EQ(u.count, 1);
  // (s=1, a=0, r=−1, terminal): target = −1, δ = −1 − 2 = −3, Q(1,0) = 2 + 0.5·(−3) = 0.5
  const Update end = agent.update({1, 0, -1.0, 2, true, false});
  EXPECT_EQ(end.kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(end.target, -1.0);
  EXPECT_DOUBLE_EQ(end.td_error, -3.0);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 0.5);
  EXPECT_EQ(agent.episodes_done(), 0);  // until the caller ends the episode
  agent.end_episode();
  EXPECT_EQ(agent.episodes_done(), 1);
}

TEST(QLearning, TruncatedTransitionsStillBootstrap) {
  // A time limit is not a terminal state: target = 0 + 1·max Q(1,·) = 3, Q(0,0) = 0.5·3 = 1.5.
  QLearning agent(2, 2, {.alpha = 0.5});
  agent.set_q(1, 1, 3.0);
  const Update u = agent.update({0, 0, 0.0, 1, false, true});
  EXPECT_DOUBLE_EQ(u.target, 3.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 1.5);
}

TEST(QLearning, InverseCountStepSizeAveragesTheTargets) {
  // With α = 1/N the entry is the mean of its targets: 3, then (3 + 5) / 2 = 4, then 13/3.
  QLearning agent(2, 1, {.alpha = StepSize::inverse_count()});
  EXPECT_DOUBLE_EQ(agent.update({0, 0, 3.0, 1, true, false}).new_value, 3.0);
  EXPECT_DOUBLE_EQ(agent.update({0, 0, 5.0, 1, true, false}).new_value, 4.0);
  const Update u = agent.update({0, 0, 5.0, 1, true, false});
  EXPECT_DOUBLE_EQ(u.alpha, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(u.new_value, 13.0 / 3.0);
}

TEST(QLearning, ConvergesToQStarWithDecayingStepSizes) {
  // q* from Q-value iteration (the DP module); Q-learning with α = 1/N(s,a) and a constant
  // ε = 0.5 behaviour policy (off-policy: any exploration that keeps trying every pair will do).
  // Over seeds 1..5 the largest error was 0.07–0.24 after 2,000 episodes and 0.001–0.006 after
  // 200,000; the tolerance 0.02 is three times the worst of those, and the error must also have
  // shrunk at least tenfold, so a learner that stalls fails.
  const mdp::FiniteMdp mdp = testing::small_deterministic_mdp();
  const QValueIterationResult exact = q_value_iteration(mdp, {.gamma = 0.9, .theta = 1e-12});
  ASSERT_TRUE(exact.converged);
  EXPECT_NEAR(exact.q(0, 0), 4.95, 1e-9);  // by hand, see control_test_models.hpp
  EXPECT_NEAR(exact.q(2, 1), 5.35, 1e-9);
  mdp::MdpEnvironment env(mdp);
  QLearning agent(env, {.alpha = StepSize::inverse_count(), .gamma = 0.9, .epsilon = 0.5});
  Rng rng = make_rng(4);
  run_episodes(env, agent, rng, 2000);
  const double early = testing::max_error(mdp, agent.q(), exact.q);
  run_episodes(env, agent, rng, 198000);
  const double late = testing::max_error(mdp, agent.q(), exact.q);
  EXPECT_LT(late, 0.02);
  EXPECT_LT(late, early / 10.0);
}

// Three actions; state 0 allows only {0, 2}, state 1 only {1}; state 2 is terminal.
mdp::FiniteMdp partly_legal_mdp() {
  mdp::MdpBuilder b(3, 3);
  b.add_transition(0, 0, 1.0, 1, 1.0);
  b.add_transition(0, 2, 1.0, 1, 0.0);
  b.add_transition(1, 1, 1.0, 2, 0.0);
  b.set_terminal(2).set_start(0);
  return b.build();
}

TEST(QLearning, ActsOnlyWithLegalActions) {
  // Every illegal entry is set far above the legal ones, so acting or bootstrapping over all
  // columns would pick it.
  const mdp::FiniteMdp mdp = partly_legal_mdp();
  mdp::MdpEnvironment env(mdp);
  auto poisoned = [&](double epsilon) {
    QLearning agent(env, {.alpha = 0.5, .gamma = 0.9, .epsilon = epsilon, .initial_q = 10.0});
    agent.set_q(0, 1, 100.0);  // illegal in 0
    agent.set_q(1, 0, 100.0);  // illegal in 1
    agent.set_q(1, 2, 100.0);  // illegal in 1
    agent.set_q(1, 1, 3.0);    // the only legal action of 1
    return agent;
  };
  Rng rng = make_rng(1);
  // ε = 1: uniform over the legal actions {0, 2} of state 0, always 1 in state 1.
  const QLearning random = poisoned(1.0);
  int zeros = 0, twos = 0;
  for (int i = 0; i < 200; ++i) {
    const Action a = random.act(0, rng);
    ASSERT_TRUE(a == 0 || a == 2) << a;
    (a == 0 ? zeros : twos) += 1;
    ASSERT_EQ(random.act(1, rng), 1);
  }
  EXPECT_GT(zeros, 50);  // Binomial(200, 1/2): 50 is 7 standard deviations below the mean
  EXPECT_GT(twos, 50);
  // ε = 0, Q(0,·) = (10, 100, 20): greedy over the legal actions is 2; in state 1 it is 1.
  QLearning greedy = poisoned(0.0);
  greedy.set_q(0, 2, 20.0);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(greedy.act(0, rng), 2);
    EXPECT_EQ(greedy.act(1, rng), 1);
  }
  // The max of eq. 6.8 is over the legal actions of S′ = 1 only: target = 1 + 0.9·3 = 3.7,
  // δ = 3.7 − 10 = −6.3, Q(0,0) = 10 + 0.5·(−6.3) = 6.85 (over all columns it would be 91).
  const Update u = greedy.update({0, 0, 1.0, 1, false, false});
  EXPECT_DOUBLE_EQ(u.bootstrap, 3.0);
  EXPECT_DOUBLE_EQ(u.target, 3.7);
  EXPECT_DOUBLE_EQ(greedy.q()(0, 0), 6.85);
}

TEST(QLearning, RejectsBadOptions) {
  EXPECT_THROW(QLearning(2, 2, {.alpha = 0.0}), InvalidOption);
  EXPECT_THROW(QLearning(2, 2, {.alpha = 1.5}), InvalidOption);
  EXPECT_THROW(QLearning(2, 2, {.gamma = -0.1}), InvalidOption);
  EXPECT_THROW(QLearning(2, 2, {.epsilon = 2.0}), InvalidOption);
  EXPECT_THROW(QLearning(2, 2, {.initial_q = std::nan("")}), InvalidOption);
  EXPECT_THROW(QLearning(0, 2), InvalidOption);
  try {
    QLearning(2, 2, {.gamma = 1.5});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_STREQ(e.what(), "QLearningOptions.gamma = 1.5: allowed: [0, 1]");
  }
}

}  // namespace
}  // namespace rl::tabular
