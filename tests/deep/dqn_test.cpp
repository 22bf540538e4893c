// DQN (Mnih et al. 2015) and its extensions: targets by hand on networks with known outputs
// ((1 − terminated), never (1 − truncated); Double DQN; n-step discounts), the dueling
// aggregation by hand, one training step by hand, the ε schedule, target updates, prioritized
// replay priorities read through the agent's replay accessors, save/load, and short seeded runs
// on CartPole.
#include "deep/dqn.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/cartpole.hpp"

namespace rl::deep {
namespace {

// A network Q(s) = W s with a single identity layer: {2, 2}, biases 0.
void set_linear(Mlp& net, const Eigen::Matrix2d& w) {
  net.weights(0) = w;
  net.biases(0).setZero();
}

DqnOptions tiny_options() {
  return {.layer_sizes = {2, 2},
          .batch_size = 4,
          .gamma = 0.9,
          .buffer_size = 16,
          .learning_starts = 4,
          .total_steps = 1000};
}

// Four transitions with reward 1 into s′ = (3, 5), discount γ = 0.9, and the flag pairs
// (terminated, truncated) = (1, 0), (0, 1), (0, 0), (1, 1).
ReplayBatch flag_batch() {
  ReplayBatch batch(2, 4);
  for (int j = 0; j < 4; ++j) {
    batch.obs.col(j) = Eigen::Vector2d(1.0, 2.0);
    batch.next_obs.col(j) = Eigen::Vector2d(3.0, 5.0);
    batch.actions[static_cast<std::size_t>(j)] = 1;
    batch.rewards(j) = 1.0;
    batch.discounts(j) = 0.9;
    batch.indices[static_cast<std::size_t>(j)] = j;
  }
  batch.terminated << 1, 0, 0, 1;
  batch.truncated << 0, 1, 0, 1;
  return batch;
}

TEST(Dqn, TargetUsesOneMinusTerminatedNotTruncated) {
  // Target network Q(s′) = I s′ = (3, 5), so max_a Q(s′, a; θ⁻) = 5:
  //   terminated:            y = 1
  //   truncated (time limit): y = 1 + 0.9·5 = 5.5   (bootstraps from s′)
  //   neither:               y = 5.5
  //   both:                  y = 1                  (terminated decides)
  Rng rng = make_rng(1);
  Dqn agent(tiny_options(), rng);
  set_linear(agent.target(), Eigen::Matrix2d::Identity());
  set_linear(agent.online(), Eigen::Matrix2d::Zero());  // the online network must not matter
  Eigen::VectorXd y;
  agent.compute_targets(flag_batch(), y);
  EXPECT_DOUBLE_EQ(y(0), 1.0);
  EXPECT_DOUBLE_EQ(y(1), 5.5);
  EXPECT_DOUBLE_EQ(y(2), 5.5);
  EXPECT_DOUBLE_EQ(y(3), 1.0);
}

TEST(Dqn, DoubleDqnTargetDiffersFromDqn) {
  // Online Q(s′; θ) = (5, 3) picks a′ = 0; target Q(s′; θ⁻) = (3, 5).
  //   DQN:        y = 1 + 0.9 · max(3, 5)      = 5.5
  //   Double DQN: y = 1 + 0.9 · Q(s′, 0; θ⁻)   = 1 + 0.9·3 = 3.7
  Eigen::Matrix2d swap;
  swap << 0, 1, 1, 0;
  ReplayBatch batch = flag_batch();
  batch.terminated.setZero();
  for (const bool double_dqn : {false, true}) {
    DqnOptions o = tiny_options();
    o.double_dqn = double_dqn;
    Rng rng = make_rng(1);
    Dqn agent(o, rng);
    set_linear(agent.online(), swap);
    set_linear(agent.target(), Eigen::Matrix2d::Identity());
    Eigen::VectorXd y;
    agent.compute_targets(batch, y);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(y(j), double_dqn ? 3.7 : 5.5, 1e-12);
  }
}

TEST(DqnTargets, DqnAndDoubleDqnByHandOnTwoSamples) {
  // Sample 0: r = 1, discount 0.9; Q(s′, ·; θ⁻) = (2, 4), Q(s′, ·; θ) = (3, 1).
  // Sample 1: r = −0.5, discount 0.81 (two steps at γ = 0.9); Q(s′, ·; θ⁻) = (−1, 0.5),
  //           Q(s′, ·; θ) = (0, −2).
  //   DQN:        y = (1 + 0.9·max(2, 4), −0.5 + 0.81·max(−1, 0.5)) = (4.6, −0.095)
  //   Double DQN: the online network picks a′ = 0 in both, so
  //               y = (1 + 0.9·2, −0.5 + 0.81·(−1)) = (2.8, −1.31)
  ReplayBatch batch(2, 2);
  batch.rewards << 1.0, -0.5;
  batch.discounts << 0.9, 0.81;
  batch.terminated << 0.0, 0.0;
  Eigen::MatrixXd next_target(2, 2), next_online(2, 2);
  next_target << 2, -1,  //
      4, 0.5;
  next_online << 3, 0,  //
      1, -2;
  Eigen::VectorXd y;
  dqn_targets(batch, next_target, y);
  ASSERT_EQ(y.size(), 2);
  EXPECT_NEAR(y(0), 4.6, 1e-15);
  EXPECT_NEAR(y(1), -0.095, 1e-15);
  double_dqn_targets(batch, next_online, next_target, y);
  EXPECT_NEAR(y(0), 2.8, 1e-15);
  EXPECT_NEAR(y(1), -1.31, 1e-15);
  // A terminated sample keeps only its reward.
  batch.terminated << 0.0, 1.0;
  dqn_targets(batch, next_target, y);
  EXPECT_EQ(y(1), -0.5);
  double_dqn_targets(batch, next_online, next_target, y);
  EXPECT_EQ(y(1), -0.5);
}

TEST(Dqn, TargetUsesTheStoredDiscount) {
  // An n-step transition stores γ^k: with discount 0.125 (k = 3 at γ = ½) y = 1 + 0.125·5.
  Rng rng = make_rng(1);
  Dqn agent(tiny_options(), rng);
  set_linear(agent.target(), Eigen::Matrix2d::Identity());
  ReplayBatch batch = flag_batch();
  batch.terminated.setZero();
  batch.discounts.setConstant(0.125);
  Eigen::VectorXd y;
  agent.compute_targets(batch, y);
  EXPECT_DOUBLE_EQ(y(0), 1.625);
}

TEST(Dqn, DuelingCombinationByHand) {
  // V = 1, A = (2, 4): mean A = 3, Q = (1 + 2 − 3, 1 + 4 − 3) = (0, 2).
  // Second sample V = −1, A = (0, 0, 3) … with 2 actions: A = (−2, 2), Q = (−3, 1).
  Eigen::MatrixXd streams(3, 2);
  streams << 1, -1,  //
      2, -2,         //
      4, 2;
  Eigen::MatrixXd q;
  dueling_combine(streams, q);
  ASSERT_EQ(q.rows(), 2);
  ASSERT_EQ(q.cols(), 2);
  EXPECT_DOUBLE_EQ(q(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(q(1, 0), 2.0);
  EXPECT_DOUBLE_EQ(q(0, 1), -3.0);
  EXPECT_DOUBLE_EQ(q(1, 1), 1.0);
  // Backward: G = dL/dQ = (0.5, −1.5): dL/dV = ΣG = −1, dL/dA = G − mean G = (1, −1).
  Eigen::MatrixXd g(2, 1);
  g << 0.5, -1.5;
  Eigen::MatrixXd ds;
  dueling_backward(g, ds);
  ASSERT_EQ(ds.rows(), 3);
  EXPECT_DOUBLE_EQ(ds(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(ds(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(ds(2, 0), -1.0);
  // The backward pass is the transpose of the (linear) combination: ⟨G, C s⟩ = ⟨Cᵀ G, s⟩.
  Eigen::MatrixXd s1 = streams.col(0);
  Eigen::MatrixXd q1;
  dueling_combine(s1, q1);
  EXPECT_NEAR((g.array() * q1.array()).sum(), (ds.array() * s1.array()).sum(), 1e-12);
}

TEST(Dqn, DuelingAgentOutputsVPlusCenteredAdvantages) {
  DqnOptions o = tiny_options();
  o.dueling = true;
  Rng rng = make_rng(1);
  Dqn agent(o, rng);
  EXPECT_EQ(agent.online().output_size(), 3);  // V and two advantages
  EXPECT_EQ(agent.num_actions(), 2);
  // Streams (V, A0, A1) = (s0 + s1, s0, 3 s1): at s = (1, 2) they are (3, 1, 6), mean A = 3.5,
  // Q = (3 + 1 − 3.5, 3 + 6 − 3.5) = (0.5, 5.5).
  agent.online().weights(0) << 1, 1, 1, 0, 0, 3;
  agent.online().biases(0).setZero();
  const std::array<double, 2> s{1.0, 2.0};
  const Eigen::VectorXd& q = agent.q_values(s);
  ASSERT_EQ(q.size(), 2);
  EXPECT_DOUBLE_EQ(q(0), 0.5);
  EXPECT_DOUBLE_EQ(q(1), 5.5);
  EXPECT_EQ(agent.greedy(s), 1);
}

TEST(Dqn, OneTrainingStepByHand) {
  // Online Q(s) = I s; sample s = (1, 2), a = 1, r = 1, s′ = (3, 5) truncated, target = I:
  // y = 1 + 0.9·5 = 5.5, Q(s, 1) = 2, δ = 3.5. Huber (δ_H = 1): ℓ = 3.5 − 0.5 = 3, so the
  // loss (batch of one) is 3. dℓ/dQ(s,1) = −1 (the error clipped), so dL/dW row 1 = −1·s =
  // (−1, −2), dL/db_1 = −1 and row 0 has no gradient. Adam's first step moves each parameter
  // by −lr·g/(|g| + ε) ≈ −lr·sign(g): W(1,·) = (0, 1) and b_1 = 0 grow by lr = 0.01.
  DqnOptions o = tiny_options();
  o.learning_rate = 0.01;
  Rng rng = make_rng(1);
  Dqn agent(o, rng);
  set_linear(agent.online(), Eigen::Matrix2d::Identity());
  set_linear(agent.target(), Eigen::Matrix2d::Identity());
  ReplayBatch batch(2, 1);
  batch.obs.col(0) = Eigen::Vector2d(1.0, 2.0);
  batch.next_obs.col(0) = Eigen::Vector2d(3.0, 5.0);
  batch.actions[0] = 1;
  batch.rewards(0) = 1.0;
  batch.discounts(0) = 0.9;
  batch.terminated(0) = 0.0;
  batch.truncated(0) = 1.0;
  const DqnUpdate u = agent.train_on(batch);
  EXPECT_TRUE(u.trained);
  EXPECT_DOUBLE_EQ(u.loss, 3.0);
  EXPECT_DOUBLE_EQ(u.mean_q, 2.0);
  EXPECT_DOUBLE_EQ(u.mean_target, 5.5);
  EXPECT_DOUBLE_EQ(agent.td_errors()(0), 3.5);
  EXPECT_NEAR(u.grad_norm, std::sqrt(1.0 + 4.0 + 1.0), 1e-12);
  const auto g = agent.online().weight_gradients(0);
  EXPECT_DOUBLE_EQ(g(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(g(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(g(1, 0), -1.0);
  EXPECT_DOUBLE_EQ(g(1, 1), -2.0);
  EXPECT_DOUBLE_EQ(agent.online().bias_gradients(0)(1), -1.0);
  const auto w = agent.online().weights(0);
  EXPECT_NEAR(w(1, 0), 0.01, 1e-8);
  EXPECT_NEAR(w(1, 1), 1.01, 1e-8);
  EXPECT_NEAR(agent.online().biases(0)(1), 0.01, 1e-8);
  EXPECT_DOUBLE_EQ(w(0, 0), 1.0);  // no gradient, no move
  // The target network is untouched by the step.
  EXPECT_DOUBLE_EQ(agent.target().weights(0)(1, 1), 1.0);
  // With an importance weight of ½ (prioritized replay) the loss halves: 1.5.
  set_linear(agent.online(), Eigen::Matrix2d::Identity());
  batch.weights(0) = 0.5;
  EXPECT_DOUBLE_EQ(agent.train_on(batch).loss, 1.5);
}

TEST(Dqn, MseLossOption) {
  // The same sample with MSE: ℓ = δ² = 12.25.
  DqnOptions o = tiny_options();
  o.loss = DqnLoss::mse;
  Rng rng = make_rng(1);
  Dqn agent(o, rng);
  set_linear(agent.online(), Eigen::Matrix2d::Identity());
  set_linear(agent.target(), Eigen::Matrix2d::Identity());
  ReplayBatch batch(2, 1);
  batch.obs.col(0) = Eigen::Vector2d(1.0, 2.0);
  batch.next_obs.col(0) = Eigen::Vector2d(3.0, 5.0);
  batch.actions[0] = 1;
  batch.rewards(0) = 1.0;
  batch.discounts(0) = 0.9;
  batch.terminated(0) = 0.0;
  EXPECT_DOUBLE_EQ(agent.train_on(batch).loss, 12.25);
}

TEST(Dqn, LinearEpsilonSchedule) {
  // ε from 1 to 0.05 over 10% of 1000 steps: ε(50) = 1 − 0.95·½ = 0.525, then 0.05.
  DqnOptions o = tiny_options();
  o.epsilon_start = 1.0;
  o.epsilon_end = 0.05;
  o.exploration_fraction = 0.1;
  o.total_steps = 1000;
  Rng rng = make_rng(1);
  Dqn agent(o, rng);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 1.0);
  EXPECT_DOUBLE_EQ(agent.epsilon_at(50), 0.525);
  EXPECT_DOUBLE_EQ(agent.epsilon_at(100), 0.05);
  EXPECT_DOUBLE_EQ(agent.epsilon_at(900), 0.05);
  o.exploration_fraction = 0.0;
  Dqn constant(o, rng);
  EXPECT_DOUBLE_EQ(constant.epsilon(), 0.05);
}

TEST(Dqn, ActIsEpsilonGreedy) {
  // Q(s) = I s at s = (1, 2): greedy is action 1. With ε = 1 (the start of the schedule) the
  // action is uniform: 20,000 draws give 10,000 ± 300 (> 4 sd) of each at this seed; after
  // the schedule ε = 0.2, so action 0 has probability 0.1 (2,000 ± 200 of 20,000).
  DqnOptions o = tiny_options();
  o.epsilon_end = 0.2;
  o.exploration_fraction = 0.001;  // ε reaches 0.2 after one step
  Rng rng = make_rng(4);
  Dqn agent(o, rng);
  set_linear(agent.online(), Eigen::Matrix2d::Identity());
  const std::array<double, 2> s{1.0, 2.0};
  EXPECT_EQ(agent.greedy(s), 1);
  int zeros = 0;
  for (int k = 0; k < 20000; ++k) zeros += agent.act(s, rng) == 0 ? 1 : 0;
  EXPECT_NEAR(zeros, 10000, 300);
  const std::array<double, 2> next{1.0, 2.0};
  agent.observe({.obs = s, .action = 0, .reward = 0.0, .next_obs = next}, rng);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.2);
  zeros = 0;
  for (int k = 0; k < 20000; ++k) zeros += agent.act(s, rng) == 0 ? 1 : 0;
  EXPECT_NEAR(zeros, 2000, 200);
}

// Feeds `steps` transitions of a 2-dimensional toy problem to the agent.
void feed(Dqn& agent, int steps, Rng& rng) {
  for (int k = 0; k < steps; ++k) {
    const std::array<double, 2> s{uniform01(rng), uniform01(rng)};
    const std::array<double, 2> next{uniform01(rng), uniform01(rng)};
    agent.observe({.obs = s,
                   .action = uniform_int(rng, 2),
                   .reward = uniform01(rng),
                   .next_obs = next,
                   .terminated = k % 7 == 6},
                  rng);
  }
}

TEST(Dqn, HardTargetUpdateEveryCSteps) {
  DqnOptions o = tiny_options();
  o.target_update_interval = 10;
  Rng rng = make_rng(2);
  Dqn agent(o, rng);
  feed(agent, 9, rng);  // learning starts at step 4: the online network has moved
  EXPECT_GT(agent.updates(), 0);
  EXPECT_NE(agent.online().parameters(), agent.target().parameters());
  feed(agent, 1, rng);  // step 10: θ⁻ ← θ
  EXPECT_EQ(agent.online().parameters(), agent.target().parameters());
  feed(agent, 1, rng);
  EXPECT_NE(agent.online().parameters(), agent.target().parameters());
}

TEST(Dqn, PolyakTargetUpdate) {
  // τ = 0.25 every step: θ⁻ ← 0.25 θ + 0.75 θ⁻ (checked on one step from known parameters).
  DqnOptions o = tiny_options();
  o.tau = 0.25;
  o.target_update_interval = 1;
  o.learning_starts = 100;  // no training: θ stays put
  Rng rng = make_rng(2);
  Dqn agent(o, rng);
  set_linear(agent.online(), Eigen::Matrix2d::Constant(4.0));
  set_linear(agent.target(), Eigen::Matrix2d::Zero());
  feed(agent, 1, rng);
  EXPECT_DOUBLE_EQ(agent.target().weights(0)(0, 0), 1.0);
  feed(agent, 1, rng);
  EXPECT_DOUBLE_EQ(agent.target().weights(0)(0, 0), 1.75);  // 0.25·4 + 0.75·1
}

TEST(Dqn, PrioritizedReplayGetsTheNewTdErrors) {
  // After each update the slots of the batch it sampled have priority p = |δ| + ε with the δ of
  // that update, the sum tree holds p^α, and every other slot keeps its priority (a new
  // transition: the largest priority so far). ε = 0.25 is large against the |δ| here, so a
  // priority without ε (or δ², or no update) fails the check.
  DqnOptions o = tiny_options();
  o.prioritized = true;
  o.per = {.alpha = 0.6, .beta_start = 0.4, .beta_steps = o.total_steps, .epsilon = 0.25};
  Rng rng = make_rng(3);
  Dqn agent(o, rng);
  ASSERT_NE(agent.prioritized_replay(), nullptr);
  const PrioritizedReplay& replay = *agent.prioritized_replay();
  EXPECT_EQ(&agent.replay(), &replay.buffer());
  Rng data = make_rng(30);
  int updates = 0;
  std::vector<double> before;
  for (long long step = 1; step <= 40; ++step) {
    const std::array<double, 2> s{uniform01(data), uniform01(data)};
    const std::array<double, 2> next{uniform01(data), uniform01(data)};
    const Transition t{.obs = s,
                       .action = uniform_int(data, 2),
                       .reward = uniform01(data),
                       .next_obs = next,
                       .terminated = step % 7 == 0};
    const int new_slot = replay.buffer().next_slot();
    const double new_priority = replay.max_priority();
    before.assign(static_cast<std::size_t>(o.buffer_size), 0.0);
    for (int i = 0; i < replay.size(); ++i)
      before[static_cast<std::size_t>(i)] = replay.priority(i);
    before[static_cast<std::size_t>(new_slot)] = new_priority;
    const DqnUpdate u = agent.observe(t, rng);
    ASSERT_EQ(agent.replay_size(), std::min<int>(static_cast<int>(step), o.buffer_size));
    EXPECT_EQ(agent.replay().at(new_slot).reward, t.reward);
    std::vector<bool> sampled(static_cast<std::size_t>(o.buffer_size), false);
    if (u.trained) {
      ++updates;
      const ReplayBatch& batch = agent.last_batch();
      const Eigen::VectorXd& td = agent.td_errors();
      ASSERT_EQ(batch.size(), o.batch_size);
      for (int j = 0; j < batch.size(); ++j) {
        const int slot = batch.indices[static_cast<std::size_t>(j)];
        sampled[static_cast<std::size_t>(slot)] = true;
        int last = j;  // a slot drawn twice keeps the priority of its last occurrence
        for (int k = j + 1; k < batch.size(); ++k) {
          if (batch.indices[static_cast<std::size_t>(k)] == slot) last = k;
        }
        const double p = std::abs(td(last)) + 0.25;
        EXPECT_DOUBLE_EQ(replay.priority(slot), p) << "step " << step << " slot " << slot;
        EXPECT_NEAR(replay.tree().priority(slot), std::pow(p, 0.6), 1e-12);
      }
    }
    for (int i = 0; i < replay.size(); ++i) {
      if (sampled[static_cast<std::size_t>(i)]) continue;
      EXPECT_EQ(replay.priority(i), before[static_cast<std::size_t>(i)])
          << "step " << step << " slot " << i;
    }
  }
  EXPECT_EQ(updates, 37);  // steps 4 … 40
  EXPECT_EQ(agent.updates(), 37);
  // Also runs with Double DQN, dueling and n-step together.
  o.double_dqn = true;
  o.dueling = true;
  o.n_step = 3;
  Rng all_rng = make_rng(3);
  Dqn all(o, all_rng);
  feed(all, 30, all_rng);
  EXPECT_GT(all.updates(), 0);
  EXPECT_TRUE(std::isfinite(all.td_errors().norm()));
}

TEST(Dqn, NStepTransitionsReachTheReplay) {
  // n = 3 and a terminal at step 7 (feed: k % 7 == 6): after 7 steps, 5 from the running
  // window plus the 2 pending ones flushed at the end = 7 stored transitions; 2 more steps of
  // the next episode store nothing yet.
  DqnOptions o = tiny_options();
  o.n_step = 3;
  Rng rng = make_rng(3);
  Dqn agent(o, rng);
  feed(agent, 7, rng);
  EXPECT_EQ(agent.replay_size(), 7);
  EXPECT_EQ(agent.prioritized_replay(), nullptr);
  EXPECT_EQ(agent.replay().added(), 7);
  EXPECT_NEAR(agent.replay().discount(0), 0.9 * 0.9 * 0.9, 1e-15);  // a full 3-step window
  EXPECT_NEAR(agent.replay().discount(6), 0.9, 1e-15);              // the last step alone
  feed(agent, 2, rng);
  EXPECT_EQ(agent.replay_size(), 7);
}

TEST(Dqn, RejectsBadOptions) {
  Rng rng = make_rng(1);
  auto with = [](auto change) {
    DqnOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.layer_sizes = {4}; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.layer_sizes = {4, 0, 2}; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.learning_rate = 0; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.batch_size = 0; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.gamma = 1.5; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.buffer_size = 10; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.learning_starts = 10; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.train_frequency = 0; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.epsilon_end = -0.1; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.exploration_fraction = 2; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.target_update_interval = 0; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.tau = 0; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.huber_delta = 0; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.max_grad_norm = -1; }), rng), InvalidOption);
  EXPECT_THROW(Dqn(with([](DqnOptions& o) { o.n_step = 0; }), rng), InvalidOption);
  try {
    Dqn(with([](DqnOptions& o) { o.gamma = 2; }), rng);
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos);
  }
}

TEST(Dqn, SaveAndLoadTheNetwork) {
  DqnOptions o = tiny_options();
  o.layer_sizes = {4, 8, 2};
  o.dueling = true;
  Rng rng = make_rng(5);
  Dqn a(o, rng);
  Dqn b(o, rng);
  const std::array<double, 4> s{0.1, -0.2, 0.3, 0.05};
  ASSERT_NE(a.q_values(s)(0), b.q_values(s)(0));
  const std::string path =
      (std::filesystem::temp_directory_path() / "rl_dqn_test_network.txt").string();
  a.save(path);
  b.load(path);
  EXPECT_EQ(a.q_values(s)(0), b.q_values(s)(0));
  EXPECT_EQ(a.q_values(s)(1), b.q_values(s)(1));
  EXPECT_EQ(b.online().parameters(), b.target().parameters());
  o.dueling = false;  // a different architecture: {4, 8, 2} against the file's {4, 8, 3}
  Dqn c(o, rng);
  EXPECT_THROW(c.load(path), std::exception);
  std::remove(path.c_str());
}

TEST(Dqn, ShortRunOnCartPoleLearnsFarBeyondRandom) {
  // A uniformly random policy averages about 22 steps on CartPole-v1, the untrained greedy
  // network about 9. 10,000 steps of DQN with a 4-32-32-2 network must bring the best greedy
  // checkpoint (10 episodes every 2,000 steps) to >= 100, for each of seeds 1-5 (about 1 s a
  // seed in the dev build). DQN's greedy return swings between checkpoints; measured best
  // checkpoints of seeds 1-5: 122.7, 161.3, 252.9, 289.4 and 500.0 (the untrained network:
  // 9.6, 9.6, 9.4, 9.6 and 40.1 over 20 episodes). The bound leaves room for a different rounding
  // (FMA, -march) without letting a broken learner through. (The full target, >= 475 within 100k
  // steps with 4-64-64-2, is measured in the release build by bench-dqn and lesson-dqn.)
  const DqnOptions o{.layer_sizes = {4, 32, 32, 2},
                     .learning_rate = 1e-3,
                     .batch_size = 64,
                     .buffer_size = 20000,
                     .learning_starts = 500,
                     .epsilon_end = 0.05,
                     .exploration_fraction = 0.2,
                     .total_steps = 10000,
                     .target_update_interval = 250};
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Rng rng = make_rng(seed);
    Dqn agent(o, rng);
    CartPole env;
    CartPole eval_env;
    Rng eval_rng = make_rng(99);
    const double before = evaluate_greedy(agent, eval_env, 20, eval_rng).mean_return;
    const DqnTrainingResult result = train_dqn(
        agent, env, eval_env, rng, {.eval_every = 2000, .eval_episodes = 10, .eval_seed = 1234});
    double best = 0.0;
    for (const DqnEvaluation& e : result.evaluations) best = std::max(best, e.mean_return);
    RecordProperty("best_mean_seed" + std::to_string(seed), std::to_string(best));
    EXPECT_LT(before, 50.0);
    EXPECT_GE(best, 100.0);
    EXPECT_EQ(result.evaluations.size(), 5u);
    EXPECT_EQ(result.steps, 10000);
    EXPECT_GT(result.episodes, 20);
  }
}

TEST(Dqn, TrainingLoopReportsEpisodesAndEvaluations) {
  DqnOptions o{.layer_sizes = {4, 8, 2},
               .batch_size = 8,
               .buffer_size = 500,
               .learning_starts = 50,
               .total_steps = 600};
  Rng rng = make_rng(8);
  Dqn agent(o, rng);
  CartPole env;
  CartPole eval_env;
  int steps = 0;
  int episodes = 0;
  int evaluations = 0;
  double sum_returns = 0.0;
  const DqnTrainingResult r =
      train_dqn(agent, env, eval_env, rng, {.eval_every = 200, .eval_episodes = 3},
                {.on_step = [&](const DqnStepInfo& i) { steps = static_cast<int>(i.step); },
                 .on_episode =
                     [&](const DqnEpisodeInfo& e) {
                       ++episodes;
                       sum_returns += e.total_reward;
                       EXPECT_EQ(e.total_reward, e.length);  // +1 per step on CartPole
                     },
                 .on_evaluation =
                     [&](const DqnEvaluation& e) {
                       ++evaluations;
                       EXPECT_EQ(e.returns.size(), 3u);
                       EXPECT_EQ(e.step, 200 * evaluations);
                     }});
  EXPECT_EQ(steps, 600);
  EXPECT_EQ(r.steps, 600);
  EXPECT_EQ(evaluations, 3);
  EXPECT_EQ(episodes, r.episodes);
  ASSERT_EQ(r.episode_returns.size(), static_cast<std::size_t>(r.episodes));
  double sum = 0.0;
  for (const double x : r.episode_returns) sum += x;
  EXPECT_EQ(sum, sum_returns);
  EXPECT_EQ(agent.steps(), 600);
  // stop_at_return: a threshold of 0 stops at the first evaluation.
  Dqn again(o, rng);
  const DqnTrainingResult stopped = train_dqn(
      again, env, eval_env, rng, {.eval_every = 100, .eval_episodes = 2, .stop_at_return = 0.0});
  EXPECT_EQ(stopped.steps, 100);
  EXPECT_EQ(stopped.first_step_reaching(0.0), 100);
  EXPECT_EQ(stopped.first_step_reaching(1e9), -1);
}

}  // namespace
}  // namespace rl::deep
