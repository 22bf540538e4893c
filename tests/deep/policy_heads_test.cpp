// Policy heads: log-probs and entropies against closed forms computed by hand, gradients and the
// tanh-squash correction against central finite differences, sampling frequencies and moments at
// a fixed seed, and input validation.
//
// Finite differences: with h = 1e-5 the central difference has truncation error O(h² f‴) ≈ 1e-10
// and rounding error O(ε_mach |f| / h) ≈ 1e-11 for the O(1) functions here, so a tolerance of
// 1e-6 (relative to max(1, |f′|)) leaves a margin of about 10⁴ and still catches any wrong term.
#include "deep/policy_heads.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

constexpr double kH = 1e-5;
constexpr double kFdTolerance = 1e-6;

Eigen::MatrixXd uniform_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double lo,
                               double hi) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = lo + (hi - lo) * uniform01(rng);
  }
  return m;
}

void expect_near_fd(double analytic, double numeric, const char* what) {
  EXPECT_NEAR(analytic, numeric, kFdTolerance * std::max(1.0, std::abs(numeric))) << what;
}

// ----------------------------------- categorical ---------------------------------------

// Logits (0, ln 2, ln 3): softmax = (1, 2, 3)/6.
const Eigen::Vector3d kHandLogits(0.0, std::numbers::ln2, std::log(3.0));

TEST(CategoricalHead, LogProbOfHandLogits) {
  const Eigen::MatrixXd z = kHandLogits;
  // log(1/6) = −1.791759, log(2/6) = −1.098612, log(3/6) = −0.693147
  EXPECT_NEAR(categorical_log_prob(z, {0})[0], -1.791759469228055, 1e-12);
  EXPECT_NEAR(categorical_log_prob(z, {1})[0], -1.0986122886681098, 1e-12);
  EXPECT_NEAR(categorical_log_prob(z, {2})[0], -0.6931471805599453, 1e-12);
  // A batch of three columns, one action each, and a shift of every logit by 1000 (softmax is
  // shift invariant; a naive exp would overflow).
  Eigen::MatrixXd batch(3, 3);
  batch << kHandLogits, kHandLogits.array() + 1000.0, kHandLogits.array() - 1000.0;
  const Eigen::VectorXd lp = categorical_log_prob(batch, {2, 0, 1});
  EXPECT_NEAR(lp[0], -0.6931471805599453, 1e-12);
  EXPECT_NEAR(lp[1], -1.791759469228055, 1e-12);
  EXPECT_NEAR(lp[2], -1.0986122886681098, 1e-12);
}

TEST(CategoricalHead, EntropyOfHandLogits) {
  // H = (1/6) ln 6 + (1/3) ln 3 + (1/2) ln 2 = 0.298627 + 0.366204 + 0.346574 = 1.011404
  EXPECT_NEAR(categorical_entropy(Eigen::MatrixXd(kHandLogits))[0], 1.0114042647073518, 1e-12);
  // Uniform over 4 actions: ln 4; a near-deterministic column: ≈ 0.
  Eigen::MatrixXd z(4, 2);
  z << 0, 0, 0, -800, 0, -800, 0, -800;
  const Eigen::VectorXd h = categorical_entropy(z);
  EXPECT_NEAR(h[0], std::log(4.0), 1e-12);
  EXPECT_NEAR(h[1], 0.0, 1e-12);
}

TEST(CategoricalHead, MaskRemovesIllegalActions) {
  const Eigen::MatrixXd z = kHandLogits;
  const Eigen::MatrixXd mask = Eigen::Vector3d(1, 1, 0);  // action 2 illegal: probs (1/3, 2/3)
  EXPECT_NEAR(categorical_log_prob(z, {0}, &mask)[0], std::log(1.0 / 3.0), 1e-12);
  EXPECT_NEAR(categorical_log_prob(z, {1}, &mask)[0], std::log(2.0 / 3.0), 1e-12);
  // H = (1/3) ln 3 + (2/3) ln(3/2) = 0.636514
  EXPECT_NEAR(categorical_entropy(z, &mask)[0], 0.6365141682948128, 1e-12);
  const Eigen::MatrixXd lp = categorical_log_probs(z, &mask);
  EXPECT_EQ(lp(2, 0), -std::numeric_limits<double>::infinity());
  const Eigen::MatrixXd g = categorical_log_prob_gradient(z, {1}, &mask);
  EXPECT_NEAR(g(0, 0), -1.0 / 3.0, 1e-12);  // 1[i = a] − π_i
  EXPECT_NEAR(g(1, 0), 1.0 - 2.0 / 3.0, 1e-12);
  EXPECT_EQ(g(2, 0), 0.0);
  EXPECT_EQ(categorical_entropy_gradient(z, &mask)(2, 0), 0.0);
  EXPECT_THROW(categorical_log_prob(z, {2}, &mask), InvalidOption);  // a masked action
}

TEST(CategoricalHead, LogProbGradientMatchesFiniteDifferences) {
  Rng rng = make_rng(11);
  const Eigen::MatrixXd z = uniform_matrix(4, 3, rng, -2.0, 2.0);
  const std::vector<Action> actions = {3, 0, 2};
  Eigen::MatrixXd mask = Eigen::MatrixXd::Ones(4, 3);
  mask(1, 1) = 0.0;  // column 1 without action 1
  for (const Eigen::MatrixXd* m :
       {static_cast<const Eigen::MatrixXd*>(nullptr), static_cast<const Eigen::MatrixXd*>(&mask)}) {
    const Eigen::MatrixXd g = categorical_log_prob_gradient(z, actions, m);
    for (Eigen::Index j = 0; j < z.cols(); ++j) {
      for (Eigen::Index i = 0; i < z.rows(); ++i) {
        Eigen::MatrixXd plus = z, minus = z;
        plus(i, j) += kH;
        minus(i, j) -= kH;
        const double fd = (categorical_log_prob(plus, actions, m)[j] -
                           categorical_log_prob(minus, actions, m)[j]) /
                          (2.0 * kH);
        expect_near_fd(g(i, j), fd, "d log pi / d z");
      }
    }
  }
}

TEST(CategoricalHead, EntropyGradientMatchesFiniteDifferences) {
  Rng rng = make_rng(12);
  const Eigen::MatrixXd z = uniform_matrix(5, 2, rng, -3.0, 3.0);
  const Eigen::MatrixXd g = categorical_entropy_gradient(z);
  for (Eigen::Index j = 0; j < z.cols(); ++j) {
    for (Eigen::Index i = 0; i < z.rows(); ++i) {
      Eigen::MatrixXd plus = z, minus = z;
      plus(i, j) += kH;
      minus(i, j) -= kH;
      const double fd = (categorical_entropy(plus)[j] - categorical_entropy(minus)[j]) / (2.0 * kH);
      expect_near_fd(g(i, j), fd, "dH / dz");
    }
  }
}

TEST(CategoricalHead, SamplingFrequenciesPassChiSquare) {
  // 60,000 draws from (1/6, 2/6, 3/6). Under a correct sampler the Pearson statistic
  // Σ (O − E)²/E is χ² with 2 degrees of freedom, whose 99.9% quantile is −2 ln 0.001 = 13.82:
  // a correct sampler fails with probability 0.001 over seeds (and this seed is fixed). A sampler
  // off by 0.01 in one probability gives an expected statistic of about 60000·0.01²/(1/6) ≈ 36.
  constexpr int kDraws = 60000;
  const Eigen::MatrixXd z = kHandLogits.replicate(1, kDraws);
  Rng rng = make_rng(2024);
  const std::vector<Action> a = categorical_sample(z, rng);
  std::array<int, 3> counts{};
  for (const Action x : a) ++counts[static_cast<std::size_t>(x)];
  const std::array<double, 3> p = {1.0 / 6.0, 2.0 / 6.0, 3.0 / 6.0};
  double chi2 = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double expected = kDraws * p[i];
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  EXPECT_LT(chi2, 13.82) << counts[0] << " " << counts[1] << " " << counts[2];
  // The same seed gives the same actions.
  Rng again = make_rng(2024);
  EXPECT_EQ(categorical_sample(z, again), a);
}

TEST(CategoricalHead, SamplingNeverPicksAMaskedAction) {
  // Four equal logits with action 1 masked: the others have 1/3 each. χ² with 2 degrees of
  // freedom again, threshold 13.82 as above.
  constexpr int kDraws = 30000;
  const Eigen::MatrixXd z = Eigen::MatrixXd::Zero(4, kDraws);
  Eigen::MatrixXd mask = Eigen::MatrixXd::Ones(4, kDraws);
  mask.row(1).setZero();
  Rng rng = make_rng(7);
  std::array<int, 4> counts{};
  for (const Action x : categorical_sample(z, rng, &mask)) ++counts[static_cast<std::size_t>(x)];
  EXPECT_EQ(counts[1], 0);
  double chi2 = 0.0;
  for (const std::size_t i : {0U, 2U, 3U}) {
    const double expected = kDraws / 3.0;
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  EXPECT_LT(chi2, 13.82);
}

TEST(CategoricalHead, RejectsBadInputs) {
  const Eigen::MatrixXd z = kHandLogits;
  Rng rng = make_rng(1);
  EXPECT_THROW(categorical_log_prob(z, {3}), InvalidOption);                // out of range
  EXPECT_THROW(categorical_log_prob(z, {-1}), InvalidOption);               // out of range
  EXPECT_THROW(categorical_log_prob(z, {0, 1}), InvalidOption);             // 2 actions, 1 column
  EXPECT_THROW(categorical_entropy(Eigen::MatrixXd(3, 0)), InvalidOption);  // empty
  Eigen::MatrixXd nan = z;
  nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(categorical_entropy(nan), InvalidOption);
  EXPECT_THROW(categorical_sample(nan, rng), InvalidOption);
  const Eigen::MatrixXd wrong_mask = Eigen::Vector2d(1, 1);
  EXPECT_THROW(categorical_entropy(z, &wrong_mask), InvalidOption);
  const Eigen::MatrixXd all_masked = Eigen::Vector3d::Zero();
  EXPECT_THROW(categorical_entropy(z, &all_masked), InvalidOption);
  try {
    categorical_log_prob(z, {5});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("action 5 of column 0"), std::string::npos) << e.what();
  }
}

// ------------------------------------ Gaussian -----------------------------------------

Eigen::MatrixXd col(std::initializer_list<double> v) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), 1);
  Eigen::Index i = 0;
  for (const double x : v) m(i++, 0) = x;
  return m;
}

TEST(GaussianHead, LogProbOfStandardNormalAtItsMean) {
  // log N(0; 0, 1) = −½ log 2π = −0.918939
  EXPECT_NEAR(gaussian_log_prob(col({0.0}), col({0.0}), col({0.0}))[0], -0.918939, 1e-6);
}

TEST(GaussianHead, LogProbByHand) {
  // μ = (1, −2), σ = (2, 1/2), u = (2, −1.5): z = (0.5, 1),
  // log p = −½(0.25 + 1) − (ln 2 + ln ½) − log 2π = −0.625 − 0 − 1.837877 = −2.462877
  const Eigen::MatrixXd mu = col({1.0, -2.0});
  const Eigen::MatrixXd log_std = col({std::numbers::ln2, -std::numbers::ln2});
  EXPECT_NEAR(gaussian_log_prob(mu, log_std, col({2.0, -1.5}))[0], -2.4628770664093453, 1e-12);
  // State-independent log σ: the same column for every sample, each column its own log p.
  Eigen::MatrixXd mu2(2, 2), u2(2, 2);
  mu2 << 1.0, 0.0, -2.0, 0.0;
  u2 << 2.0, 0.0, -1.5, 0.0;
  const Eigen::VectorXd lp = gaussian_log_prob(mu2, log_std.replicate(1, 2), u2);
  EXPECT_NEAR(lp[0], -2.4628770664093453, 1e-12);
  // Column 1: z = (0, 0): −0 − 0 − log 2π = −1.837877
  EXPECT_NEAR(lp[1], -1.8378770664093453, 1e-12);
}

TEST(GaussianHead, EntropyClosedForm) {
  // H = Σ (log σ_i + ½ log(2πe)); ½ log(2πe) = 1.4189385332; σ = (1, 2): 2·1.418939 + ln 2
  const Eigen::VectorXd h = gaussian_entropy(col({0.0, std::numbers::ln2}));
  EXPECT_NEAR(h[0], 3.5310242469692907, 1e-12);
  EXPECT_NEAR(gaussian_entropy(col({0.0}))[0], 1.4189385332046727, 1e-12);
}

TEST(GaussianHead, LogProbGradientMatchesFiniteDifferences) {
  Rng rng = make_rng(21);
  const Eigen::MatrixXd mu = uniform_matrix(3, 4, rng, -1.0, 1.0);
  const Eigen::MatrixXd log_std = uniform_matrix(3, 4, rng, -1.0, 0.5);
  const Eigen::MatrixXd u = uniform_matrix(3, 4, rng, -2.0, 2.0);
  const GaussianGradient g = gaussian_log_prob_gradient(mu, log_std, u);
  for (const Squash squash : {Squash::none, Squash::tanh}) {
    for (Eigen::Index j = 0; j < mu.cols(); ++j) {
      for (Eigen::Index i = 0; i < mu.rows(); ++i) {
        Eigen::MatrixXd plus = mu, minus = mu;
        plus(i, j) += kH;
        minus(i, j) -= kH;
        const double fd_mu = (gaussian_log_prob(plus, log_std, u, squash)[j] -
                              gaussian_log_prob(minus, log_std, u, squash)[j]) /
                             (2.0 * kH);
        expect_near_fd(g.mean(i, j), fd_mu, "d log p / d mu");
        plus = log_std;
        minus = log_std;
        plus(i, j) += kH;
        minus(i, j) -= kH;
        const double fd_ls = (gaussian_log_prob(mu, plus, u, squash)[j] -
                              gaussian_log_prob(mu, minus, u, squash)[j]) /
                             (2.0 * kH);
        expect_near_fd(g.log_std(i, j), fd_ls, "d log p / d log sigma");
      }
    }
  }
}

TEST(GaussianHead, TanhCorrectionMatchesFiniteDifferenceOfTheJacobian) {
  // The squashed log-prob minus the unsquashed one is −log |da/du| with a = tanh(u); compare it
  // with −log of the central difference (tanh(u + h) − tanh(u − h)) / 2h, independent of the
  // softplus form. The relative error of that difference is O(h²) ≈ 1e-10, plus rounding
  // ε_mach / (h tanh′(u)) ≲ 1e-9 for |u| ≤ 3 (tanh′(3) ≈ 0.0099); the log turns both into
  // absolute errors, far below 1e-6.
  for (const double u : {-3.0, -1.2, -0.5, 0.0, 0.3, 0.7, 1.9, 3.0}) {
    const Eigen::MatrixXd m = col({0.1}), ls = col({-0.3}), raw = col({u});
    const double correction = gaussian_log_prob(m, ls, raw, Squash::tanh)[0] -
                              gaussian_log_prob(m, ls, raw, Squash::none)[0];
    const double jacobian = (std::tanh(u + kH) - std::tanh(u - kH)) / (2.0 * kH);
    EXPECT_NEAR(correction, -std::log(jacobian), 1e-6) << "u = " << u;
  }
  // Two dimensions: the corrections add.
  const Eigen::MatrixXd raw = col({0.4, -1.1});
  const double two = gaussian_log_prob(col({0, 0}), col({0, 0}), raw, Squash::tanh)[0] -
                     gaussian_log_prob(col({0, 0}), col({0, 0}), raw)[0];
  double expected = 0.0;
  for (const double u : {0.4, -1.1}) {
    expected -= std::log((std::tanh(u + kH) - std::tanh(u - kH)) / (2.0 * kH));
  }
  EXPECT_NEAR(two, expected, 1e-6);
}

TEST(GaussianHead, TanhCorrectionIsStableForLargeU) {
  // At u = 20, 1 − tanh²(u) rounds to 0 in double (a naive log gives −∞). Asymptotically
  // 1 − tanh²(u) = 4e^{−2u}/(1 + e^{−2u})² ≈ 4e^{−40}: log = ln 4 − 40 = −38.613706, so the
  // correction is +38.613706 (the e^{−40} terms are far below the tolerance).
  const Eigen::MatrixXd m = col({0.0}), ls = col({0.0});
  for (const double u : {20.0, -20.0}) {
    const double correction = gaussian_log_prob(m, ls, col({u}), Squash::tanh)[0] -
                              gaussian_log_prob(m, ls, col({u}), Squash::none)[0];
    EXPECT_NEAR(correction, 38.61370563888011, 1e-9) << "u = " << u;
  }
}

TEST(GaussianHead, SquashedDensityIntegratesToOne) {
  // p(a) = N(atanh a; μ, σ) / (1 − a²) on (−1, 1): a midpoint rule with 200,000 cells. With
  // μ = 0.3, σ = 0.8 the density vanishes at ±1 faster than any power, so the rule's error is
  // far below 1e-6.
  constexpr int kCells = 200000;
  const Eigen::MatrixXd m = col({0.3}), ls = col({std::log(0.8)});
  double integral = 0.0;
  Eigen::MatrixXd raw(1, kCells);
  for (int k = 0; k < kCells; ++k) raw(0, k) = std::atanh(-1.0 + (k + 0.5) * (2.0 / kCells));
  const Eigen::VectorXd lp =
      gaussian_log_prob(m.replicate(1, kCells), ls.replicate(1, kCells), raw, Squash::tanh);
  for (int k = 0; k < kCells; ++k) integral += std::exp(lp[k]) * (2.0 / kCells);
  EXPECT_NEAR(integral, 1.0, 1e-6);
}

TEST(GaussianHead, SampleMeanAndVarianceMatch) {
  // N = 100,000 draws per dimension, μ = (1, −2), σ = (0.5, 2). The sample mean has standard
  // error σ/√N (0.0016 and 0.0063) and the sample variance σ²√(2/N) (0.0011 and 0.018); we allow
  // 4 standard errors (a correct sampler fails with probability 6e-5 per check).
  constexpr int kDraws = 100000;
  const Eigen::Vector2d mu(1.0, -2.0), sigma(0.5, 2.0);
  const Eigen::MatrixXd mean = mu.replicate(1, kDraws);
  const Eigen::MatrixXd log_std = sigma.array().log().matrix().replicate(1, kDraws);
  Rng rng = make_rng(99);
  const GaussianSample s = gaussian_sample(mean, log_std, rng);
  EXPECT_EQ(s.action, s.raw);
  const double n = kDraws;
  for (Eigen::Index i = 0; i < 2; ++i) {
    const double m = s.raw.row(i).mean();
    const double var = (s.raw.row(i).array() - m).square().sum() / (n - 1.0);
    EXPECT_NEAR(m, mu[i], 4.0 * sigma[i] / std::sqrt(n)) << "dimension " << i;
    EXPECT_NEAR(var, sigma[i] * sigma[i], 4.0 * sigma[i] * sigma[i] * std::sqrt(2.0 / n))
        << "dimension " << i;
  }
  // log_prob is gaussian_log_prob of the raw draws; the same seed repeats the draws.
  EXPECT_TRUE(s.log_prob.isApprox(gaussian_log_prob(mean, log_std, s.raw), 1e-14));
  Rng again = make_rng(99);
  EXPECT_EQ(gaussian_sample(mean, log_std, again).raw, s.raw);
}

TEST(GaussianHead, StandardNormalTailFraction) {
  // P(|Z| > 1.96) = 0.05; over 200,000 draws the fraction has standard error
  // √(0.05·0.95/200000) = 4.9e-4, and 4 of those is 0.002. A Box–Muller with the wrong scale
  // (e.g. √(−log u)) would give P(|Z| > 1.96) ≈ 0.005 and fail.
  constexpr int kDraws = 200000;
  Rng rng = make_rng(5);
  int outside = 0;
  for (int k = 0; k < kDraws; ++k) outside += std::abs(standard_normal(rng)) > 1.96 ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(outside) / kDraws, 0.05, 0.002);
}

TEST(GaussianHead, SquashedSamplesLieInTheBox) {
  constexpr int kDraws = 1000;
  const Eigen::MatrixXd mean = Eigen::MatrixXd::Constant(2, kDraws, 0.5);
  const Eigen::MatrixXd log_std = Eigen::MatrixXd::Constant(2, kDraws, 1.0);  // wide: σ = e
  Rng rng = make_rng(3);
  const GaussianSample s = gaussian_sample(mean, log_std, rng, Squash::tanh);
  EXPECT_TRUE(s.action.isApprox(Eigen::MatrixXd(s.raw.array().tanh()), 1e-15));
  EXPECT_LE(s.action.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_TRUE(s.log_prob.isApprox(gaussian_log_prob(mean, log_std, s.raw, Squash::tanh), 1e-14));
  EXPECT_TRUE(s.log_prob.allFinite());
}

TEST(GaussianHead, RejectsBadInputs) {
  const Eigen::MatrixXd m = col({0.0, 0.0}), ls = col({0.0, 0.0}), u = col({0.0, 0.0});
  Rng rng = make_rng(1);
  EXPECT_THROW(gaussian_log_prob(m, col({0.0}), u), InvalidOption);   // log_std shape
  EXPECT_THROW(gaussian_log_prob(m, ls, col({0.0})), InvalidOption);  // action shape
  EXPECT_THROW(gaussian_log_prob(m, ls, u.replicate(1, 2)), InvalidOption);
  EXPECT_THROW(gaussian_sample(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 0), rng), InvalidOption);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(gaussian_log_prob(col({0.0, nan}), ls, u), InvalidOption);
  EXPECT_THROW(gaussian_log_prob(m, col({inf, 0.0}), u), InvalidOption);
  EXPECT_THROW(gaussian_log_prob(m, ls, col({nan, 0.0})), InvalidOption);
  EXPECT_THROW(gaussian_log_prob_gradient(m, ls, col({0.0})), InvalidOption);
  EXPECT_THROW(gaussian_sample(m, col({nan, 0.0}), rng), InvalidOption);
  EXPECT_THROW(gaussian_entropy(col({nan})), InvalidOption);
  try {
    gaussian_log_prob(col({0.0, nan}), ls, u);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("mean (1, 0)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rl::deep
