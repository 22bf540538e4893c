#include "pomdp/window_q_learning.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pomdp/evaluation.hpp"
#include "pomdp/memory_corridor.hpp"
#include "pomdp/problems.hpp"

namespace rl::pomdp {
namespace {

TEST(WindowQLearning, WindowsAreMixedRadixNumbersWithTheNewestObservationLowest) {
  // 3 observations, so m = 4 ("nothing yet" = 3); memory 2: three entries, 64 windows.
  WindowQLearning agent(3, 2, {.memory = 2});
  EXPECT_EQ(agent.radix(), 4);
  EXPECT_EQ(agent.num_windows(), 64);
  EXPECT_EQ(agent.empty_window(), 3 + 4 * 3 + 16 * 3);
  EXPECT_EQ(agent.window(), agent.empty_window());
  agent.observe(1, 0.0, 2, false);  // sees 2
  EXPECT_EQ(agent.window(), 2 + 4 * 3 + 16 * 3);
  agent.observe(0, 0.0, 0, false);  // then 0
  EXPECT_EQ(agent.window(), 0 + 4 * 2 + 16 * 3);
  agent.observe(0, 0.0, 1, false);  // then 1: the window is full
  EXPECT_EQ(agent.window(), 1 + 4 * 0 + 16 * 2);
  agent.observe(1, 0.0, 1, false);  // the 2 seen first falls out
  EXPECT_EQ(agent.window(), 1 + 4 * 1 + 16 * 0);
  EXPECT_EQ(agent.window_of({1, 1, 0}), agent.window());
  agent.start_episode();
  EXPECT_EQ(agent.window(), agent.empty_window());

  // Memoryless: one entry, the current observation (or nothing yet).
  const WindowQLearning reactive(3, 2, {.memory = 0});
  EXPECT_EQ(reactive.num_windows(), 4);
  EXPECT_EQ(reactive.push(reactive.empty_window(), 1, 2), 2);
  EXPECT_EQ(reactive.push(2, 0, 0), 0);

  // With actions, x = a·(O+1) + o and m = (A+1)(O+1) = 12 for 3 observations and 2 actions.
  const WindowQLearning with_actions(
      3, 2, {.memory = 1, .contents = WindowContents::observations_and_actions});
  EXPECT_EQ(with_actions.radix(), 12);
  EXPECT_EQ(with_actions.num_windows(), 144);
  EXPECT_EQ(with_actions.empty_window(), 11 + 12 * 11);
  EXPECT_EQ(with_actions.window_of({2, 0}, {1, 0}), (1 * 4 + 2) + 12 * (0 * 4 + 0));
}

TEST(WindowQLearning, UpdateIsEquation68OnWindows) {
  WindowQLearning agent(2, 2, {.memory = 1, .alpha = 0.5, .gamma = 0.9});
  const State w0 = agent.window();
  agent.observe(0, 0.0, 1, false);  // Q(w0, 0) stays 0 (target 0 + 0.9 · 0)
  const State w1 = agent.window();
  const tabular::Update first = agent.observe(1, 2.0, 0, false);
  // Q(w1,1) ← 0 + 0.5 (2 + 0.9 · max Q(w2,·) − 0) = 1
  EXPECT_EQ(first.state, w1);
  EXPECT_DOUBLE_EQ(first.new_value, 1.0);
  const State w2 = agent.window();
  EXPECT_EQ(w2, agent.window_of({0, 1}));
  // Back in w1 through a fresh episode... set Q(w2,·) by a terminal update: 0 + 0.5 (4 − 0) = 2.
  const tabular::Update last = agent.observe(0, 4.0, 1, true);
  EXPECT_EQ(last.state, w2);
  EXPECT_DOUBLE_EQ(last.new_value, 2.0);
  EXPECT_EQ(last.kind, tabular::Target::Terminal);
  agent.start_episode();
  EXPECT_EQ(agent.window(), w0);
  agent.observe(0, 0.0, 1, false);
  // Q(w1,1) ← 1 + 0.5 (2 + 0.9 · Q(w2,0) − 1) = 1 + 0.5 (2 + 1.8 − 1) = 2.4
  const tabular::Update again = agent.observe(1, 2.0, 0, false);
  EXPECT_DOUBLE_EQ(again.target, 2.0 + 0.9 * 2.0);
  EXPECT_DOUBLE_EQ(again.new_value, 2.4);
}

// The corridor's numbers: the policy that reads the sign earns 4 γ^(L+2); a fixed turn half that
// minus the wrong turn's 0.1 γ^(L+2) for the other half.
TEST(MemoryCorridor, BestPolicyEarnsFourDiscountedByTheWalk) {
  const int length = 3;
  const FinitePomdp corridor = memory_corridor({.length = length});
  EXPECT_EQ(corridor.num_states(), 2 * (length + 3) + 1);
  const double g = 0.98;
  // With the belief: the sign fixes which half is possible.
  const BeliefPolicy reader = [&](const Belief& b, Rng&) -> Action {
    const int cells = length + 3;
    if (b(cells - 1) > 0.99) return kCorridorUp;
    if (b(2 * cells - 1) > 0.99) return kCorridorDown;
    return kCorridorRight;
  };
  const EvaluationResult best = evaluate_policy(corridor, reader, {.episodes = 50, .horizon = 20});
  EXPECT_NEAR(best.mean, 4.0 * std::pow(g, length + 2), 1e-12);
  // The same value by exact propagation of a window agent that sees the sign (memory L+1), with
  // Q set by hand to "right until the junction (ties go to the lowest action, right), then turn
  // as the sign said".
  WindowQLearning agent(5, 3, {.memory = length + 1});
  const State down_window = agent.window_of(
      {kCorridorJunction, kCorridorSeen, kCorridorSeen, kCorridorSeen, kCorridorSignDown});
  const State up_window = agent.window_of(
      {kCorridorJunction, kCorridorSeen, kCorridorSeen, kCorridorSeen, kCorridorSignUp});
  agent.set_q(down_window, kCorridorDown, 1.0);
  agent.set_q(up_window, kCorridorUp, 1.0);
  EXPECT_NEAR(window_policy_value(corridor, agent, 20, g), 4.0 * std::pow(g, length + 2), 1e-12);
  // Turning up whatever the sign said: ½ (4 − 0.1) γ^(L+2).
  agent.set_q(down_window, kCorridorUp, 2.0);
  EXPECT_NEAR(window_policy_value(corridor, agent, 20, g),
              0.5 * (4.0 - 0.1) * std::pow(g, length + 2), 1e-12);
  // Never turning: right bumps at the junction from step L+2 on, −0.1 each up to H = 20.
  agent.set_q(down_window, kCorridorRight, 3.0);
  agent.set_q(up_window, kCorridorRight, 3.0);
  double bumps = 0.0;
  for (int t = length + 2; t < 20; ++t) bumps -= 0.1 * std::pow(g, t);
  EXPECT_NEAR(window_policy_value(corridor, agent, 20, g), bumps, 1e-12);
}

// The corridor of length L needs memory L+1: with L = 2, windows of k = 0 (reactive) and k = 2
// (one short) never hold the sign at the junction, so whatever Q-learning learns is worth at most
// ½ · 4 γ^(L+2) (memory_corridor.hpp: a theorem, so these cannot pass by luck), while k = 3
// learns the best policy, 4 γ^(L+2), exactly. No tolerance is needed beyond rounding: the greedy
// policy is deterministic and evaluated exactly, and any other policy is worth at least a factor γ
// less or misses half the goals. The runs are seeded; 1000 episodes of ε = 0.1 reach the best
// policy for each of 20 seeds tried (3 run here), for L = 2 and 3.
TEST(WindowQLearning, MemoryCorridorNeedsAWindowLongerThanTheCorridor) {
  const int length = 2;
  const FinitePomdp corridor = memory_corridor({.length = length});
  const double g = corridor.gamma();
  const double best = 4.0 * std::pow(g, length + 2);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (int memory : {0, length, length + 1}) {
      WindowQLearning agent(corridor.num_observations(), corridor.num_actions(),
                            {.memory = memory, .alpha = 0.5, .gamma = g, .epsilon = 0.1});
      Rng rng(seed);
      int observed = 0;
      const std::vector<double> returns = train_window_q_learning(
          corridor, agent, {.episodes = 1000, .max_steps = 30}, rng, [&](const WindowEpisode& e) {
            EXPECT_EQ(e.episode, observed++);
            EXPECT_GE(e.steps, length + 3);  // the walk to the junction and the turn
          });
      ASSERT_EQ(returns.size(), 1000u);
      EXPECT_EQ(observed, 1000);
      const double value = window_policy_value(corridor, agent, 30, g);
      if (memory <= length) {
        EXPECT_LE(value, 0.5 * best + 1e-12) << "memory " << memory << ", seed " << seed;
        // It does learn to walk in and turn, right for one of the signs (measured: k = 0 gives
        // ½ (4 − 0.1) γ⁴ = 1.7986 for each seed, k = 2 between 1.54 and 1.67, bumping at the
        // junction first for some windows).
        EXPECT_GT(value, 0.25 * best) << "memory " << memory << ", seed " << seed;
      } else {
        EXPECT_NEAR(value, best, 1e-12) << "memory " << memory << ", seed " << seed;
      }
    }
  }
}

TEST(WindowQLearning, BadOptionsThrowNamingTheOptionAndItsRange) {
  using ::testing::HasSubstr;
  const auto message = [](int observations, int actions, const WindowQLearningOptions& o) {
    try {
      WindowQLearning agent(observations, actions, o);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  // 5 observations: m = 6, 6^(k+1) · 3 ≤ 2^22 for k ≤ 6 (6^8 · 3 = 5038848 is too many).
  EXPECT_THAT(message(5, 3, {.memory = 7}),
              HasSubstr("WindowQLearningOptions.memory = 7: allowed: 0 to 6"));
  EXPECT_THAT(message(5, 3, {.memory = -1}),
              HasSubstr("WindowQLearningOptions.memory = -1: allowed: 0 to 6"));
  EXPECT_EQ(message(5, 3, {.memory = 6}), "no exception");
  EXPECT_THAT(message(5, 3, {.memory = 1, .gamma = 1.5}), HasSubstr("gamma"));
  EXPECT_THAT(message(5, 3, {.memory = 1, .alpha = 0.0}), HasSubstr("alpha"));
  try {
    memory_corridor({.length = -1});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(), HasSubstr("MemoryCorridorOptions.length = -1: allowed: 0 to 100"));
  }
  const FinitePomdp corridor = memory_corridor();
  WindowQLearning agent(5, 3);
  Rng rng(1);
  EXPECT_THROW(train_window_q_learning(corridor, agent, {.episodes = 0}, rng), InvalidOption);
  WindowQLearning wrong(4, 3);
  EXPECT_THROW(train_window_q_learning(corridor, wrong, {}, rng), InvalidModel);
}

}  // namespace
}  // namespace rl::pomdp
