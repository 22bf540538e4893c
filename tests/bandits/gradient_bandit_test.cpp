#include "bandits/gradient_bandit.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

TEST(GradientBandit, PreferencesFollowEquation2_12ByHand) {
  // 3 arms, α = 0.1, with baseline. Hand computation of eq. 2.12 (π from eq. 2.11):
  //  t=1: A=0, R=1. R̄_1 = R_1 = 1, so R − R̄ = 0: H stays 0.
  //  t=2: A=1, R=3. R̄_2 = 1, α(R − R̄) = 0.2, π = 1/3 each:
  //       H = (−0.2/3, 0.2·2/3, −0.2/3) = (−0.0666667, 0.1333333, −0.0666667)
  //       π = (0.3104238, 0.3791525, 0.3104238)
  //  t=3: A=2, R=0. R̄_3 = (1 + 3)/2 = 2, α(R − R̄) = −0.2:
  //       H0 = −0.0666667 + 0.2·0.3104238 = −0.0045819
  //       H1 =  0.1333333 + 0.2·0.3791525 =  0.2091638
  //       H2 = −0.0666667 − 0.2·(1 − 0.3104238) = −0.2045819
  GradientBandit agent(3, {.alpha = 0.1, .baseline = true});
  ArmUpdate u = agent.update(0, 1.0);
  EXPECT_DOUBLE_EQ(u.baseline, 1.0);
  EXPECT_EQ(agent.preferences(), (std::vector<double>{0.0, 0.0, 0.0}));
  u = agent.update(1, 3.0);
  EXPECT_DOUBLE_EQ(u.baseline, 1.0);
  EXPECT_NEAR(agent.preferences()[0], -0.0666667, 1e-7);
  EXPECT_NEAR(agent.preferences()[1], 0.1333333, 1e-7);
  EXPECT_NEAR(agent.preferences()[2], -0.0666667, 1e-7);
  EXPECT_NEAR(agent.probabilities()[1], 0.3791525, 1e-7);
  EXPECT_NEAR(agent.probabilities()[0], 0.3104238, 1e-7);
  u = agent.update(2, 0.0);
  EXPECT_DOUBLE_EQ(u.baseline, 2.0);
  EXPECT_NEAR(u.old_estimate, -0.0666667, 1e-7);
  EXPECT_NEAR(agent.preferences()[0], -0.0045819, 1e-7);
  EXPECT_NEAR(agent.preferences()[1], 0.2091638, 1e-7);
  EXPECT_NEAR(agent.preferences()[2], -0.2045819, 1e-7);
  EXPECT_NEAR(agent.probabilities()[0], 0.3271140, 1e-7);
  EXPECT_NEAR(agent.probabilities()[1], 0.4050678, 1e-7);
  EXPECT_NEAR(agent.probabilities()[2], 0.2678183, 1e-7);
  EXPECT_DOUBLE_EQ(agent.average_reward(), 4.0 / 3.0);
  // Eq. 2.12 moves the preferences by α(R − R̄)(1[a = A] − π(a)), which sums to 0 over a.
  EXPECT_NEAR(agent.preferences()[0] + agent.preferences()[1] + agent.preferences()[2], 0.0, 1e-15);
}

TEST(GradientBandit, WithoutBaselineTheRewardItselfDrivesTheUpdate) {
  // R̄ = 0: A = 0, R = 1, α = 0.1: H0 = 0.1·(1 − 1/3) = 0.0666667, H1 = H2 = −0.1/3.
  GradientBandit agent(3, {.alpha = 0.1, .baseline = false});
  const ArmUpdate u = agent.update(0, 1.0);
  EXPECT_DOUBLE_EQ(u.baseline, 0.0);
  EXPECT_NEAR(agent.preferences()[0], 0.0666667, 1e-7);
  EXPECT_NEAR(agent.preferences()[1], -0.0333333, 1e-7);
  EXPECT_NEAR(agent.preferences()[2], -0.0333333, 1e-7);
}

TEST(GradientBandit, SelectSamplesFromPi) {
  // After the hand example π = (0.3271, 0.4051, 0.2678). 100 000 draws: SE ≤ 0.0016; ±0.008.
  GradientBandit agent(3, {.alpha = 0.1});
  agent.update(0, 1.0);
  agent.update(1, 3.0);
  agent.update(2, 0.0);
  Rng rng = make_rng(4);
  std::vector<int> count(3, 0);
  const int n = 100000;
  for (int i = 0; i < n; ++i) ++count[agent.select(rng)];
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(count[a] / static_cast<double>(n), agent.probabilities()[a], 0.008);
  }
}

TEST(GradientBandit, StartsUniformAndValidates) {
  GradientBandit agent(4);
  for (double p : agent.probabilities()) EXPECT_DOUBLE_EQ(p, 0.25);
  agent.update(1, 5.0);
  agent.update(1, 7.0);
  agent.reset();
  EXPECT_EQ(agent.preferences(), (std::vector<double>(4, 0.0)));
  EXPECT_EQ(agent.steps(), 0);
  EXPECT_EQ(agent.name(), "gradient alpha=0.1");
  EXPECT_EQ(GradientBandit(2, {.alpha = 0.4, .baseline = false}).name(),
            "gradient alpha=0.4 no baseline");
  EXPECT_THROW(GradientBandit(3, {.alpha = 0.0}), InvalidOption);
}

TEST(GradientBandit, HugePreferencesDoNotOverflow) {
  GradientBandit agent(2, {.alpha = 100.0, .baseline = false});
  for (int i = 0; i < 20; ++i) agent.update(0, 1000.0);
  EXPECT_NEAR(agent.probabilities()[0], 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(agent.probabilities()[1]));
}

}  // namespace
}  // namespace rl::bandits
