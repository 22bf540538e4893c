// Exploration noise: Gaussian draws; Ornstein–Uhlenbeck's Euler–Maruyama step by hand, its mean
// reversion E[x_k] = μ + (1 − θdt)^k (x0 − μ), its stationary variance σ²/(2θ), and reset().
#include "deep/exploration_noise.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

TEST(GaussianNoise, IsSigmaTimesStandardNormalDraws) {
  GaussianNoise noise(3, 0.3);
  Rng rng = make_rng(4);
  Rng copy = rng;
  const Eigen::VectorXd n = noise.sample(rng);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(n[i], 0.3 * standard_normal(copy));
  EXPECT_EQ(rng(), copy());  // the streams advanced alike
}

TEST(GaussianNoise, HasTheRequestedStandardDeviation) {
  GaussianNoise noise(10000, 0.5);  // 10,000 independent components
  Rng rng = make_rng(6);
  const Eigen::VectorXd n = noise.sample(rng);
  const double mean = n.mean();
  const double variance = (n.array() - mean).square().sum() / (n.size() - 1.0);
  // mean: sd 0.5/√10⁴ = 0.005; variance 0.25: sd 0.25·√(2/10⁴) ≈ 0.0035. Tolerances are 4 sd.
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(variance, 0.25, 0.014);
}

TEST(OrnsteinUhlenbeck, OneStepByHand) {
  const OrnsteinUhlenbeckOptions o{.theta = 0.15, .sigma = 0.2, .dt = 0.01, .mu = 0.5, .x0 = 1.0};
  OrnsteinUhlenbeckNoise noise(2, o);
  EXPECT_EQ(noise.state()[0], 1.0);
  Rng rng = make_rng(2);
  Rng copy = rng;
  const Eigen::VectorXd x = noise.sample(rng);
  for (int i = 0; i < 2; ++i) {
    // x1 = x0 + θ (μ − x0) dt + σ √dt ε = 1 − 0.00075 + 0.02 ε
    EXPECT_NEAR(x[i], 1.0 - 0.00075 + 0.02 * standard_normal(copy), 1e-15);
  }
  noise.reset();
  EXPECT_EQ(noise.state()[0], 1.0);
  EXPECT_EQ(noise.state()[1], 1.0);
}

TEST(OrnsteinUhlenbeck, RevertsToTheMean) {
  // 4000 independent chains (the components) from x0 = 1 towards μ = 0.5, θ dt = 0.0075.
  const OrnsteinUhlenbeckOptions o{.theta = 0.15, .sigma = 0.2, .dt = 0.05, .mu = 0.5, .x0 = 1.0};
  const int chains = 4000, k = 100;
  OrnsteinUhlenbeckNoise noise(chains, o);
  Rng rng = make_rng(12);
  for (int t = 0; t < k; ++t) noise.sample(rng);
  const double rho = 1.0 - o.theta * o.dt;
  const double expected = o.mu + std::pow(rho, k) * (o.x0 - o.mu);  // 0.7355
  // Var x_k = σ² dt (1 − ρ^{2k}) / (1 − ρ²) ≈ 0.104, so the mean of 4000 chains has sd ≈ 0.0051;
  // 4 sd = 0.02, far below the distance 0.26 from x0 and 0.24 from μ.
  const double var_k = o.sigma * o.sigma * o.dt * (1.0 - std::pow(rho, 2 * k)) / (1.0 - rho * rho);
  EXPECT_NEAR(noise.state().mean(), expected, 4.0 * std::sqrt(var_k / chains));
}

TEST(OrnsteinUhlenbeck, StationaryVarianceIsSigmaSquaredOverTwoTheta) {
  const OrnsteinUhlenbeckOptions o{.theta = 0.15, .sigma = 0.2, .dt = 0.05};
  const int chains = 4000;
  OrnsteinUhlenbeckNoise noise(chains, o);
  EXPECT_DOUBLE_EQ(noise.stationary_variance(), 0.04 / 0.3);
  Rng rng = make_rng(13);
  // 1000 steps: the start's weight in the variance is ρ^{2000} = e^{−15}.
  for (int t = 0; t < 1000; ++t) noise.sample(rng);
  const Eigen::VectorXd& x = noise.state();
  const double mean = x.mean();
  const double variance = (x.array() - mean).square().sum() / (chains - 1.0);
  // σ²/(2θ) = 0.1333. The sample variance of 4000 chains has sd 0.1333·√(2/3999) ≈ 0.0030; the
  // Euler discretisation adds θdt/2 = 0.4% (0.0005). Tolerance 4 sd = 0.012 (9%).
  EXPECT_NEAR(variance, noise.stationary_variance(), 0.012);
  EXPECT_NEAR(mean, 0.0, 4.0 * std::sqrt(0.1333 / chains));
}

TEST(ExplorationNoise, RejectsBadOptions) {
  auto message = [](auto&& make) {
    try {
      make();
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no InvalidOption");
  };
  EXPECT_THAT(message([] { GaussianNoise(0, 0.1); }), HasSubstr("size"));
  EXPECT_THAT(message([] { GaussianNoise(1, -0.1); }), HasSubstr("sigma"));
  EXPECT_THAT(message([] { GaussianNoise(1, NAN); }), HasSubstr("sigma"));
  EXPECT_THAT(message([] { OrnsteinUhlenbeckNoise(0); }), HasSubstr("size"));
  EXPECT_THAT(message([] { OrnsteinUhlenbeckNoise(1, {.theta = 0.0}); }), HasSubstr("theta"));
  EXPECT_THAT(message([] { OrnsteinUhlenbeckNoise(1, {.sigma = -1.0}); }), HasSubstr("sigma"));
  EXPECT_THAT(message([] { OrnsteinUhlenbeckNoise(1, {.dt = 0.0}); }), HasSubstr("dt"));
  EXPECT_THAT(message([] { OrnsteinUhlenbeckNoise(1, {.theta = 2.0, .dt = 1.0}); }),
              HasSubstr("theta·dt"));
  EXPECT_THAT(message([] { OrnsteinUhlenbeckNoise(1, {.mu = INFINITY}); }), HasSubstr("mu"));
  EXPECT_THAT(message([] { OrnsteinUhlenbeckNoise(1, {.x0 = NAN}); }), HasSubstr("x0"));
}

}  // namespace
}  // namespace rl::deep
