// Returns and advantages: hand-computed rollouts across an episode end and a truncation, GAE's
// two limits (λ = 0: TD errors; λ = 1: reward-to-go minus the baseline), n-step returns, the
// normalisation, and input validation.
#include "deep/advantages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

void expect_all_near(const std::vector<double>& actual, const std::vector<double>& expected,
                     double tolerance = 1e-12) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t t = 0; t < actual.size(); ++t) {
    EXPECT_NEAR(actual[t], expected[t], tolerance) << "t = " << t;
  }
}

// Four steps, the first episode terminating at step 1, the second cut by the rollout's end:
//   r = (1, 2, 3, 4), V(s_t) = (0.5, 1, 1.5, 2), V(s_4) = 3.
Rollout terminated_rollout() {
  return {.rewards = {1, 2, 3, 4},
          .values = {0.5, 1, 1.5, 2},
          .terminated = {false, true, false, false},
          .truncated = {false, false, false, false},
          .last_value = 3.0};
}

// The same with step 1 truncated: its episode's final state has V = 5.
Rollout truncated_rollout() {
  Rollout r = terminated_rollout();
  r.terminated = {false, false, false, false};
  r.truncated = {false, true, false, false};
  r.next_values = {1, 5, 2, 3};  // V(s′_t): V(s_1), V(final state), V(s_3), V(s_4)
  return r;
}

// A longer rollout with random rewards and values, several terminations and truncations.
Rollout random_rollout(std::uint64_t seed) {
  Rng rng = make_rng(seed);
  Rollout r;
  constexpr int kSteps = 40;
  for (int t = 0; t < kSteps; ++t) {
    r.rewards.push_back(2.0 * uniform01(rng) - 1.0);
    r.values.push_back(4.0 * uniform01(rng) - 2.0);
    const double u = uniform01(rng);
    r.terminated.push_back(u < 0.1);
    r.truncated.push_back(u >= 0.1 && u < 0.2);
  }
  r.last_value = 0.7;
  return r;
}

// next_values for random_rollout: V(s_{t+1}) inside an episode, a fresh number at a truncation
// (the final state is not in the rollout), V(s_T) at the end; anything at a termination.
void add_next_values(Rollout& r, std::uint64_t seed) {
  Rng rng = make_rng(seed, 1);
  const std::size_t n = r.rewards.size();
  r.next_values.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    if (r.truncated[t]) {
      r.next_values[t] = 4.0 * uniform01(rng) - 2.0;
    } else {
      r.next_values[t] = t + 1 < n ? r.values[t + 1] : r.last_value;
    }
  }
  r.next_values[n - 1] = r.last_value;
}

TEST(RewardToGo, ByHandAcrossAnEpisodeEnd) {
  // γ = 0.9. Backwards: G_3 = 4 + 0.9·3 = 6.7 (bootstrap from V(s_4)); G_2 = 3 + 0.9·6.7 = 9.03;
  // G_1 = 2 (terminated); G_0 = 1 + 0.9·2 = 2.8.
  expect_all_near(reward_to_go(terminated_rollout(), 0.9), {2.8, 2.0, 9.03, 6.7});
  // Truncated at step 1: G_1 = 2 + 0.9·5 = 6.5, G_0 = 1 + 0.9·6.5 = 6.85.
  expect_all_near(reward_to_go(truncated_rollout(), 0.9), {6.85, 6.5, 9.03, 6.7});
  // Undiscounted, one episode terminating at the end: the sums 10, 9, 7, 4.
  Rollout r = terminated_rollout();
  r.terminated = {false, false, false, true};
  expect_all_near(reward_to_go(r, 1.0), {10.0, 9.0, 7.0, 4.0});
}

TEST(RewardToGo, EpisodeReturnsGiveEachStepItsEpisodesReturn) {
  // The episodes' G at their first steps (see the test above): 2.8 for steps 0–1, 9.03 for 2–3.
  expect_all_near(episode_returns(terminated_rollout(), 0.9), {2.8, 2.8, 9.03, 9.03});
  expect_all_near(episode_returns(truncated_rollout(), 0.9), {6.85, 6.85, 9.03, 9.03});
}

TEST(RewardToGo, NStepReturnsByHand) {
  // γ = 0.9, n = 2 on the terminated rollout:
  //   G_0 = 1 + 0.9·2 (+ 0.81·0: step 1 terminated) = 2.8;  G_1 = 2;
  //   G_2 = 3 + 0.9·4 + 0.81·V(s_4) = 6.6 + 2.43 = 9.03;  G_3 = 4 + 0.9·3 = 6.7.
  expect_all_near(n_step_returns(terminated_rollout(), 0.9, 2), {2.8, 2.0, 9.03, 6.7});
  // n = 1: the one-step targets r + γ V(s′) = (1 + 0.9, 2, 3 + 0.9·2, 4 + 0.9·3).
  expect_all_near(n_step_returns(terminated_rollout(), 0.9, 1), {1.9, 2.0, 4.8, 6.7});
  // Inside one long episode, n = 2 bootstraps from values[t + 2]: r = 1, V = (10, 20, 30, 40),
  // V(s_4) = 50, γ = 0.5: G_0 = 1 + 0.5 + 0.25·30 = 9, G_1 = 1.5 + 0.25·40 = 11.5,
  // G_2 = 1.5 + 0.25·50 = 14, G_3 = 1 + 0.5·50 = 26.
  const Rollout r = {.rewards = {1, 1, 1, 1},
                     .values = {10, 20, 30, 40},
                     .terminated = {false, false, false, false},
                     .truncated = {false, false, false, false},
                     .last_value = 50.0};
  expect_all_near(n_step_returns(r, 0.5, 2), {9.0, 11.5, 14.0, 26.0});
  // n ≥ T is the reward-to-go.
  Rollout random = random_rollout(3);
  add_next_values(random, 3);
  expect_all_near(n_step_returns(random, 0.95, 1000), reward_to_go(random, 0.95), 1e-12);
}

TEST(Gae, ByHandAcrossAnEpisodeEnd) {
  // γ = 0.9, λ = 0.5, γλ = 0.45. TD errors:
  //   δ_0 = 1 + 0.9·1 − 0.5 = 1.4;  δ_1 = 2 − 1 = 1 (terminated);
  //   δ_2 = 3 + 0.9·2 − 1.5 = 3.3;  δ_3 = 4 + 0.9·3 − 2 = 4.7.
  // Backwards: A_3 = 4.7, A_2 = 3.3 + 0.45·4.7 = 5.415, A_1 = 1 (reset), A_0 = 1.4 + 0.45 = 1.85.
  const GaeResult g = gae(terminated_rollout(), 0.9, 0.5);
  expect_all_near(g.advantages, {1.85, 1.0, 5.415, 4.7});
  expect_all_near(g.returns, {2.35, 2.0, 6.915, 6.7});  // A + V
}

TEST(Gae, ByHandAcrossATruncation) {
  // As above, but step 1 is truncated and bootstraps from V = 5 of its final state:
  //   δ_1 = 2 + 0.9·5 − 1 = 5.5,  A_1 = 5.5,  A_0 = 1.4 + 0.45·5.5 = 3.875;
  // steps 2–3 (the next episode) are unchanged.
  const GaeResult g = gae(truncated_rollout(), 0.9, 0.5);
  expect_all_near(g.advantages, {3.875, 5.5, 5.415, 4.7});
  // Truncated at the last step: bootstrap from last_value without next_values.
  Rollout r = terminated_rollout();
  r.truncated = {false, false, false, true};
  expect_all_near(gae(r, 0.9, 0.5).advantages, {1.85, 1.0, 5.415, 4.7});
  // Terminated at the last step: last_value is ignored, δ_3 = 4 − 2 = 2, A_2 = 3.3 + 0.9.
  r.truncated = {false, false, false, false};
  r.terminated = {false, true, false, true};
  expect_all_near(gae(r, 0.9, 0.5).advantages, {1.85, 1.0, 4.2, 2.0});
}

TEST(Gae, LambdaZeroIsTheTdErrors) {
  Rollout r = random_rollout(17);
  add_next_values(r, 17);
  const std::vector<double> delta = td_errors(r, 0.97);
  expect_all_near(gae(r, 0.97, 0.0).advantages, delta, 1e-15);
  // and the TD errors are r + γ V(s′) − V by hand on the small rollout
  expect_all_near(td_errors(terminated_rollout(), 0.9), {1.4, 1.0, 3.3, 4.7});
}

TEST(Gae, LambdaOneIsRewardToGoMinusTheBaseline) {
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    Rollout r = random_rollout(seed);
    add_next_values(r, seed);
    const std::vector<double> mc = subtract_baseline(reward_to_go(r, 0.97), r.values);
    expect_all_near(gae(r, 0.97, 1.0).advantages, mc, 1e-12);
    expect_all_near(gae(r, 0.97, 1.0).returns, reward_to_go(r, 0.97), 1e-12);
  }
  // And on the hand rollouts.
  expect_all_near(gae(terminated_rollout(), 0.9, 1.0).advantages,
                  {2.8 - 0.5, 2.0 - 1.0, 9.03 - 1.5, 6.7 - 2.0});
  expect_all_near(gae(truncated_rollout(), 0.9, 1.0).advantages,
                  {6.85 - 0.5, 6.5 - 1.0, 9.03 - 1.5, 6.7 - 2.0});
}

TEST(Advantage, NormalisationGivesMeanZeroStdOne) {
  // (1, 2, 3, 4, 10): mean 4, deviations (−3, −2, −1, 0, 6), variance 50/5 = 10.
  std::vector<double> a = {1, 2, 3, 4, 10};
  normalize_advantages(a);
  const double s = std::sqrt(10.0);
  expect_all_near(a, {-3 / s, -2 / s, -1 / s, 0.0, 6 / s}, 1e-8);
  double mean = std::accumulate(a.begin(), a.end(), 0.0) / 5.0;
  double var = 0.0;
  for (const double x : a) var += (x - mean) * (x - mean);
  EXPECT_NEAR(mean, 0.0, 1e-15);
  EXPECT_NEAR(std::sqrt(var / 5.0), 1.0, 1e-8);
  // A constant batch becomes zeros (ε keeps it finite).
  std::vector<double> c = {2.5, 2.5, 2.5};
  normalize_advantages(c);
  expect_all_near(c, {0.0, 0.0, 0.0});
  // A large random batch.
  Rng rng = make_rng(8);
  std::vector<double> big(1000);
  for (double& x : big) x = 5.0 + 3.0 * uniform01(rng);
  normalize_advantages(big);
  mean = std::accumulate(big.begin(), big.end(), 0.0) / 1000.0;
  var = 0.0;
  for (const double x : big) var += (x - mean) * (x - mean);
  EXPECT_NEAR(mean, 0.0, 1e-12);
  EXPECT_NEAR(std::sqrt(var / 1000.0), 1.0, 1e-7);
}

TEST(Advantage, RejectsBadInputs) {
  const Rollout ok = terminated_rollout();
  EXPECT_THROW(gae(ok, 1.1, 0.5), InvalidOption);
  EXPECT_THROW(gae(ok, 0.9, -0.1), InvalidOption);
  EXPECT_THROW(reward_to_go(ok, std::numeric_limits<double>::quiet_NaN()), InvalidOption);
  EXPECT_THROW(n_step_returns(ok, 0.9, 0), InvalidOption);
  EXPECT_THROW(reward_to_go(Rollout{}, 0.9), InvalidOption);  // no steps
  Rollout r = ok;
  r.values.pop_back();
  EXPECT_THROW(gae(r, 0.9, 0.5), InvalidOption);
  r = ok;
  r.truncated.push_back(false);
  EXPECT_THROW(td_errors(r, 0.9), InvalidOption);
  r = ok;
  r.rewards[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(reward_to_go(r, 0.9), InvalidOption);
  r = ok;
  r.last_value = std::numeric_limits<double>::infinity();
  EXPECT_THROW(gae(r, 0.9, 0.5), InvalidOption);
  r = ok;
  r.next_values = {1, 2};
  EXPECT_THROW(gae(r, 0.9, 0.5), InvalidOption);
  // A truncation before the last step needs next_values.
  r = truncated_rollout();
  r.next_values.clear();
  try {
    gae(r, 0.9, 0.5);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("step 1 is truncated"), std::string::npos) << e.what();
  }
  EXPECT_THROW(subtract_baseline({1, 2}, {1}), InvalidOption);
  std::vector<double> empty;
  EXPECT_THROW(normalize_advantages(empty), InvalidOption);
  std::vector<double> a = {1, 2};
  EXPECT_THROW(normalize_advantages(a, 0.0), InvalidOption);
  a = {1, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(normalize_advantages(a), InvalidOption);
}

}  // namespace
}  // namespace rl::deep
