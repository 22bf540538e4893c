// Checks of exercise 20, from the two extremes of λ to the toolkit's GAE on random rollouts.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "core/rng.hpp"
#include "deep/advantages.hpp"
#include "exercises/20-gae/gae.hpp"
#include "exercises/support/exercise.hpp"

namespace rl::exercises {
namespace {

// The 3-step rollout worked by hand below: the episode ends at a terminal state after step 1,
// step 2 starts the next one, which the end of the rollout cuts.
const std::vector<double> kRewards = {1.0, 2.0, 3.0};
const std::vector<double> kValues = {0.5, 1.0, 2.0};
const std::vector<bool> kDones = {false, true, false};
constexpr double kLastValue = 4.0;
constexpr double kGamma = 0.9;

struct RandomRollout {
  std::vector<double> rewards, values;
  std::vector<bool> dones;
  double last_value = 0.0;
};

RandomRollout random_rollout(Rng& rng, int steps) {
  RandomRollout r;
  for (int t = 0; t < steps; ++t) {
    r.rewards.push_back(4.0 * uniform01(rng) - 2.0);
    r.values.push_back(10.0 * uniform01(rng) - 5.0);
    r.dones.push_back(uniform01(rng) < 0.25);
  }
  r.last_value = 10.0 * uniform01(rng) - 5.0;
  return r;
}

deep::Rollout toolkit_rollout(const RandomRollout& r) {
  return {.rewards = r.rewards,
          .values = r.values,
          .terminated = r.dones,
          .truncated = std::vector<bool>(r.rewards.size(), false),
          .last_value = r.last_value,
          .next_values = {}};
}

TEST(TdResiduals, ThreeStepsByHand) {
  // δ_0 = 1 + 0.9·V(s_1) − V(s_0) = 1 + 0.9·1.0 − 0.5 = 1.4
  // δ_1 = 2 + 0 − 1.0 = 1.0   (done: the terminal state is worth 0; values[2] is another episode)
  // δ_2 = 3 + 0.9·last_value − 2.0 = 3 + 3.6 − 2 = 4.6
  const std::vector<double> d = gae_td_residuals(kRewards, kValues, kDones, kLastValue, kGamma);
  ASSERT_EQ(d.size(), 3u) << hint("one residual per step of the rollout");
  EXPECT_NEAR(d[0], 1.4, 1e-12) << hint("δ_0 = r_0 + γ V(s_1) − V(s_0), V(s_1) = values[1]");
  EXPECT_NEAR(d[1], 1.0, 1e-12) << hint(
      "step 1 reaches a terminal state: no γ V(s_2) term; values[2] is the first state of the "
      "next episode");
  EXPECT_NEAR(d[2], 4.6, 1e-12) << hint(
      "the last step bootstraps from last_value = V(s_T): the rollout was cut, the episode goes "
      "on");
}

TEST(Gae, ThreeStepsWithAnEpisodeEndByHand) {
  // γλ = 0.9·0.5 = 0.45. Backwards:
  //   A_2 = δ_2 = 4.6
  //   A_1 = δ_1 = 1.0                (the episode ends at step 1: nothing from A_2)
  //   A_0 = δ_0 + 0.45·A_1 = 1.4 + 0.45 = 1.85
  const std::vector<double> a = gae_advantages(kRewards, kValues, kDones, kLastValue, kGamma, 0.5);
  ASSERT_EQ(a.size(), 3u) << hint("one advantage per step of the rollout");
  EXPECT_NEAR(a[2], 4.6, 1e-12) << hint(
      "the last step: A_{T−1} = δ_{T−1}, with δ bootstrapping from last_value");
  EXPECT_NEAR(a[1], 1.0, 1e-12) << hint(
      "step 1 ends its episode: A_1 = δ_1, the sum must not reach into the next episode's A_2");
  EXPECT_NEAR(a[0], 1.85, 1e-12) << hint("A_0 = δ_0 + γλ A_1 = 1.4 + 0.45·1.0");
}

TEST(Gae, LambdaZeroIsTheTdError) {
  // λ = 0: A_t = δ_t, the toolkit's one-step TD errors.
  Rng rng = make_rng(3);
  for (int k = 0; k < 50; ++k) {
    const RandomRollout r = random_rollout(rng, 1 + uniform_int(rng, 20));
    const std::vector<double> a =
        gae_advantages(r.rewards, r.values, r.dones, r.last_value, 0.95, 0.0);
    const std::vector<double> delta = deep::td_errors(toolkit_rollout(r), 0.95);
    ASSERT_EQ(a.size(), delta.size()) << hint("one advantage per step of the rollout");
    for (std::size_t t = 0; t < a.size(); ++t) {
      ASSERT_NEAR(a[t], delta[t], 1e-12)
          << "rollout " << k << ", step " << t << hint("with lambda = 0, A_t is δ_t alone");
    }
  }
}

TEST(Gae, LambdaOneIsTheDiscountedReturnMinusTheValue) {
  // λ = 1: A_t = G_t − V(s_t), with G_t = Σ_l γ^l r_{t+l} up to the end of the episode, plus
  // γ^k last_value if the rollout cuts the episode. G_t is summed here forwards, by brute force.
  Rng rng = make_rng(4);
  const double gamma = 0.9;
  for (int k = 0; k < 50; ++k) {
    const RandomRollout r = random_rollout(rng, 1 + uniform_int(rng, 20));
    const std::size_t n = r.rewards.size();
    const std::vector<double> a =
        gae_advantages(r.rewards, r.values, r.dones, r.last_value, gamma, 1.0);
    ASSERT_EQ(a.size(), n) << hint("one advantage per step of the rollout");
    for (std::size_t t = 0; t < n; ++t) {
      double g = 0.0;
      double discount = 1.0;
      std::size_t i = t;
      for (;; ++i) {
        g += discount * r.rewards[i];
        discount *= gamma;
        if (r.dones[i]) break;
        if (i + 1 == n) {
          g += discount * r.last_value;
          break;
        }
      }
      ASSERT_NEAR(a[t], g - r.values[t], 1e-10)
          << "rollout " << k << ", step " << t
          << hint(
                 "with lambda = 1 the V terms telescope: A_t = G_t − V(s_t), G_t stopping at "
                 "the episode's end and bootstrapping from last_value when the rollout is cut");
    }
  }
}

TEST(Gae, EqualsTheToolkitOnRandomRollouts) {
  Rng rng = make_rng(5);
  for (int k = 0; k < 200; ++k) {
    const RandomRollout r = random_rollout(rng, 1 + uniform_int(rng, 40));
    const double gamma = uniform01(rng);
    const double lambda = uniform01(rng);
    const std::vector<double> a =
        gae_advantages(r.rewards, r.values, r.dones, r.last_value, gamma, lambda);
    const std::vector<double> expected = deep::gae(toolkit_rollout(r), gamma, lambda).advantages;
    ASSERT_EQ(a.size(), expected.size()) << hint("one advantage per step of the rollout");
    for (std::size_t t = 0; t < a.size(); ++t) {
      ASSERT_NEAR(a[t], expected[t], 1e-10)
          << "rollout " << k << " (" << a.size() << " steps), step " << t << ", gamma " << gamma
          << ", lambda " << lambda
          << hint(
                 "A_t = δ_t + γλ (1 − done_t) A_{t+1}: check the reset at episode ends and the "
                 "bootstrap from last_value at the last step");
    }
  }
}

}  // namespace
}  // namespace rl::exercises
