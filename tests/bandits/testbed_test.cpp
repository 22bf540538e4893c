#include "bandits/testbed.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

TEST(Testbed, KnowsTheOptimalArm) {
  Testbed bed(ArmKind::Gaussian, {0.2, 1.5, -0.3, 1.5}, 1.0);
  EXPECT_EQ(bed.arms(), 4);
  EXPECT_EQ(bed.optimal_arm(), 1);  // lowest index among the tied best
  EXPECT_DOUBLE_EQ(bed.optimal_mean(), 1.5);
  EXPECT_TRUE(bed.is_optimal(1));
  EXPECT_TRUE(bed.is_optimal(3));
  EXPECT_FALSE(bed.is_optimal(0));
  EXPECT_TRUE(bed.stationary());
}

TEST(Testbed, GaussianRewardsHaveTheArmsMeanAndSd) {
  // 100 000 rewards of N(0.7, 2^2): SE of the mean 2/sqrt(n) = 0.0063.
  Testbed bed(ArmKind::Gaussian, {0.0, 0.7}, 2.0);
  Rng rng = make_rng(1);
  const int n = 100000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = bed.pull(1, rng);
    sum += r;
    sum_sq += r * r;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.7, 0.03);
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 2.0, 0.03);
}

TEST(Testbed, ZeroNoiseGivesTheMeanExactly) {
  Testbed bed(ArmKind::Gaussian, {0.25, -1.0}, 0.0);
  Rng rng = make_rng(1);
  EXPECT_EQ(bed.pull(0, rng), 0.25);
  EXPECT_EQ(bed.pull(1, rng), -1.0);
}

TEST(Testbed, BernoulliRewardsAreZeroOrOneWithTheArmsProbability) {
  // 100 000 pulls of p = 0.3: SE sqrt(0.21/n) = 0.0014.
  Testbed bed(ArmKind::Bernoulli, {0.3, 0.9});
  Rng rng = make_rng(2);
  const int n = 100000;
  int ones = 0;
  for (int i = 0; i < n; ++i) {
    const double r = bed.pull(0, rng);
    ASSERT_TRUE(r == 0.0 || r == 1.0);
    ones += r == 1.0 ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(ones) / n, 0.3, 0.007);
}

TEST(Testbed, RandomWalkMovesEveryMeanAndTracksTheBest) {
  // Exercise 2.5: equal starts, steps N(0, 0.01^2). After 10 000 steps each mean has moved by
  // N(0, 10000 · 0.01^2) = N(0, 1): all ten staying within 1e-3 of the start is impossible.
  Testbed bed(ArmKind::Gaussian, std::vector<double>(10, 0.0), 1.0, 0.01);
  EXPECT_FALSE(bed.stationary());
  Rng rng = make_rng(3);
  for (int t = 0; t < 10000; ++t) bed.advance(rng);
  int moved = 0;
  double best = -1e300;
  for (int a = 0; a < 10; ++a) {
    if (std::abs(bed.mean(a)) > 1e-3) ++moved;
    best = std::max(best, bed.mean(a));
  }
  EXPECT_EQ(moved, 10);
  EXPECT_EQ(bed.optimal_mean(), best);
  EXPECT_EQ(bed.mean(bed.optimal_arm()), best);
}

TEST(Testbed, BernoulliRandomWalkStaysInUnitInterval) {
  Testbed bed(ArmKind::Bernoulli, {0.01, 0.99}, 1.0, 0.2);
  Rng rng = make_rng(4);
  for (int t = 0; t < 1000; ++t) {
    bed.advance(rng);
    for (double m : bed.means()) {
      ASSERT_GE(m, 0.0);
      ASSERT_LE(m, 1.0);
    }
  }
}

TEST(Testbed, RejectsBadArms) {
  EXPECT_THROW(Testbed(ArmKind::Gaussian, {}), InvalidOption);
  EXPECT_THROW(Testbed(ArmKind::Bernoulli, {0.5, 1.2}), InvalidOption);
  EXPECT_THROW(Testbed(ArmKind::Gaussian, {0.0}, -1.0), InvalidOption);
  EXPECT_THROW(Testbed(ArmKind::Gaussian, {NAN}), InvalidOption);
  try {
    Testbed(ArmKind::Bernoulli, {0.5, 1.2});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("means[1] = 1.2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
  }
}

TEST(MakeTestbed, TenArmedTestbedMeansAreStandardNormal) {
  // S&B §2.3: q*(a) ~ N(0, 1). 2000 testbeds × 10 arms: SE of the mean 1/sqrt(20000) = 0.007.
  TestbedOptions options;
  Rng rng = make_rng(5);
  double sum = 0.0, sum_sq = 0.0, best = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Testbed bed = make_testbed(options, rng);
    ASSERT_EQ(bed.arms(), 10);
    for (double m : bed.means()) {
      sum += m;
      sum_sq += m * m;
    }
    best += bed.optimal_mean();
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.03);
  EXPECT_NEAR(sum_sq / 20000, 1.0, 0.05);
  // E[max of 10 standard normals] = 1.5388 (order statistics; the plateau of Fig 2.2's
  // best possible average reward). SD of the max ≈ 0.59, SE over 2000 ≈ 0.013.
  EXPECT_NEAR(best / 2000, 1.5388, 0.05);
}

TEST(MakeTestbed, OffsetFixedMeansAndBernoulli) {
  Rng rng = make_rng(6);
  TestbedOptions shifted{.arms = 10, .mean_offset = 4.0, .means_sd = 0.0};
  const Testbed flat = make_testbed(shifted, rng);
  for (double m : flat.means()) EXPECT_EQ(m, 4.0);
  TestbedOptions fixed{.arms = 2, .fixed_means = {0.1, 0.2}};
  EXPECT_EQ(make_testbed(fixed, rng).means(), (std::vector<double>{0.1, 0.2}));
  TestbedOptions bernoulli{.arms = 5, .kind = ArmKind::Bernoulli};
  const Testbed coins = make_testbed(bernoulli, rng);
  for (double m : coins.means()) {
    EXPECT_GE(m, 0.0);
    EXPECT_LT(m, 1.0);
  }
}

TEST(MakeTestbed, ValidatesOptions) {
  EXPECT_THROW(validate(TestbedOptions{.arms = 0}), InvalidOption);
  EXPECT_THROW(validate(TestbedOptions{.arms = 3, .fixed_means = {1.0}}), InvalidOption);
  EXPECT_THROW(validate(TestbedOptions{.walk_sd = -0.1}), InvalidOption);
  EXPECT_NO_THROW(validate(TestbedOptions{}));
  EXPECT_NE(describe(TestbedOptions{}).find("q*(a) ~ N(0, 1)"), std::string::npos);
}

}  // namespace
}  // namespace rl::bandits
