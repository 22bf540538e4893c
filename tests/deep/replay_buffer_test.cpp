// Uniform replay buffer: storage, the ring wrapping around, uniform sampling into a batch; and
// the n-step accumulator (deep/n_step.hpp) by hand across episode ends.
#include "deep/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/n_step.hpp"

namespace rl::deep {
namespace {

// Transition number k: obs (k, 10k), action k mod 2, reward k, next obs (k+1, 10k+10).
struct Numbered {
  explicit Numbered(int k)
      : obs{double(k), 10.0 * k},
        next{k + 1.0, 10.0 * k + 10.0},
        t{.obs = obs,
          .action = k % 2,
          .reward = double(k),
          .next_obs = next,
          .terminated = k % 3 == 0,
          .truncated = k % 3 == 1} {}
  std::array<double, 2> obs;
  std::array<double, 2> next;
  Transition t;
};

TEST(ReplayBuffer, StoresTransitions) {
  ReplayBuffer buffer(5, 2);
  EXPECT_TRUE(buffer.empty());
  const Numbered n(3);
  EXPECT_EQ(buffer.add(n.t, 0.99), 0);
  EXPECT_EQ(buffer.size(), 1);
  const Transition t = buffer.at(0);
  EXPECT_EQ(t.obs[0], 3.0);
  EXPECT_EQ(t.obs[1], 30.0);
  EXPECT_EQ(t.next_obs[0], 4.0);
  EXPECT_EQ(t.next_obs[1], 40.0);
  EXPECT_EQ(t.action, 1);
  EXPECT_EQ(t.reward, 3.0);
  EXPECT_TRUE(t.terminated);
  EXPECT_FALSE(t.truncated);
  EXPECT_EQ(buffer.discount(0), 0.99);
}

TEST(ReplayBuffer, TheRingWrapsAroundAndOverwritesTheOldest) {
  // Capacity 3, transitions 0..4 added: slot 0 holds 3, slot 1 holds 4, slot 2 still holds 2.
  ReplayBuffer buffer(3, 2);
  for (int k = 0; k < 5; ++k) {
    const Numbered n(k);
    EXPECT_EQ(buffer.add(n.t, 1.0), k % 3);
  }
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.added(), 5);
  EXPECT_EQ(buffer.next_slot(), 2);
  EXPECT_EQ(buffer.at(0).reward, 3.0);
  EXPECT_EQ(buffer.at(1).reward, 4.0);
  EXPECT_EQ(buffer.at(2).reward, 2.0);
  EXPECT_EQ(buffer.at(0).obs[1], 30.0);
  EXPECT_EQ(buffer.at(1).next_obs[1], 50.0);
  EXPECT_THROW(buffer.at(3), std::out_of_range);
  buffer.clear();
  EXPECT_TRUE(buffer.empty());
}

TEST(ReplayBuffer, SamplesUniformlyIntoTheBatch) {
  // 4 transitions, batches of 8, 25,000 batches: each slot is drawn 50,000 times in expectation
  // with standard deviation √(200000·¼·¾) ≈ 194; ±1% (500, > 2.5 sd) holds at this seed.
  ReplayBuffer buffer(10, 2);
  for (int k = 0; k < 4; ++k) {
    const Numbered n(k);
    buffer.add(n.t, 0.5 + k);
  }
  ReplayBatch batch(2, 8);
  Rng rng = make_rng(5);
  std::array<int, 4> counts{};
  for (int b = 0; b < 25000; ++b) {
    buffer.sample(batch, rng);
    for (int j = 0; j < batch.size(); ++j) {
      const int i = batch.indices[static_cast<std::size_t>(j)];
      ASSERT_GE(i, 0);
      ASSERT_LT(i, 4);
      ++counts[static_cast<std::size_t>(i)];
      // Every column matches its slot (transition i is in slot i here).
      ASSERT_EQ(batch.obs(0, j), i);
      ASSERT_EQ(batch.obs(1, j), 10.0 * i);
      ASSERT_EQ(batch.next_obs(0, j), i + 1.0);
      ASSERT_EQ(batch.actions[static_cast<std::size_t>(j)], i % 2);
      ASSERT_EQ(batch.rewards(j), i);
      ASSERT_EQ(batch.discounts(j), 0.5 + i);
      ASSERT_EQ(batch.terminated(j), i % 3 == 0 ? 1.0 : 0.0);
      ASSERT_EQ(batch.truncated(j), i % 3 == 1 ? 1.0 : 0.0);
      ASSERT_EQ(batch.weights(j), 1.0);
    }
  }
  for (const int c : counts) EXPECT_NEAR(c, 50000, 500);
}

TEST(ReplayBuffer, RejectsBadArguments) {
  EXPECT_THROW(ReplayBuffer(0, 2), InvalidOption);
  EXPECT_THROW(ReplayBuffer(2, 0), InvalidOption);
  EXPECT_THROW(ReplayBatch(2, 0), InvalidOption);
  ReplayBuffer buffer(2, 2);
  ReplayBatch batch(2, 4);
  Rng rng = make_rng(1);
  EXPECT_THROW(buffer.sample(batch, rng), std::logic_error);
  const std::array<double, 3> wrong{1, 2, 3};
  const std::array<double, 2> right{1, 2};
  EXPECT_THROW(buffer.add({.obs = wrong, .next_obs = right}, 1.0), std::invalid_argument);
  EXPECT_THROW(buffer.add({.obs = right, .next_obs = wrong}, 1.0), std::invalid_argument);
}

// ---- n-step returns -------------------------------------------------------------------------

// Observation k is (k, −k).
struct Step {
  Step(int k, double r, bool term, bool trunc)
      : obs{double(k), -double(k)},
        next{k + 1.0, -(k + 1.0)},
        t{.obs = obs,
          .action = k,
          .reward = r,
          .next_obs = next,
          .terminated = term,
          .truncated = trunc} {}
  std::array<double, 2> obs;
  std::array<double, 2> next;
  Transition t;
};

void expect_emitted(const NStepAccumulator& acc, int i, int first, double ret, int next, bool term,
                    bool trunc, double discount, int steps) {
  SCOPED_TRACE(testing::Message() << "emitted " << i);
  const Transition t = acc.emitted(i);
  EXPECT_EQ(t.obs[0], first);
  EXPECT_EQ(t.obs[1], -first);
  EXPECT_EQ(t.action, first);
  EXPECT_DOUBLE_EQ(t.reward, ret);
  EXPECT_EQ(t.next_obs[0], next);
  EXPECT_EQ(t.next_obs[1], -next);
  EXPECT_EQ(t.terminated, term);
  EXPECT_EQ(t.truncated, trunc);
  EXPECT_DOUBLE_EQ(acc.emitted_discount(i), discount);
  EXPECT_EQ(acc.emitted_steps(i), steps);
}

TEST(NStep, ReturnsByHandAcrossEpisodeEnds) {
  // n = 3, γ = 0.5. Episode 1: s0 -r=1-> s1 -r=2-> s2 -r=4-> s3 -r=8-> s4, terminated.
  NStepAccumulator acc(2, 3, 0.5);
  EXPECT_EQ(acc.push(Step(0, 1, false, false).t), 0);
  EXPECT_EQ(acc.push(Step(1, 2, false, false).t), 0);
  EXPECT_EQ(acc.pending(), 2);
  // s0 has its three rewards: R = 1 + 0.5·2 + 0.25·4 = 3, bootstrap from s3 with γ³ = 0.125.
  ASSERT_EQ(acc.push(Step(2, 4, false, false).t), 1);
  expect_emitted(acc, 0, 0, 3.0, 3, false, false, 0.125, 3);
  // The terminal step flushes s1, s2, s3 with the rewards up to the end:
  //   s1: 2 + 0.5·4 + 0.25·8 = 6,  s2: 4 + 0.5·8 = 8,  s3: 8; all terminated at s4.
  ASSERT_EQ(acc.push(Step(3, 8, true, false).t), 3);
  expect_emitted(acc, 0, 1, 6.0, 4, true, false, 0.125, 3);
  expect_emitted(acc, 1, 2, 8.0, 4, true, false, 0.25, 2);
  expect_emitted(acc, 2, 3, 8.0, 4, true, false, 0.5, 1);
  EXPECT_EQ(acc.pending(), 0);
  // Episode 2 starts at s10 and is truncated after two steps (r = 1, 1): no reward of episode 1
  // leaks in, and both steps bootstrap from s12 (truncated, not terminated).
  EXPECT_EQ(acc.push(Step(10, 1, false, false).t), 0);
  ASSERT_EQ(acc.push(Step(11, 1, false, true).t), 2);
  expect_emitted(acc, 0, 10, 1.5, 12, false, true, 0.25, 2);
  expect_emitted(acc, 1, 11, 1.0, 12, false, true, 0.5, 1);
  // Episode 3: four steps without an end, then one that is both terminated and truncated.
  for (int k = 20; k < 22; ++k) EXPECT_EQ(acc.push(Step(k, 1, false, false).t), 0);
  ASSERT_EQ(acc.push(Step(22, 1, false, false).t), 1);
  expect_emitted(acc, 0, 20, 1.75, 23, false, false, 0.125, 3);
  ASSERT_EQ(acc.push(Step(23, 1, false, false).t), 1);  // the ring has wrapped
  expect_emitted(acc, 0, 21, 1.75, 24, false, false, 0.125, 3);
  ASSERT_EQ(acc.push(Step(24, 2, true, true).t), 3);
  expect_emitted(acc, 0, 22, 1 + 0.5 + 0.25 * 2, 25, true, true, 0.125, 3);
  expect_emitted(acc, 1, 23, 1 + 0.5 * 2, 25, true, true, 0.25, 2);
  expect_emitted(acc, 2, 24, 2.0, 25, true, true, 0.5, 1);
  EXPECT_THROW(acc.emitted(3), std::out_of_range);
}

TEST(NStep, OneStepPassesTransitionsThroughWithDiscountGamma) {
  NStepAccumulator acc(2, 1, 0.9);
  ASSERT_EQ(acc.push(Step(0, 5, false, false).t), 1);
  expect_emitted(acc, 0, 0, 5.0, 1, false, false, 0.9, 1);
  ASSERT_EQ(acc.push(Step(1, -1, true, false).t), 1);
  expect_emitted(acc, 0, 1, -1.0, 2, true, false, 0.9, 1);
}

TEST(NStep, FeedsTheReplayBuffer) {
  NStepAccumulator acc(2, 2, 0.5);
  ReplayBuffer buffer(8, 2);
  for (int k = 0; k < 3; ++k) {
    const int emitted = acc.push(Step(k, 1.0, k == 2, false).t);
    for (int i = 0; i < emitted; ++i) buffer.add(acc.emitted(i), acc.emitted_discount(i));
  }
  // (s0: 1 + 0.5 = 1.5, s2, γ²), then the terminal flush (s1: 1.5, s3), (s2: 1, s3).
  ASSERT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.at(0).reward, 1.5);
  EXPECT_EQ(buffer.at(0).next_obs[0], 2.0);
  EXPECT_EQ(buffer.discount(0), 0.25);
  EXPECT_FALSE(buffer.at(0).terminated);
  EXPECT_EQ(buffer.at(1).obs[0], 1.0);
  EXPECT_EQ(buffer.at(1).reward, 1.5);
  EXPECT_TRUE(buffer.at(1).terminated);
  EXPECT_EQ(buffer.at(2).reward, 1.0);
  EXPECT_EQ(buffer.discount(2), 0.5);
}

TEST(NStep, RejectsBadOptions) {
  EXPECT_THROW(NStepAccumulator(2, 0, 0.9), InvalidOption);
  EXPECT_THROW(NStepAccumulator(0, 1, 0.9), InvalidOption);
  EXPECT_THROW(NStepAccumulator(2, 1, 1.5), InvalidOption);
  EXPECT_THROW(NStepAccumulator(2, 1, -0.1), InvalidOption);
}

}  // namespace
}  // namespace rl::deep
