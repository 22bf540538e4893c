// Thompson sampling (Thompson 1933; Russo et al., "A Tutorial on Thompson Sampling"): keep a
// posterior over each arm's mean, draw one sample θ(a) from every posterior, pull argmax θ(a).
// Arms that might be best are tried in proportion to the probability that they are best.
//
// BetaThompson, for rewards in [0, 1] (Bernoulli arms): prior Beta(α₀, β₀), and after reward r
//   α(A) ← α(A) + r,   β(A) ← β(A) + (1 − r)          (exact conjugate update for r ∈ {0, 1})
// GaussianThompson, for Gaussian rewards with known noise σ: prior N(μ₀, σ₀²), and after reward r
//   precision  ρ(A) ← ρ(A) + 1/σ²
//   mean       m(A) ← m(A) + (1/σ²)/ρ(A) · (r − m(A))  (posterior N(m, 1/ρ))
#pragma once

#include <string>
#include <vector>

#include "bandits/agent.hpp"
#include "bandits/sampling.hpp"
#include "core/types.hpp"

namespace rl::bandits {

struct BetaThompsonOptions {
  double prior_alpha = 1.0;  // α₀ > 0 (Beta(1, 1) is uniform)
  double prior_beta = 1.0;   // β₀ > 0
};

class BetaThompson {
 public:
  BetaThompson(int arms, BetaThompsonOptions options = {});  // validates

  int select(Rng& rng) const;
  // Throws std::invalid_argument for a reward outside [0, 1].
  ArmUpdate update(int arm, double reward);
  void reset();
  std::string name() const;  // "Thompson Beta(1,1)"
  // Beta-Bernoulli: rewards must be 0 or 1 (run_experiment checks the testbed's arms).
  static constexpr bool needs_unit_rewards() { return true; }

  int arms() const { return static_cast<int>(mean_.size()); }
  int steps() const { return t_; }
  const std::vector<double>& estimates() const { return mean_; }  // posterior means α/(α+β)
  const std::vector<double>& alpha() const { return alpha_; }
  const std::vector<double>& beta() const { return beta_; }
  const BetaThompsonOptions& options() const { return options_; }

 private:
  BetaThompsonOptions options_;
  std::vector<double> alpha_;
  std::vector<double> beta_;
  std::vector<double> mean_;
  int t_ = 0;
};

struct GaussianThompsonOptions {
  double prior_mean = 0.0;  // μ₀ (the 10-armed testbed draws q*(a) ~ N(0, 1))
  double prior_sd = 1.0;    // σ₀ > 0
  double noise_sd = 1.0;    // σ > 0, the reward noise the agent assumes
};

class GaussianThompson {
 public:
  GaussianThompson(int arms, GaussianThompsonOptions options = {});  // validates

  int select(Rng& rng) const;
  ArmUpdate update(int arm, double reward);
  void reset();
  std::string name() const;  // "Thompson Gaussian"

  int arms() const { return static_cast<int>(mean_.size()); }
  int steps() const { return t_; }
  const std::vector<double>& estimates() const { return mean_; }  // posterior means m(a)
  const std::vector<double>& precision() const { return precision_; }
  const GaussianThompsonOptions& options() const { return options_; }

 private:
  GaussianThompsonOptions options_;
  std::vector<double> mean_;
  std::vector<double> precision_;
  std::vector<double> sd_;  // 1/sqrt(ρ(a)), kept with ρ so a sample costs no sqrt
  int t_ = 0;
};

}  // namespace rl::bandits
