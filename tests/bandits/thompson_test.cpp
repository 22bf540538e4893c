#include "bandits/thompson.hpp"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

TEST(BetaThompson, PosteriorUpdateByHand) {
  // Beta(1, 1) prior; rewards 1, 1, 0 on arm 0 give Beta(3, 2), posterior mean 3/5.
  BetaThompson agent(2);
  ArmUpdate u = agent.update(0, 1.0);
  EXPECT_DOUBLE_EQ(u.old_estimate, 0.5);
  EXPECT_DOUBLE_EQ(u.new_estimate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(u.step_size, 1.0 / 3.0);  // 0.5 + (1 − 0.5)/3 = 2/3
  agent.update(0, 1.0);
  agent.update(0, 0.0);
  EXPECT_DOUBLE_EQ(agent.alpha()[0], 3.0);
  EXPECT_DOUBLE_EQ(agent.beta()[0], 2.0);
  EXPECT_DOUBLE_EQ(agent.estimates()[0], 0.6);
  EXPECT_DOUBLE_EQ(agent.estimates()[1], 0.5);
  // A fractional reward in [0, 1] counts fractionally.
  agent.update(1, 0.25);
  EXPECT_DOUBLE_EQ(agent.alpha()[1], 1.25);
  EXPECT_DOUBLE_EQ(agent.beta()[1], 1.75);
}

TEST(BetaThompson, RejectsRewardsOutsideTheUnitInterval) {
  BetaThompson agent(2);
  EXPECT_THROW(agent.update(0, 1.5), std::invalid_argument);
  EXPECT_THROW(agent.update(0, -0.1), std::invalid_argument);
  EXPECT_THROW(BetaThompson(2, {.prior_alpha = 0.0}), InvalidOption);
}

TEST(BetaThompson, SelectsByPosteriorSamples) {
  // Arm 0: Beta(1, 1); arm 1: Beta(101, 1) after 100 successes. P(θ0 > θ1) = 1/102 (for
  // X ~ U(0,1), Y ~ Beta(101,1): P(X > Y) = ∫ y^101 ... = 1/102). 20 000 draws: 196 ± 14 expected.
  BetaThompson agent(2);
  for (int i = 0; i < 100; ++i) agent.update(1, 1.0);
  Rng rng = make_rng(6);
  int zero = 0;
  for (int i = 0; i < 20000; ++i) zero += agent.select(rng) == 0 ? 1 : 0;
  EXPECT_NEAR(zero, 20000.0 / 102.0, 70);
}

TEST(GaussianThompson, PosteriorUpdateByHand) {
  // Prior N(1, 1), noise σ = 2: after r = 3 the precision is 1 + 1/4 = 1.25 and the mean
  // (1·1 + 3/4) / 1.25 = 1.4. After another r = 0: precision 1.5, mean (1 + 3/4 + 0)/1.5.
  GaussianThompson agent(2, {.prior_mean = 1.0, .prior_sd = 1.0, .noise_sd = 2.0});
  ArmUpdate u = agent.update(0, 3.0);
  EXPECT_DOUBLE_EQ(agent.precision()[0], 1.25);
  EXPECT_DOUBLE_EQ(u.new_estimate, 1.4);
  EXPECT_DOUBLE_EQ(u.step_size, 0.2);  // (1/σ²)/ρ = 0.25/1.25
  agent.update(0, 0.0);
  EXPECT_DOUBLE_EQ(agent.precision()[0], 1.5);
  EXPECT_NEAR(agent.estimates()[0], 1.75 / 1.5, 1e-12);
  EXPECT_EQ(agent.estimates()[1], 1.0);
  EXPECT_THROW(GaussianThompson(2, {.noise_sd = 0.0}), InvalidOption);
}

TEST(GaussianThompson, SelectsByPosteriorSamples) {
  // Arm 1 has 100 rewards of 1 (posterior ≈ N(0.99, 1/101)); arm 0 is still N(0, 1).
  // P(θ0 > θ1) = P(N(−0.990, 1 + 1/101) > 0) = 0.1623. 20 000 draws: SE 0.0026; ±0.013.
  GaussianThompson agent(2);
  for (int i = 0; i < 100; ++i) agent.update(1, 1.0);
  Rng rng = make_rng(7);
  int zero = 0;
  for (int i = 0; i < 20000; ++i) zero += agent.select(rng) == 0 ? 1 : 0;
  EXPECT_NEAR(zero / 20000.0, 0.1623, 0.013);
}

}  // namespace
}  // namespace rl::bandits
