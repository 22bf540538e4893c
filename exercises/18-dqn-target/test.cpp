// Checks of exercise 18, from a two-sample batch by hand to the toolkit's DQN on CartPole with
// your targets in place.
#include <gtest/gtest.h>

#include <vector>

#include "core/rng.hpp"
#include "deep/cartpole.hpp"
#include "deep/dqn.hpp"
#include "deep/replay_buffer.hpp"
#include "exercises/18-dqn-target/dqn_target.hpp"
#include "exercises/18-dqn-target/student_targets.hpp"
#include "exercises/support/exercise.hpp"

namespace rl::exercises {
namespace {

// A batch of CartPole-sized transitions (4 observations), filled by hand.
deep::ReplayBatch batch_of(const std::vector<double>& rewards,
                           const std::vector<double>& terminated,
                           const std::vector<double>& truncated, double gamma) {
  const int b = static_cast<int>(rewards.size());
  deep::ReplayBatch batch(4, b);
  batch.obs.setZero();
  batch.next_obs.setZero();
  for (int j = 0; j < b; ++j) {
    const auto i = static_cast<std::size_t>(j);
    batch.actions[i] = 0;
    batch.rewards(j) = rewards[i];
    batch.terminated(j) = terminated[i];
    batch.truncated(j) = truncated[i];
    batch.discounts(j) = gamma;
    batch.weights(j) = 1.0;
    batch.indices[i] = j;
  }
  return batch;
}

TEST(DqnTargets, TwoSamplesByHand) {
  // γ = 0.9, two actions. Q(s′, ·; θ⁻) = (2, 3) for both samples; the online network says
  // (−1, 7), which DQN's target does not use (its argmax is the same action, so that this check
  // is about the flags alone; the next one is about the networks).
  //   sample 0: r = 1, s′ terminal:                 y = 1                     (no bootstrap)
  //   sample 1: r = 0.5, s′ cut by the time limit:  y = 0.5 + 0.9·max(2, 3) = 3.2
  const deep::ReplayBatch batch = batch_of({1.0, 0.5}, {1.0, 0.0}, {0.0, 1.0}, 0.9);
  Eigen::MatrixXd next_q_target(2, 2), next_q_online(2, 2);
  next_q_target << 2.0, 2.0, 3.0, 3.0;  // row a, column j
  next_q_online << -1.0, -1.0, 7.0, 7.0;
  const Eigen::VectorXd y = dqn_td_targets(batch, next_q_online, next_q_target, 0.9);
  ASSERT_EQ(y.size(), 2) << hint("one target per sample of the batch");
  EXPECT_NEAR(y(0), 1.0, 1e-12) << hint(
      "sample 0 reaches a terminal state: y = r, with no γ max Q term (multiply it by "
      "1 − terminated)");
  EXPECT_NEAR(y(1), 3.2, 1e-12) << hint(
      "sample 1 was truncated by a time limit, which is not a terminal state: it still "
      "bootstraps, y = r + γ max_a Q(s′, a; θ⁻) = 0.5 + 0.9·3 (the target ignores truncated)");
}

TEST(DqnTargets, TheOnlineNetworkIsNotUsed) {
  // The same batch with three different online outputs, among them one whose argmax is the
  // other action: the targets must not change, and must be r + γ max of the target network's.
  // By hand, γ = 0.5: y_0 = 1 + 0.5·4 = 3, y_1 = −1 + 0.5·(−1) = −1.5.
  const deep::ReplayBatch batch = batch_of({1.0, -1.0}, {0.0, 0.0}, {0.0, 0.0}, 0.5);
  Eigen::MatrixXd next_q_target(2, 2);
  next_q_target << 4.0, -1.0, 0.0, -2.0;
  Eigen::MatrixXd online_a(2, 2), online_b(2, 2), online_c(2, 2);
  online_a << 0.0, 0.0, 9.0, 9.0;  // prefers action 1
  online_b << 9.0, 9.0, 0.0, 0.0;  // prefers action 0
  online_c << -7.0, 3.0, 100.0, -50.0;
  for (const Eigen::MatrixXd* online : {&online_a, &online_b, &online_c}) {
    const Eigen::VectorXd y = dqn_td_targets(batch, *online, next_q_target, 0.5);
    ASSERT_EQ(y.size(), 2) << hint("one target per sample of the batch");
    EXPECT_NEAR(y(0), 3.0, 1e-12) << hint(
        "DQN's target is max_a Q(s′, a; θ⁻) of the target network alone: next_q_online is "
        "not used (picking a′ with the online network is Double DQN)");
    EXPECT_NEAR(y(1), -1.5, 1e-12) << hint(
        "the max over the target network's values of s′_1 is −1 (action 0), not the online "
        "network's choice");
  }
}

TEST(DqnTargets, EqualTheToolkitsOnARandomBatch) {
  // 64 samples with random rewards, flags and network outputs (3 actions); the toolkit's
  // rl::deep::dqn_targets, with the batch's discounts set to γ.
  Rng rng = make_rng(18);
  std::vector<double> rewards, terminated, truncated;
  for (int j = 0; j < 64; ++j) {
    rewards.push_back(4.0 * uniform01(rng) - 2.0);
    terminated.push_back(uniform01(rng) < 0.3 ? 1.0 : 0.0);
    truncated.push_back(terminated.back() == 0.0 && uniform01(rng) < 0.3 ? 1.0 : 0.0);
  }
  const deep::ReplayBatch batch = batch_of(rewards, terminated, truncated, 0.97);
  Eigen::MatrixXd next_q_target(3, 64), next_q_online(3, 64);
  for (Eigen::Index i = 0; i < next_q_target.size(); ++i) {
    next_q_target(i) = 20.0 * uniform01(rng) - 10.0;
    next_q_online(i) = 20.0 * uniform01(rng) - 10.0;
  }
  Eigen::VectorXd expected;
  deep::dqn_targets(batch, next_q_target, expected);
  const Eigen::VectorXd y = dqn_td_targets(batch, next_q_online, next_q_target, 0.97);
  ASSERT_EQ(y.size(), 64) << hint("one target per sample of the batch");
  for (int j = 0; j < 64; ++j) {
    ASSERT_NEAR(y(j), expected(j), 1e-12)
        << "sample " << j << " (terminated " << terminated[static_cast<std::size_t>(j)]
        << ", truncated " << truncated[static_cast<std::size_t>(j)] << ")"
        << hint(
               "y = r + γ (1 − terminated) max_a Q(s′, a; θ⁻): only terminated stops the "
               "bootstrap, and the max is over the target network's values");
  }
}

TEST(DqnWithYourTargets, TrainsCartPoleAsTheToolkitDoes) {
  // lesson-dqn's --quick setting (lessons/lesson_dqn.cpp): DqnOptions' defaults over 600 steps,
  // learning from step 100, a greedy checkpoint of 5 episodes every 200 steps, the network and
  // the training from make_rng(1, 0). Identical targets give an identical run: every correct
  // formula rounds to the same doubles (r + γ·max, with factors 1.0 or 0.0), so the episodes,
  // the checkpoints and the final network must equal the toolkit's exactly.
  deep::DqnOptions options;
  options.total_steps = 600;
  options.learning_starts = 100;
  const deep::DqnTrainingOptions training{
      .steps = 600, .eval_every = 200, .eval_episodes = 5, .eval_seed = derive_seed(1, 1000)};
  auto train = [&](const deep::DqnOptions& o, deep::DqnTrainingResult& result) {
    Rng rng = make_rng(1, 0);
    auto agent = std::make_unique<deep::Dqn>(o, rng);
    deep::CartPole env, eval_env;
    result = deep::train_dqn(*agent, env, eval_env, rng, training);
    return agent;
  };
  deep::DqnTrainingResult yours, toolkit;
  const auto your_agent = train(with_student_targets(options), yours);
  const auto toolkit_agent = train(options, toolkit);
  ASSERT_GT(your_agent->updates(), 400) << hint("DQN should have trained from step 100 on");
  EXPECT_EQ(yours.episode_returns, toolkit.episode_returns) << hint(
      "your DQN played different episodes from the toolkit's on the same seed: its targets "
      "differ somewhere in training (the checks above say where)");
  ASSERT_EQ(yours.evaluations.size(), toolkit.evaluations.size());
  for (std::size_t k = 0; k < yours.evaluations.size(); ++k) {
    EXPECT_EQ(yours.evaluations[k].mean_return, toolkit.evaluations[k].mean_return)
        << "checkpoint at step " << toolkit.evaluations[k].step
        << hint("the greedy checkpoints must match the toolkit's run");
  }
  EXPECT_EQ(your_agent->online().parameters(), toolkit_agent->online().parameters())
      << hint("the trained network must equal the toolkit's: the same targets, the same steps");
}

}  // namespace
}  // namespace rl::exercises
