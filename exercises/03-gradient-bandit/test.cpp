// Checks of exercise 03, from one update by hand to Figure 2.5.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "bandits/experiment.hpp"
#include "bandits/gradient_bandit.hpp"
#include "bandits/sampling.hpp"
#include "exercises/03-gradient-bandit/gradient_bandit.hpp"
#include "exercises/03-gradient-bandit/student_agent.hpp"
#include "exercises/support/exercise.hpp"

namespace rl::exercises {
namespace {

// ---------------------------------------------------------------------------------------------
// softmax_policy

TEST(SoftmaxPolicy, EqualPreferencesGiveTheUniformPolicy) {
  const std::vector<double> pi = softmax_policy({0.7, 0.7, 0.7, 0.7});
  ASSERT_EQ(pi.size(), 4u) << hint("one probability per arm");
  for (double p : pi) {
    EXPECT_NEAR(p, 0.25, 1e-12) << hint("with equal preferences every arm has e^H / (4 e^H) = 1/4");
  }
}

TEST(SoftmaxPolicy, IsEquation2_11ByHand) {
  // H = (0, ln 2, ln 3): e^H = (1, 2, 3), Σ = 6, π = (1/6, 2/6, 3/6).
  const std::vector<double> pi = softmax_policy({0.0, std::log(2.0), std::log(3.0)});
  ASSERT_EQ(pi.size(), 3u) << hint("one probability per arm");
  EXPECT_NEAR(pi[0], 1.0 / 6.0, 1e-12) << hint("π(a) = e^{H(a)} / Σ_b e^{H(b)}: here 1 / 6");
  EXPECT_NEAR(pi[1], 2.0 / 6.0, 1e-12) << hint("π(a) = e^{H(a)} / Σ_b e^{H(b)}: here 2 / 6");
  EXPECT_NEAR(pi[2], 3.0 / 6.0, 1e-12) << hint("π(a) = e^{H(a)} / Σ_b e^{H(b)}: here 3 / 6");
}

TEST(SoftmaxPolicy, DoesNotOverflowForLargePreferences) {
  // H = (1000, 1001): π = (1, e) / (1 + e) = (0.268941, 0.731059), though e^1000 overflows a
  // double; H = (−1000, −1001) has the same π reversed, though e^−1000 underflows to 0.
  const std::vector<double> big = softmax_policy({1000.0, 1001.0});
  ASSERT_EQ(big.size(), 2u) << hint("one probability per arm");
  EXPECT_NEAR(big[0], 0.2689414213699951, 1e-12) << hint(
      "e^1000 is infinite in a double, and inf / inf is NaN. Subtract max_b H(b) from "
      "every H before std::exp: π does not change, and the largest term becomes e^0 = 1");
  EXPECT_NEAR(big[1], 0.7310585786300049, 1e-12) << hint("the larger preference: e / (1 + e)");
  const std::vector<double> small = softmax_policy({-1000.0, -1001.0});
  ASSERT_EQ(small.size(), 2u) << hint("one probability per arm");
  EXPECT_NEAR(small[0], 0.7310585786300049, 1e-12)
      << hint("e^−1000 is 0 in a double, and 0 / 0 is NaN: subtract max_b H(b) first");
}

// ---------------------------------------------------------------------------------------------
// gradient_bandit_update

TEST(GradientBanditUpdate, IsEquation2_12ByHand) {
  // H = 0, π = 1/3 each, A = 1, R = 2, R̄ = 0.5, α = 0.1: α (R − R̄) = 0.15, so
  //   H(1) = 0 + 0.15 (1 − 1/3) = 0.1,   H(0) = H(2) = 0 − 0.15 / 3 = −0.05.
  const std::vector<double> h =
      gradient_bandit_update({0.0, 0.0, 0.0}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 1, 2.0, 0.5, 0.1);
  ASSERT_EQ(h.size(), 3u) << hint("return the new preference of every arm");
  EXPECT_NEAR(h[1], 0.1, 1e-12) << hint(
      "the pulled arm moves by α (R − R̄)(1 − π(A)) = 0.1 · 1.5 · 2/3");
  EXPECT_NEAR(h[0], -0.05, 1e-12) << hint(
      "every other arm moves the other way, by −α (R − R̄) π(a) = −0.1 · 1.5 · 1/3: eq. "
      "2.12 updates all the arms, not only the pulled one");
  EXPECT_NEAR(h[2], -0.05, 1e-12) << hint("the last arm is updated too");
}

TEST(GradientBanditUpdate, BelowTheBaselineThePulledArmLoses) {
  // H = (ln 2, 0, 0), so π = (2, 1, 1) / 4 = (0.5, 0.25, 0.25). A = 0, R = 0, R̄ = 1, α = 0.5:
  // α (R − R̄) = −0.5, so
  //   H(0) = ln 2 − 0.5 · 0.5 = 0.443147,   H(1) = H(2) = 0 + 0.5 · 0.25 = 0.125.
  const std::vector<double> h =
      gradient_bandit_update({std::log(2.0), 0.0, 0.0}, {0.5, 0.25, 0.25}, 0, 0.0, 1.0, 0.5);
  ASSERT_EQ(h.size(), 3u) << hint("return the new preference of every arm");
  EXPECT_NEAR(h[0], std::log(2.0) - 0.25, 1e-12) << hint(
      "a reward below the baseline lowers the pulled arm: the factor is R − R̄ = −1, "
      "not R̄ − R");
  EXPECT_NEAR(h[1], 0.125, 1e-12) << hint(
      "the other arms gain when the pulled one disappoints: −α (R − R̄) π(a) = +0.125");
  EXPECT_NEAR(h[2], 0.125, 1e-12) << hint("the last arm is updated too");
}

TEST(GradientBanditUpdate, WithoutABaselineEveryRewardPushesThePulledArmUp) {
  // R̄ = 0, H = 0, π = 1/3 each, A = 0, R = 4, α = 0.1: H(0) = 0.4 · 2/3 = 0.266667 and
  // H(1) = H(2) = −0.4 / 3 = −0.133333. The changes sum to 0: Σ_a (1[a = A] − π(a)) = 0.
  const std::vector<double> h =
      gradient_bandit_update({0.0, 0.0, 0.0}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 0, 4.0, 0.0, 0.1);
  ASSERT_EQ(h.size(), 3u) << hint("return the new preference of every arm");
  EXPECT_NEAR(h[0], 0.4 * 2.0 / 3.0, 1e-12) << hint("α R (1 − π(A)) with R̄ = 0");
  EXPECT_NEAR(h[1], -0.4 / 3.0, 1e-12) << hint("−α R π(a) with R̄ = 0");
  EXPECT_NEAR(h[0] + h[1] + h[2], 0.0, 1e-12)
      << hint("eq. 2.12 leaves the sum of the preferences unchanged");
}

// Your functions inside an agent, step by step beside the toolkit's rl::bandits::GradientBandit
// on the same arms and rewards: the preferences and π must agree after every update.
void expect_same_as_toolkit(bool baseline) {
  const int k = 5;
  const double alpha = 0.2;
  bandits::GradientBandit toolkit(k, {.alpha = alpha, .baseline = baseline});
  StudentGradientBandit yours(k, alpha, baseline);
  Rng choose = make_rng(31);
  Rng rewards = make_rng(32);
  for (int t = 1; t <= 200; ++t) {
    const int arm = toolkit.select(choose);
    const double r = 1.0 + 0.5 * arm + bandits::standard_normal(rewards);
    toolkit.update(arm, r);
    yours.update(arm, r);
    for (std::size_t a = 0; a < static_cast<std::size_t>(k); ++a) {
      ASSERT_NEAR(yours.preferences()[a], toolkit.preferences()[a], 1e-10)
          << "H(" << a << ") after step " << t << " (arm " << arm << " pulled"
          << (baseline ? ", baseline)" : ", no baseline)")
          << hint(
                 "your preferences drift from the toolkit's GradientBandit: check eq. 2.12 on "
                 "every arm, with the π that was used to pick the arm");
    }
    for (std::size_t a = 0; a < static_cast<std::size_t>(k); ++a) {
      ASSERT_NEAR(yours.probabilities()[a], toolkit.probabilities()[a], 1e-10)
          << "π(" << a << ") after step " << t
          << hint("the preferences agree but π does not: π is the soft-max of H, eq. 2.11");
    }
  }
}

TEST(GradientBanditUpdate, FollowsTheToolkitWithTheBaseline) {
  expect_same_as_toolkit(true);
}

TEST(GradientBanditUpdate, FollowsTheToolkitWithoutTheBaseline) {
  expect_same_as_toolkit(false);
}

// ---------------------------------------------------------------------------------------------
// Figure 2.5

TEST(Figure2_5, TheBaselineHelps) {
  // S&B Figure 2.5: 2000 testbeds with q*(a) ~ N(4, 1), 1000 steps. With the baseline, α = 0.1
  // picks the optimal arm about 80% of the time by step 1000 and α = 0.4 a little less; without
  // it both are far lower, α = 0.4 lowest. Over the last 100 steps and 2000 runs the standard
  // errors are below 0.01, so the bands are the book's reading, not the noise.
  const bandits::ExperimentResult r = bandits::run_experiment(
      {.mean_offset = 4.0},
      {StudentGradientBandit(10, 0.1, true), StudentGradientBandit(10, 0.4, true),
       StudentGradientBandit(10, 0.1, false), StudentGradientBandit(10, 0.4, false)},
      {.runs = 2000, .steps = 1000, .seed = 1});
  auto late = [&](std::size_t i) {
    const std::vector<double>& v = r.agents[i].optimal.mean;
    return std::accumulate(v.end() - 100, v.end(), 0.0) / 100.0;
  };
  EXPECT_NEAR(late(0), 0.82, 0.08) << hint(
      "α = 0.1 with the baseline should pick the optimal arm about 80% of the time by "
      "step 1000 (Figure 2.5)");
  EXPECT_GT(late(0), late(2) + 0.2)
      << hint("without the baseline α = 0.1 should do much worse: all rewards are near +4");
  EXPECT_GT(late(1), late(3) + 0.2)
      << hint("without the baseline α = 0.4 should do much worse than with it");
  EXPECT_LT(late(3), 0.45) << hint("α = 0.4 without the baseline is the lowest curve of Fig 2.5");
}

}  // namespace
}  // namespace rl::exercises
