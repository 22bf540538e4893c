#include "bandits/gradient_bandit.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {

GradientBandit::GradientBandit(int arms, GradientBanditOptions options) : options_(options) {
  if (arms < 1) {
    throw InvalidOption(
        fmt::format("GradientBandit.arms = {}: allowed: a whole number >= 1", arms));
  }
  if (!(options_.alpha > 0.0) || !std::isfinite(options_.alpha)) {
    throw InvalidOption(fmt::format(
        "GradientBanditOptions.alpha = {}: allowed: a finite step size > 0", options_.alpha));
  }
  h_.assign(static_cast<std::size_t>(arms), 0.0);
  pi_.assign(static_cast<std::size_t>(arms), 1.0 / arms);
}

int GradientBandit::select(Rng& rng) const {
  // Inverse transform: the first arm whose cumulative probability exceeds u.
  const double u = uniform01(rng);
  double cumulative = 0.0;
  for (int a = 0; a < arms() - 1; ++a) {
    cumulative += pi_[a];
    if (u < cumulative) return a;
  }
  return arms() - 1;
}

ArmUpdate GradientBandit::update(int arm, double reward) {
  check_arm(arm, arms(), "GradientBandit");
  ++t_;
  double baseline = 0.0;
  if (options_.baseline) baseline = t_ == 1 ? reward : mean_reward_;  // R̄_t, with R̄_1 = R_1
  const double old = h_[arm];
  const double step = options_.alpha * (reward - baseline);
  for (int a = 0; a < arms(); ++a) {
    const double indicator = a == arm ? 1.0 : 0.0;
    h_[a] += step * (indicator - pi_[a]);  // H(a) ← H(a) + α (R − R̄) (1[a = A] − π(a))  (2.12)
  }
  mean_reward_ += (reward - mean_reward_) / t_;  // now the mean of R_1..R_t
  compute_probabilities();
  return {.arm = arm,
          .reward = reward,
          .old_estimate = old,
          .new_estimate = h_[arm],
          .step_size = options_.alpha,
          .baseline = baseline};
}

void GradientBandit::compute_probabilities() {
  // Subtracting max H changes nothing mathematically and keeps exp() from overflowing.
  const double max_h = *std::max_element(h_.begin(), h_.end());
  double sum = 0.0;
  for (int a = 0; a < arms(); ++a) {
    pi_[a] = std::exp(h_[a] - max_h);
    sum += pi_[a];
  }
  for (double& p : pi_) p /= sum;
}

void GradientBandit::reset() {
  std::fill(h_.begin(), h_.end(), 0.0);
  std::fill(pi_.begin(), pi_.end(), 1.0 / arms());
  mean_reward_ = 0.0;
  t_ = 0;
}

std::string GradientBandit::name() const {
  return fmt::format("gradient alpha={:g}{}", options_.alpha,
                     options_.baseline ? "" : " no baseline");
}

}  // namespace rl::bandits
