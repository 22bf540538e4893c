// Continuous-action replay buffer: storage of (s, a ∈ ℝ^D, r, s′, terminated, truncated), the ring
// wrapping around, uniform sampling into a preallocated batch, and option validation.
#include "deep/continuous_replay.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

// Transition number k: obs (k, 10k), action (−k, k/2, 3), reward k, next obs (k+1, 10k+10).
struct Numbered {
  explicit Numbered(int k)
      : obs{double(k), 10.0 * k},
        action{-double(k), k / 2.0, 3.0},
        next{k + 1.0, 10.0 * k + 10.0},
        t{.obs = obs,
          .action = action,
          .reward = double(k),
          .next_obs = next,
          .terminated = k % 3 == 0,
          .truncated = k % 3 == 1} {}
  std::array<double, 2> obs;
  std::array<double, 3> action;
  std::array<double, 2> next;
  ContinuousTransition t;
};

void expect_transition(const ContinuousTransition& t, int k) {
  const Numbered n(k);
  ASSERT_EQ(t.obs.size(), 2u);
  ASSERT_EQ(t.action.size(), 3u);
  EXPECT_EQ(t.obs[0], k);
  EXPECT_EQ(t.obs[1], 10.0 * k);
  EXPECT_EQ(t.action[0], -k);
  EXPECT_EQ(t.action[1], k / 2.0);
  EXPECT_EQ(t.action[2], 3.0);
  EXPECT_EQ(t.next_obs[0], k + 1.0);
  EXPECT_EQ(t.next_obs[1], 10.0 * k + 10.0);
  EXPECT_EQ(t.reward, k);
  EXPECT_EQ(t.terminated, k % 3 == 0);
  EXPECT_EQ(t.truncated, k % 3 == 1);
}

TEST(ContinuousReplay, StoresTransitions) {
  ContinuousReplayBuffer buffer(5, 2, 3);
  EXPECT_TRUE(buffer.empty());
  EXPECT_EQ(buffer.add(Numbered(3).t), 0);
  EXPECT_EQ(buffer.add(Numbered(4).t), 1);
  EXPECT_EQ(buffer.size(), 2);
  EXPECT_EQ(buffer.added(), 2);
  expect_transition(buffer.at(0), 3);
  expect_transition(buffer.at(1), 4);
  EXPECT_THROW(buffer.at(2), std::out_of_range);
}

TEST(ContinuousReplay, RingOverwritesTheOldest) {
  ContinuousReplayBuffer buffer(3, 2, 3);
  for (int k = 0; k < 5; ++k) buffer.add(Numbered(k).t);
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.added(), 5);
  EXPECT_EQ(buffer.next_slot(), 2);
  // Slots 0 and 1 were overwritten by transitions 3 and 4; slot 2 still holds transition 2.
  expect_transition(buffer.at(0), 3);
  expect_transition(buffer.at(1), 4);
  expect_transition(buffer.at(2), 2);
  buffer.clear();
  EXPECT_TRUE(buffer.empty());
  EXPECT_EQ(buffer.next_slot(), 0);
}

TEST(ContinuousReplay, SampleGathersTheDrawnSlotsIntoColumns) {
  ContinuousReplayBuffer buffer(10, 2, 3);
  for (int k = 0; k < 7; ++k) buffer.add(Numbered(k).t);
  ContinuousReplayBatch batch(2, 3, 16);
  Rng rng = make_rng(5);
  buffer.sample(batch, rng);
  for (int j = 0; j < batch.size(); ++j) {
    const int k = batch.indices[static_cast<std::size_t>(j)];  // slot k holds transition k
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 7);
    EXPECT_EQ(batch.obs(0, j), k);
    EXPECT_EQ(batch.obs(1, j), 10.0 * k);
    EXPECT_EQ(batch.actions(0, j), -k);
    EXPECT_EQ(batch.actions(1, j), k / 2.0);
    EXPECT_EQ(batch.actions(2, j), 3.0);
    EXPECT_EQ(batch.next_obs(0, j), k + 1.0);
    EXPECT_EQ(batch.rewards(j), k);
    EXPECT_EQ(batch.terminated(j), k % 3 == 0 ? 1.0 : 0.0);
    EXPECT_EQ(batch.truncated(j), k % 3 == 1 ? 1.0 : 0.0);
  }
}

TEST(ContinuousReplay, SamplingIsUniformAndSeeded) {
  ContinuousReplayBuffer buffer(4, 2, 3);
  for (int k = 0; k < 4; ++k) buffer.add(Numbered(k).t);
  ContinuousReplayBatch batch(2, 3, 100);
  Rng rng = make_rng(9);
  std::array<int, 4> counts{};
  const int draws = 400 * 100;
  for (int r = 0; r < 400; ++r) {
    buffer.sample(batch, rng);
    for (int i : batch.indices) ++counts[static_cast<std::size_t>(i)];
  }
  // Each slot has probability 1/4: the count's sd is √(n p (1−p)) ≈ 87 for n = 40,000; allow 5 sd.
  for (int c : counts) EXPECT_NEAR(c, draws / 4.0, 5.0 * std::sqrt(draws * 0.25 * 0.75));
  // The same seed gives the same slots.
  ContinuousReplayBatch a(2, 3, 8), b(2, 3, 8);
  Rng r1 = make_rng(11), r2 = make_rng(11);
  buffer.sample(a, r1);
  buffer.sample(b, r2);
  EXPECT_EQ(a.indices, b.indices);
}

TEST(ContinuousReplay, RejectsBadSizes) {
  auto message = [](auto&& make) {
    try {
      make();
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no InvalidOption");
  };
  EXPECT_THAT(message([] { ContinuousReplayBuffer(0, 2, 1); }), HasSubstr("capacity"));
  EXPECT_THAT(message([] { ContinuousReplayBuffer(5, 0, 1); }), HasSubstr("obs_size"));
  EXPECT_THAT(message([] { ContinuousReplayBuffer(5, 2, 0); }), HasSubstr("action_size"));
  EXPECT_THAT(message([] { ContinuousReplayBatch(2, 1, 0); }), HasSubstr("batch_size"));
  EXPECT_THAT(message([] { ContinuousReplayBatch(0, 1, 4); }), HasSubstr("obs_size"));
  EXPECT_THAT(message([] { ContinuousReplayBatch(2, 0, 4); }), HasSubstr("action_size"));

  ContinuousReplayBuffer buffer(5, 2, 3);
  ContinuousReplayBatch batch(2, 3, 4);
  Rng rng = make_rng(1);
  EXPECT_THROW(buffer.sample(batch, rng), std::logic_error);  // empty
  Numbered n(1);
  ContinuousTransition wrong = n.t;
  wrong.action = std::span<const double>(n.action.data(), 2);  // 2 of 3 action numbers
  EXPECT_THROW(buffer.add(wrong), std::invalid_argument);
  buffer.add(n.t);
  ContinuousReplayBatch other(2, 1, 4);  // a batch for 1-D actions
  EXPECT_THROW(buffer.sample(other, rng), std::invalid_argument);
}

}  // namespace
}  // namespace rl::deep
