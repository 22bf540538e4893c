// Checks of exercise 21, from the clip's four cases by hand to PPO on CartPole with your
// surrogate in place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"
#include "deep/ppo.hpp"
#include "exercises/21-ppo-clip/ppo_clip.hpp"
#include "exercises/21-ppo-clip/student_surrogate.hpp"
#include "exercises/support/exercise.hpp"

namespace rl::exercises {
namespace {

constexpr double kEps = 0.2;  // the clip range 1 ± ε = [0.8, 1.2]

TEST(ClippedObjective, PositiveAdvantage) {
  // A = 2:
  //   r = 1.1, inside [0.8, 1.2]:  min(1.1·2, 1.1·2) = 2.2
  //   r = 1.5, above the range:    min(1.5·2 = 3.0, 1.2·2 = 2.4) = 2.4 (clipped)
  //   r = 0.5, below the range:    min(0.5·2 = 1.0, 0.8·2 = 1.6) = 1.0 (unclipped)
  EXPECT_NEAR(ppo_clipped_objective(1.1, 2.0, kEps), 2.2, 1e-12)
      << hint("inside the clip range both terms are r A");
  EXPECT_NEAR(ppo_clipped_objective(1.5, 2.0, kEps), 2.4, 1e-12)
      << hint("A > 0 and r > 1 + ε: the clipped term (1 + ε) A is the smaller one");
  EXPECT_NEAR(ppo_clipped_objective(0.5, 2.0, kEps), 1.0, 1e-12)
      << hint("A > 0 and r < 1 − ε: the min keeps the unclipped r A = 1.0, not (1 − ε) A = 1.6");
}

TEST(ClippedObjective, NegativeAdvantage) {
  // A = −1:
  //   r = 0.9, inside:             min(−0.9, −0.9) = −0.9
  //   r = 0.5, below the range:    min(−0.5, 0.8·(−1) = −0.8) = −0.8 (clipped)
  //   r = 1.5, above the range:    min(−1.5, 1.2·(−1) = −1.2) = −1.5 (unclipped)
  EXPECT_NEAR(ppo_clipped_objective(0.9, -1.0, kEps), -0.9, 1e-12)
      << hint("inside the clip range both terms are r A");
  EXPECT_NEAR(ppo_clipped_objective(0.5, -1.0, kEps), -0.8, 1e-12)
      << hint("A < 0 and r < 1 − ε: the clipped term (1 − ε) A = −0.8 is the smaller one");
  EXPECT_NEAR(ppo_clipped_objective(1.5, -1.0, kEps), -1.5, 1e-12) << hint(
      "A < 0 and r > 1 + ε: the min keeps the unclipped r A = −1.5 (a pessimistic bound: a "
      "step that made things worse is not clipped)");
}

TEST(ClippedGradient, ByHandInsideAndOutsideTheRange) {
  // ∂L/∂ log π = r ∂L/∂r: r A where the unclipped term is the minimum, 0 where it is clipped.
  EXPECT_NEAR(ppo_clipped_objective_gradient(1.1, 2.0, kEps), 2.2, 1e-12)
      << hint("inside the range ∂L/∂r = A, and ∂r/∂ log π = r: 1.1·2");
  EXPECT_EQ(ppo_clipped_objective_gradient(1.5, 2.0, kEps), 0.0)
      << hint("A > 0, r > 1 + ε: the clipped term does not depend on θ, the gradient is 0");
  EXPECT_NEAR(ppo_clipped_objective_gradient(0.5, 2.0, kEps), 1.0, 1e-12)
      << hint("A > 0, r < 1 − ε: the unclipped term is the min, so the gradient is r A = 0.5·2");
  EXPECT_NEAR(ppo_clipped_objective_gradient(0.9, -1.0, kEps), -0.9, 1e-12)
      << hint("inside the range the gradient is r A = 0.9·(−1)");
  EXPECT_EQ(ppo_clipped_objective_gradient(0.5, -1.0, kEps), 0.0)
      << hint("A < 0, r < 1 − ε: clipped, the gradient is 0");
  EXPECT_NEAR(ppo_clipped_objective_gradient(1.5, -1.0, kEps), -1.5, 1e-12)
      << hint("A < 0, r > 1 + ε: unclipped, the gradient is r A = 1.5·(−1)");
}

TEST(ClippedGradient, MatchesAFiniteDifferenceInTheLogProbability) {
  // L(ℓ) = ppo_clipped_objective(exp(ℓ − ℓ_old), A, ε), differentiated in ℓ = log π_θ by a
  // central difference with h = 1e-6 (error O(h²) ≈ 1e-12 times the second derivative, r A ≈ 5,
  // far below the tolerance 1e-6). Points within 1e-3 of a kink 1 ± ε are skipped: there the
  // difference straddles the kink.
  Rng rng = make_rng(21);
  const double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const double old_log_prob = -3.0 * uniform01(rng);
    const double log_prob = old_log_prob + 1.2 * uniform01(rng) - 0.6;  // r in [0.55, 1.82]
    const double advantage = 6.0 * uniform01(rng) - 3.0;
    const double ratio = std::exp(log_prob - old_log_prob);
    if (std::abs(ratio - (1.0 - kEps)) < 1e-3 || std::abs(ratio - (1.0 + kEps)) < 1e-3) continue;
    auto objective = [&](double l) {
      return ppo_clipped_objective(std::exp(l - old_log_prob), advantage, kEps);
    };
    const double numeric = (objective(log_prob + h) - objective(log_prob - h)) / (2.0 * h);
    ASSERT_NEAR(ppo_clipped_objective_gradient(ratio, advantage, kEps), numeric, 1e-6)
        << "r = " << ratio << ", A = " << advantage
        << hint("the gradient is with respect to log π, not r: multiply ∂L/∂r by r");
    ++checked;
  }
  EXPECT_GT(checked, 1900) << hint("the finite-difference check should cover most points");
}

TEST(ClippedObjective, EqualsTheToolkitOnARandomBatch) {
  // A minibatch of 256 samples as PPO sees them (ratios near 1, normalised advantages); the
  // toolkit's values: deep::ppo_clip_objective and its ∂/∂r times r.
  Rng rng = make_rng(22);
  double mean = 0.0, expected_mean = 0.0;
  for (int j = 0; j < 256; ++j) {
    const double ratio = 0.5 + uniform01(rng);
    const double advantage = 4.0 * uniform01(rng) - 2.0;
    const double eps = 0.1 + 0.3 * uniform01(rng);
    const double value = ppo_clipped_objective(ratio, advantage, eps);
    mean += value / 256.0;
    expected_mean += deep::ppo_clip_objective(ratio, advantage, eps) / 256.0;
    ASSERT_NEAR(value, deep::ppo_clip_objective(ratio, advantage, eps), 1e-12)
        << "r = " << ratio << ", A = " << advantage << ", eps = " << eps
        << hint("L = min(r A, clip(r, 1 − ε, 1 + ε) A)");
    ASSERT_NEAR(ppo_clipped_objective_gradient(ratio, advantage, eps),
                deep::ppo_clip_objective_gradient(ratio, advantage, eps) * ratio, 1e-12)
        << "r = " << ratio << ", A = " << advantage << ", eps = " << eps
        << hint("r A where r A is the minimum, 0 where the clipped term is");
  }
  EXPECT_NEAR(mean, expected_mean, 1e-12) << hint("L^CLIP is the mean of the samples' terms");
}

TEST(PpoWithYourSurrogate, TrainsCartPoleAsTheToolkitDoes) {
  // Two PPO learners from the same seed, one with your surrogate (PpoOptions::clip_surrogate),
  // over two rollouts of 8 × 128 steps, each followed by 4 epochs of 4 minibatches. The same
  // gradients give the same parameters; the tolerance allows for a different rounding of r A.
  deep::PpoOptions options;
  options.total_steps = 2048;
  Rng rng_yours = make_rng(7), rng_toolkit = make_rng(7);
  deep::PpoOptions yours_options = options;
  yours_options.clip_surrogate = student_ppo_surrogate;
  deep::Ppo yours(yours_options, rng_yours);
  deep::Ppo toolkit(options, rng_toolkit);
  const deep::TrainingChunk a = yours.train(2048, rng_yours);
  const deep::TrainingChunk b = toolkit.train(2048, rng_toolkit);
  const Eigen::VectorXd& p = yours.policy().network().parameters();
  const Eigen::VectorXd& q = toolkit.policy().network().parameters();
  ASSERT_EQ(p.size(), q.size());
  EXPECT_LT((p - q).lpNorm<Eigen::Infinity>(), 1e-9) << hint(
      "PPO with your surrogate moved the policy differently from the toolkit's: check the "
      "gradient (∂L/∂ log π, zero where clipped)");
  EXPECT_NEAR(a.stats.policy_loss, b.stats.policy_loss, 1e-9) << hint(
      "the policy loss is −mean L^CLIP of the last minibatch: if the parameters agree, "
      "check the objective's value");
}

}  // namespace
}  // namespace rl::exercises
