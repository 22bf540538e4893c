#include "bandits/thompson.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "core/errors.hpp"

namespace rl::bandits {

namespace {

void check_positive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InvalidOption(fmt::format("{} = {}: allowed: a finite number > 0", name, value));
  }
}

void check_arms(int arms) {
  if (arms < 1) {
    throw InvalidOption(
        fmt::format("ThompsonSampling.arms = {}: allowed: a whole number >= 1", arms));
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Beta-Bernoulli

BetaThompson::BetaThompson(int arms, BetaThompsonOptions options) : options_(options) {
  check_arms(arms);
  check_positive("BetaThompsonOptions.prior_alpha", options_.prior_alpha);
  check_positive("BetaThompsonOptions.prior_beta", options_.prior_beta);
  alpha_.resize(static_cast<std::size_t>(arms));
  beta_.resize(static_cast<std::size_t>(arms));
  mean_.resize(static_cast<std::size_t>(arms));
  reset();
}

int BetaThompson::select(Rng& rng) const {
  ArgmaxTies best;
  for (int a = 0; a < arms(); ++a) best.offer(a, sample_beta(alpha_[a], beta_[a], rng), rng);
  return best.arm();
}

ArmUpdate BetaThompson::update(int arm, double reward) {
  check_arm(arm, arms(), "BetaThompson");
  if (!(reward >= 0.0 && reward <= 1.0)) {
    throw std::invalid_argument(fmt::format(
        "BetaThompson::update: reward {} is outside [0, 1]; Beta-Bernoulli Thompson sampling needs "
        "rewards in [0, 1] (use Bernoulli arms, or GaussianThompson)",
        reward));
  }
  ++t_;
  const double old = mean_[arm];
  const double step = 1.0 / (alpha_[arm] + beta_[arm] + 1.0);  // mean moves by step·(r − mean)
  alpha_[arm] += reward;                                       // successes
  beta_[arm] += 1.0 - reward;                                  // failures
  mean_[arm] = alpha_[arm] / (alpha_[arm] + beta_[arm]);
  return {.arm = arm,
          .reward = reward,
          .old_estimate = old,
          .new_estimate = mean_[arm],
          .step_size = step,
          .baseline = 0.0};
}

void BetaThompson::reset() {
  std::fill(alpha_.begin(), alpha_.end(), options_.prior_alpha);
  std::fill(beta_.begin(), beta_.end(), options_.prior_beta);
  std::fill(mean_.begin(), mean_.end(),
            options_.prior_alpha / (options_.prior_alpha + options_.prior_beta));
  t_ = 0;
}

std::string BetaThompson::name() const {
  return fmt::format("Thompson Beta({:g},{:g})", options_.prior_alpha, options_.prior_beta);
}

// ---------------------------------------------------------------------------------------------
// Gaussian with known noise

GaussianThompson::GaussianThompson(int arms, GaussianThompsonOptions options) : options_(options) {
  check_arms(arms);
  if (!std::isfinite(options_.prior_mean)) {
    throw InvalidOption(fmt::format(
        "GaussianThompsonOptions.prior_mean = {}: allowed: a finite number", options_.prior_mean));
  }
  check_positive("GaussianThompsonOptions.prior_sd", options_.prior_sd);
  check_positive("GaussianThompsonOptions.noise_sd", options_.noise_sd);
  mean_.resize(static_cast<std::size_t>(arms));
  precision_.resize(static_cast<std::size_t>(arms));
  sd_.resize(static_cast<std::size_t>(arms));
  reset();
}

int GaussianThompson::select(Rng& rng) const {
  ArgmaxTies best;
  for (int a = 0; a < arms(); ++a) best.offer(a, mean_[a] + sd_[a] * standard_normal(rng), rng);
  return best.arm();
}

ArmUpdate GaussianThompson::update(int arm, double reward) {
  check_arm(arm, arms(), "GaussianThompson");
  ++t_;
  const double noise_precision = 1.0 / (options_.noise_sd * options_.noise_sd);
  const double old = mean_[arm];
  precision_[arm] += noise_precision;  // ρ ← ρ + 1/σ²
  const double step = noise_precision / precision_[arm];
  mean_[arm] = old + step * (reward - old);  // m ← m + (1/σ²)/ρ · (r − m)
  sd_[arm] = 1.0 / std::sqrt(precision_[arm]);
  return {.arm = arm,
          .reward = reward,
          .old_estimate = old,
          .new_estimate = mean_[arm],
          .step_size = step,
          .baseline = 0.0};
}

void GaussianThompson::reset() {
  const double prior_precision = 1.0 / (options_.prior_sd * options_.prior_sd);
  std::fill(mean_.begin(), mean_.end(), options_.prior_mean);
  std::fill(precision_.begin(), precision_.end(), prior_precision);
  std::fill(sd_.begin(), sd_.end(), options_.prior_sd);
  t_ = 0;
}

std::string GaussianThompson::name() const {
  if (options_.prior_mean == 0.0 && options_.prior_sd == 1.0 && options_.noise_sd == 1.0) {
    return "Thompson Gaussian";
  }
  return fmt::format("Thompson Gaussian N({:g},{:g}^2) sigma={:g}", options_.prior_mean,
                     options_.prior_sd, options_.noise_sd);
}

}  // namespace rl::bandits
