// Semi-gradient SARSA (S&B eq. 10.1): a hand-computed update, the terminal target, ties,
// ε-greedy, the episode loop, and S&B Fig 10.2's result: Mountain Car solved (< 200 steps per
// episode on average) within 500 episodes.
#include "deep/semi_gradient_sarsa.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/mountain_car.hpp"

namespace rl::deep {
namespace {

// [0, 1], 4 tiles, 2 tilings: tiles(0.3) = {1, 6}, tiles(0.4) = {1, 7} (tile_coding_test.cpp).
TileCoder small_coder() {
  return TileCoder({0.0}, {1.0}, {.num_tilings = 2, .tiles_per_dimension = 4});
}

TEST(SemiGradientSarsa, UpdateByHand) {
  SemiGradientSarsa agent(small_coder(), 2, {.alpha = 0.5, .gamma = 0.9});
  Eigen::MatrixXd& w = agent.mutable_weights();
  w(1, 0) = 0.5;
  w(6, 0) = 0.25;  // q̂(0.3, 0) = 0.75
  w(1, 1) = 2.0;
  w(7, 1) = 1.0;  // q̂(0.4, 1) = 3
  const std::vector<double> s = {0.3}, next = {0.4};
  EXPECT_DOUBLE_EQ(agent.value(s, 0), 0.75);
  EXPECT_DOUBLE_EQ(agent.value(next, 1), 3.0);
  // target = −1 + 0.9·3 = 1.7, δ = 1.7 − 0.75 = 0.95, step α/n = 0.25 per active weight:
  // w(1,0) = 0.5 + 0.2375 = 0.7375, w(6,0) = 0.25 + 0.2375 = 0.4875, q̂ = 1.225 = 0.75 + 0.5·0.95.
  const SemiGradientUpdate u = agent.update(s, 0, -1.0, next, 1, false);
  EXPECT_DOUBLE_EQ(u.old_value, 0.75);
  EXPECT_DOUBLE_EQ(u.bootstrap, 3.0);
  EXPECT_DOUBLE_EQ(u.discount, 0.9);
  EXPECT_DOUBLE_EQ(u.target, 1.7);
  EXPECT_NEAR(u.td_error, 0.95, 1e-15);
  EXPECT_DOUBLE_EQ(u.step, 0.25);
  EXPECT_NEAR(u.new_value, 1.225, 1e-15);
  EXPECT_NEAR(agent.weights()(1, 0), 0.7375, 1e-15);
  EXPECT_NEAR(agent.weights()(6, 0), 0.4875, 1e-15);
  EXPECT_DOUBLE_EQ(agent.weights()(1, 1), 2.0);  // other actions untouched
  EXPECT_EQ(u.next_action, 1);
  EXPECT_FALSE(u.terminal);
  // Terminal: target = R = −1, δ = −1 − 1.225 = −2.225; each weight moves by −0.55625.
  const SemiGradientUpdate end = agent.update(s, 0, -1.0, next, 1, true);
  EXPECT_DOUBLE_EQ(end.target, -1.0);
  EXPECT_DOUBLE_EQ(end.bootstrap, 0.0);
  EXPECT_NEAR(end.td_error, -2.225, 1e-14);
  EXPECT_NEAR(end.new_value, 1.225 - 0.5 * 2.225, 1e-14);
  EXPECT_NEAR(agent.weights()(6, 0), 0.4875 - 0.25 * 2.225, 1e-14);
  EXPECT_TRUE(end.terminal);
  EXPECT_EQ(end.next_action, -1);
}

TEST(SemiGradientSarsa, InitialValueIsSpreadOverTheTilings) {
  SemiGradientSarsa agent(small_coder(), 3, {.initial_value = -4.0});
  EXPECT_DOUBLE_EQ(agent.weights()(0, 0), -2.0);
  EXPECT_DOUBLE_EQ(agent.value(std::vector<double>{0.7}, 2), -4.0);
  EXPECT_DOUBLE_EQ(agent.max_value(std::vector<double>{0.7}), -4.0);
}

TEST(SemiGradientSarsa, BreaksTiesAtRandomAndExplores) {
  SemiGradientSarsa agent(small_coder(), 3);
  Rng rng = make_rng(3);
  const std::vector<double> s = {0.5};
  int counts[3] = {0, 0, 0};
  const int n = 30000;
  for (int k = 0; k < n; ++k) ++counts[agent.greedy_action(s, rng)];
  // Each of the 3 tied actions has probability 1/3: sd = √(n·2/9) ≈ 82; allow 5 sd.
  for (int c : counts) EXPECT_NEAR(c, n / 3.0, 5 * 82.0);
  // A strictly better action is always greedy; with ε = 0.3 it is taken with 0.7 + 0.1 = 0.8.
  agent.mutable_weights()(agent.coder().active_tiles(s)[0], 1) = 1.0;
  for (int k = 0; k < 100; ++k) ASSERT_EQ(agent.greedy_action(s, rng), 1);
  agent.set_epsilon(0.3);
  int ones = 0;
  for (int k = 0; k < n; ++k) ones += agent.act(s, rng) == 1 ? 1 : 0;
  EXPECT_NEAR(ones, 0.8 * n, 5 * std::sqrt(n * 0.8 * 0.2));
}

TEST(SemiGradientSarsa, RejectsBadOptions) {
  EXPECT_THROW(SemiGradientSarsa(small_coder(), 0), InvalidOption);
  EXPECT_THROW(SemiGradientSarsa(small_coder(), 2, {.alpha = 0.0}), InvalidOption);
  EXPECT_THROW(SemiGradientSarsa(small_coder(), 2, {.alpha = 1.5}), InvalidOption);
  EXPECT_THROW(SemiGradientSarsa(small_coder(), 2, {.gamma = -0.1}), InvalidOption);
  EXPECT_THROW(SemiGradientSarsa(small_coder(), 2, {.epsilon = 2.0}), InvalidOption);
  EXPECT_THROW(SemiGradientSarsa(small_coder(), 2, {.initial_value = NAN}), InvalidOption);
  SemiGradientSarsa agent(small_coder(), 2);
  EXPECT_THROW(agent.set_epsilon(-1.0), InvalidOption);
  const std::vector<double> s = {0.5};
  EXPECT_THROW(agent.update(s, 2, 0.0, s, 0, false), std::out_of_range);
  EXPECT_THROW(agent.update(s, 0, 0.0, s, -1, false), std::out_of_range);
  EXPECT_THROW(agent.value(s, 5), std::out_of_range);
}

TEST(SemiGradientSarsa, EpisodeLoopReportsEveryUpdate) {
  MountainCar env;
  SemiGradientSarsa agent(TileCoder({-1.2, -0.07}, {0.6, 0.07}), 3);
  Rng rng = make_rng(5);
  int updates = 0;
  bool last_terminal = false;
  const SarsaEpisode e = run_sarsa_episode(env, agent, rng, [&](const SemiGradientUpdate& u) {
    ++updates;
    last_terminal = u.terminal;
    EXPECT_DOUBLE_EQ(u.reward, -1.0);
  });
  EXPECT_EQ(updates, e.steps);
  EXPECT_EQ(last_terminal, e.terminated);
  EXPECT_DOUBLE_EQ(e.total_reward, -e.steps);
  EXPECT_LE(e.steps, 200);
}

// S&B Fig 10.2's result: with tile coding (8 tilings of 8×8, α = 0.5/8, ε = 0, zero initial values
// as in S&B Fig 10.2), Mountain Car is solved within 500 episodes: the mean length of the last
// 100 of 500 episodes is below 200 steps. Measured with this code over seeds 0–4: 113–118 steps
// with the book's unlimited episodes and 113–122 with Gymnasium's 200-step limit. The bound 150
// leaves a margin of about 30 steps, far more than the seed-to-seed spread (≈ 5 steps), and
// still fails a learner that reaches the goal only now and then.
TEST(SemiGradientSarsa, SolvesMountainCarWithin500Episodes) {
  for (int limit : {200, 100000}) {
    for (int seed = 0; seed < 3; ++seed) {
      MountainCar env({.time_limit = limit});
      SemiGradientSarsa agent(TileCoder({-1.2, -0.07}, {0.6, 0.07}), 3, {.alpha = 0.5});
      Rng rng = make_rng(static_cast<std::uint64_t>(seed));
      double first = 0.0, last = 0.0;
      for (int e = 0; e < 500; ++e) {
        const int steps = run_sarsa_episode(env, agent, rng).steps;
        if (e == 0) first = steps;
        if (e >= 400) last += steps / 100.0;
      }
      EXPECT_LT(last, 150.0) << "limit " << limit << " seed " << seed;
      if (limit > 200) {
        EXPECT_GT(first, 300.0) << "the first episode explores at length";
      }
    }
  }
}

}  // namespace
}  // namespace rl::deep
