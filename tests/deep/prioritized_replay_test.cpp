// Prioritized replay (Schaul et al. 2016): probabilities p^α/Σp^α and importance weights
// (N·P(i))^−β / max w by hand, max priority for new transitions, β annealing, and sampling
// frequencies (chi-square).
#include "deep/prioritized_replay.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

// Adds transitions whose observation is (k) and reward k, k = 0 .. count−1.
void fill(PrioritizedReplay& replay, int count) {
  for (int k = 0; k < count; ++k) {
    const std::array<double, 1> obs{double(k)};
    replay.add({.obs = obs, .action = 0, .reward = double(k), .next_obs = obs}, 1.0);
  }
}

// Four transitions with TD errors (3, 0, 15, 8), ε = 1 and α = ½: p = |δ| + ε = (4, 1, 16, 9),
// p^α = (2, 1, 4, 3), Σ = 10, so P = (0.2, 0.1, 0.4, 0.3).
PrioritizedReplay hand_replay() {
  PrioritizedReplay replay(4, 1,
                           {.alpha = 0.5, .beta_start = 0.5, .beta_steps = 10, .epsilon = 1.0});
  fill(replay, 4);
  const std::array<int, 4> slots{0, 1, 2, 3};
  replay.update_priorities(slots, Eigen::Vector4d(3.0, 0.0, -15.0, 8.0));
  return replay;
}

TEST(PrioritizedReplay, ProbabilitiesByHand) {
  const PrioritizedReplay replay = hand_replay();
  EXPECT_DOUBLE_EQ(replay.priority(0), 4.0);
  EXPECT_DOUBLE_EQ(replay.priority(2), 16.0);  // |−15| + 1
  EXPECT_DOUBLE_EQ(replay.tree().total(), 10.0);
  EXPECT_DOUBLE_EQ(replay.probability(0), 0.2);
  EXPECT_DOUBLE_EQ(replay.probability(1), 0.1);
  EXPECT_DOUBLE_EQ(replay.probability(2), 0.4);
  EXPECT_DOUBLE_EQ(replay.probability(3), 0.3);
  EXPECT_DOUBLE_EQ(replay.max_priority(), 16.0);
}

TEST(PrioritizedReplay, ImportanceWeightsByHand) {
  // N = 4, β = ½: w_i = (4·P(i))^−½ = (0.8, 0.4, 1.6, 1.2)^−½
  //             = (1.118034, 1.581139, 0.790569, 0.912871), each divided by the batch's max.
  const std::array<double, 4> raw{1.0 / std::sqrt(0.8), 1.0 / std::sqrt(0.4), 1.0 / std::sqrt(1.6),
                                  1.0 / std::sqrt(1.2)};
  EXPECT_NEAR(raw[0], 1.118034, 1e-6);
  EXPECT_NEAR(raw[3], 0.912871, 1e-6);
  const PrioritizedReplay replay = hand_replay();
  ReplayBatch batch(1, 6);
  Rng rng = make_rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    replay.sample(batch, rng, 0.5);
    double max_raw = 0.0;
    for (const int i : batch.indices) max_raw = std::max(max_raw, raw[static_cast<std::size_t>(i)]);
    for (int j = 0; j < batch.size(); ++j) {
      const int i = batch.indices[static_cast<std::size_t>(j)];
      EXPECT_NEAR(batch.weights(j), raw[static_cast<std::size_t>(i)] / max_raw, 1e-12);
      EXPECT_EQ(batch.rewards(j), i);  // the batch holds the transitions drawn
      EXPECT_EQ(batch.obs(0, j), i);
    }
    EXPECT_DOUBLE_EQ(batch.weights.maxCoeff(), 1.0);
  }
  // With β = 1 the correction is complete: w_i ∝ 1/P(i). Slot 1 (P = 0.1) against slot 2 (0.4)
  // weigh 4 : 1 whenever both are in a batch.
  ReplayBatch big(1, 64);
  replay.sample(big, rng, 1.0);
  double w1 = 0.0;
  double w2 = 0.0;
  for (int j = 0; j < big.size(); ++j) {
    if (big.indices[static_cast<std::size_t>(j)] == 1) w1 = big.weights(j);
    if (big.indices[static_cast<std::size_t>(j)] == 2) w2 = big.weights(j);
  }
  ASSERT_GT(w1, 0.0);
  ASSERT_GT(w2, 0.0);
  EXPECT_DOUBLE_EQ(w1, 1.0);  // the rarest slot has the largest weight
  EXPECT_DOUBLE_EQ(w1 / w2, 4.0);
  // β = 0: no correction, every weight 1.
  replay.sample(big, rng, 0.0);
  for (int j = 0; j < big.size(); ++j) EXPECT_DOUBLE_EQ(big.weights(j), 1.0);
}

TEST(PrioritizedReplay, NewTransitionsGetTheMaxPriority) {
  PrioritizedReplay replay(6, 1, {.alpha = 0.5, .epsilon = 1.0});
  fill(replay, 1);
  EXPECT_DOUBLE_EQ(replay.priority(0), 1.0);  // the first transition: p = 1
  PrioritizedReplay hand = hand_replay();     // max p = 16
  const std::array<double, 1> obs{9.0};
  // The buffer is full (capacity 4): the new transition overwrites slot 0 with p = 16, p^α = 4.
  EXPECT_EQ(hand.add({.obs = obs, .next_obs = obs}, 1.0), 0);
  EXPECT_DOUBLE_EQ(hand.priority(0), 16.0);
  EXPECT_DOUBLE_EQ(hand.tree().total(), 4.0 + 1.0 + 4.0 + 3.0);
  EXPECT_DOUBLE_EQ(hand.probability(0), 4.0 / 12.0);
}

TEST(PrioritizedReplay, BetaIsAnnealedLinearlyToOne) {
  const PrioritizedReplayOptions o{.beta_start = 0.4, .beta_steps = 1000};
  EXPECT_DOUBLE_EQ(annealed_beta(o, 0), 0.4);
  EXPECT_DOUBLE_EQ(annealed_beta(o, 500), 0.7);
  EXPECT_DOUBLE_EQ(annealed_beta(o, 1000), 1.0);
  EXPECT_DOUBLE_EQ(annealed_beta(o, 5000), 1.0);
  EXPECT_DOUBLE_EQ(annealed_beta(o, -3), 0.4);
}

TEST(PrioritizedReplay, SamplesInProportionToPAlpha) {
  // The hand replay (P = 0.2, 0.1, 0.4, 0.3), 5,000 stratified batches of 8 = 40,000 draws at
  // seed 9. Stratification only lowers the variance of the counts, so the multinomial χ²(3)
  // bound is conservative: its 99.9% quantile is 16.27. Uniform sampling (P = ¼ each) would give
  // χ² ≈ 40000·Σ(P−¼)²/P ≈ 5000 on these counts.
  const PrioritizedReplay replay = hand_replay();
  const std::array<double, 4> p{0.2, 0.1, 0.4, 0.3};
  ReplayBatch batch(1, 8);
  Rng rng = make_rng(9);
  std::array<int, 4> counts{};
  for (int b = 0; b < 5000; ++b) {
    replay.sample(batch, rng, 0.4);
    for (const int i : batch.indices) ++counts[static_cast<std::size_t>(i)];
  }
  double chi2 = 0.0;
  double chi2_uniform = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double e = 40000 * p[i];
    chi2 += (counts[i] - e) * (counts[i] - e) / e;
    chi2_uniform += (counts[i] - 10000.0) * (counts[i] - 10000.0) / 10000.0;
  }
  EXPECT_LT(chi2, 16.27);
  EXPECT_GT(chi2_uniform, 1000.0);
}

TEST(PrioritizedReplay, AlphaZeroIsUniform) {
  PrioritizedReplay replay(3, 1, {.alpha = 0.0});
  fill(replay, 3);
  const std::array<int, 3> slots{0, 1, 2};
  replay.update_priorities(slots, Eigen::Vector3d(100.0, 0.0, 5.0));
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(replay.probability(i), 1.0 / 3.0);
}

TEST(PrioritizedReplay, RejectsBadOptionsAndArguments) {
  EXPECT_THROW(PrioritizedReplay(4, 1, {.alpha = -0.1}), InvalidOption);
  EXPECT_THROW(PrioritizedReplay(4, 1, {.beta_start = 1.1}), InvalidOption);
  EXPECT_THROW(PrioritizedReplay(4, 1, {.beta_steps = 0}), InvalidOption);
  EXPECT_THROW(PrioritizedReplay(4, 1, {.epsilon = 0.0}), InvalidOption);
  PrioritizedReplay replay(4, 1);
  ReplayBatch batch(1, 2);
  Rng rng = make_rng(1);
  EXPECT_THROW(replay.sample(batch, rng, 0.5), std::logic_error);
  fill(replay, 2);
  const std::array<int, 1> bad{3};  // slot 3 is not filled yet
  EXPECT_THROW(replay.update_priorities(bad, Eigen::VectorXd::Ones(1)), std::out_of_range);
  const std::array<int, 2> two{0, 1};
  EXPECT_THROW(replay.update_priorities(two, Eigen::VectorXd::Ones(1)), std::invalid_argument);
}

}  // namespace
}  // namespace rl::deep
