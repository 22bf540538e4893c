#include "bandits/softmax.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

TEST(Softmax, BoltzmannProbabilitiesByHand) {
  // Q = (1, 0, 0), τ = 0.5: π(0) = e^2 / (e^2 + 2) = 0.7869860, π(1) = π(2) = 1/(e^2 + 2).
  Softmax agent(3, {.temperature = 0.5});
  for (double p : agent.probabilities()) EXPECT_DOUBLE_EQ(p, 1.0 / 3.0);
  const ArmUpdate u = agent.update(0, 1.0);
  EXPECT_DOUBLE_EQ(u.new_estimate, 1.0);
  EXPECT_NEAR(agent.probabilities()[0], 0.7869860, 1e-7);
  EXPECT_NEAR(agent.probabilities()[1], 1.0 / (std::exp(2.0) + 2.0), 1e-12);
  // 100 000 draws: SE 0.0013; ±0.0065 is 5 SE.
  Rng rng = make_rng(5);
  int zero = 0;
  for (int i = 0; i < 100000; ++i) zero += agent.select(rng) == 0 ? 1 : 0;
  EXPECT_NEAR(zero / 100000.0, 0.7869860, 0.0065);
}

TEST(Softmax, ConstantStepAndSampleAverage) {
  Softmax averaging(2, {.temperature = 1.0});
  averaging.update(1, 2.0);
  averaging.update(1, 4.0);
  EXPECT_DOUBLE_EQ(averaging.estimates()[1], 3.0);
  Softmax constant(2, {.temperature = 1.0, .alpha = 0.5});
  constant.update(1, 2.0);
  constant.update(1, 4.0);
  EXPECT_DOUBLE_EQ(constant.estimates()[1], 2.5);  // 0 → 1 → 2.5
}

TEST(Softmax, TinyTemperatureIsGreedyWithoutOverflow) {
  Softmax agent(3, {.temperature = 1e-6});
  agent.update(2, 1.0);
  EXPECT_DOUBLE_EQ(agent.probabilities()[2], 1.0);
  EXPECT_EQ(agent.probabilities()[0], 0.0);
  EXPECT_THROW(Softmax(3, {.temperature = 0.0}), InvalidOption);
  EXPECT_EQ(Softmax(3, {.temperature = 0.1}).name(), "softmax tau=0.1");
}

}  // namespace
}  // namespace rl::bandits
