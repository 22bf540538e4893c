// The normal, gamma and beta samplers against the distributions' known moments and quantiles.
#include "bandits/sampling.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace rl::bandits {
namespace {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

TEST(StandardNormal, MeanVarianceAndEqualProbabilityBins) {
  // 200 000 samples, 50 bins of probability 1/50 each under Φ. A correct sampler gives a
  // chi-square statistic with 49 degrees of freedom: above 85.4 with probability 0.001. The
  // seed is fixed; a broken layer, wedge or tail moves whole bins by hundreds of counts.
  Rng rng = make_rng(2024);
  const int n = 200000;
  const int bins = 50;
  std::vector<int> count(bins, 0);
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(rng);
    sum += z;
    sum_sq += z * z;
    const int b = std::min(bins - 1, static_cast<int>(normal_cdf(z) * bins));
    ++count[b];
  }
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(n));            // SE of the mean: 1/sqrt(n)
  EXPECT_NEAR(variance, 1.0, 4.0 * std::sqrt(2.0 / n));  // SE of the variance: sqrt(2/n)
  const double expected = static_cast<double>(n) / bins;
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 85.4);
}

TEST(StandardNormal, TailBeyondTheZigguratBase) {
  // P(|Z| > 3.442619855899) = 2·0.00028805 (erfc); with 10^6 samples the expected count is 576
  // with a standard deviation of 24: ±5 SD.
  Rng rng = make_rng(7);
  const int n = 1000000;
  int tail = 0;
  for (int i = 0; i < n; ++i) {
    if (std::abs(standard_normal(rng)) > 3.442619855899) ++tail;
  }
  EXPECT_NEAR(tail, 576.1, 5 * 24.0);
}

TEST(StandardNormal, SameSeedSameNumbers) {
  Rng a = make_rng(5);
  Rng b = make_rng(5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(standard_normal(a), standard_normal(b));
}

TEST(SampleGamma, MeanAndVarianceEqualTheShape) {
  // Gamma(k, 1) has mean k and variance k. 100 000 samples: SE of the mean sqrt(k/n).
  for (double shape : {0.5, 1.0, 2.5, 10.0}) {
    Rng rng = make_rng(11);
    const int n = 100000;
    double sum = 0.0, sum_sq = 0.0;
    for (int i = 0; i < n; ++i) {
      const double x = sample_gamma(shape, rng);
      ASSERT_GT(x, 0.0);
      sum += x;
      sum_sq += x * x;
    }
    const double mean = sum / n;
    EXPECT_NEAR(mean, shape, 4.0 * std::sqrt(shape / n)) << "shape " << shape;
    EXPECT_NEAR(sum_sq / n - mean * mean, shape, 0.05 * shape + 0.02) << "shape " << shape;
  }
}

TEST(SampleBeta, MomentsOfBeta2And5) {
  // Beta(2, 5): mean 2/7, variance ab / ((a+b)^2 (a+b+1)) = 10/392. SE of the mean
  // sqrt(0.0255/n) = 0.0005 for n = 100 000.
  Rng rng = make_rng(3);
  const int n = 100000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = sample_beta(2.0, 5.0, rng);
    ASSERT_GE(x, 0.0);
    ASSERT_LE(x, 1.0);
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 2.0 / 7.0, 0.002);
  EXPECT_NEAR(sum_sq / n - mean * mean, 10.0 / 392.0, 0.001);
}

}  // namespace
}  // namespace rl::bandits
