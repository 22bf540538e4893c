#include "bandits/softmax.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {

Softmax::Softmax(int arms, SoftmaxOptions options) : options_(options) {
  if (arms < 1) {
    throw InvalidOption(fmt::format("Softmax.arms = {}: allowed: a whole number >= 1", arms));
  }
  if (!(options_.temperature > 0.0) || !std::isfinite(options_.temperature)) {
    throw InvalidOption(fmt::format("SoftmaxOptions.temperature = {}: allowed: a finite number > 0",
                                    options_.temperature));
  }
  if (!(options_.alpha >= 0.0 && options_.alpha <= 1.0)) {
    throw InvalidOption(fmt::format(
        "SoftmaxOptions.alpha = {}: allowed: 0 (sample averages) or a step size in (0, 1]",
        options_.alpha));
  }
  if (!std::isfinite(options_.initial_value)) {
    throw InvalidOption(fmt::format("SoftmaxOptions.initial_value = {}: allowed: a finite number",
                                    options_.initial_value));
  }
  q_.assign(static_cast<std::size_t>(arms), options_.initial_value);
  n_.assign(static_cast<std::size_t>(arms), 0);
  pi_.assign(static_cast<std::size_t>(arms), 1.0 / arms);
}

int Softmax::select(Rng& rng) const {
  const double u = uniform01(rng);
  double cumulative = 0.0;
  for (int a = 0; a < arms() - 1; ++a) {
    cumulative += pi_[a];
    if (u < cumulative) return a;
  }
  return arms() - 1;
}

ArmUpdate Softmax::update(int arm, double reward) {
  check_arm(arm, arms(), "Softmax");
  ++t_;
  ++n_[arm];
  const double step = options_.alpha > 0.0 ? options_.alpha : 1.0 / n_[arm];
  const double old = q_[arm];
  q_[arm] = old + step * (reward - old);  // Q ← Q + β [R − Q]   (eq. 2.3 / 2.5)
  compute_probabilities();
  return {.arm = arm,
          .reward = reward,
          .old_estimate = old,
          .new_estimate = q_[arm],
          .step_size = step,
          .baseline = 0.0};
}

void Softmax::compute_probabilities() {
  // π(a) ∝ e^{(Q(a) − max Q)/τ}: the shift keeps exp() from overflowing at small τ.
  const double max_q = *std::max_element(q_.begin(), q_.end());
  double sum = 0.0;
  for (int a = 0; a < arms(); ++a) {
    pi_[a] = std::exp((q_[a] - max_q) / options_.temperature);
    sum += pi_[a];
  }
  for (double& p : pi_) p /= sum;
}

void Softmax::reset() {
  std::fill(q_.begin(), q_.end(), options_.initial_value);
  std::fill(n_.begin(), n_.end(), 0);
  std::fill(pi_.begin(), pi_.end(), 1.0 / arms());
  t_ = 0;
}

std::string Softmax::name() const {
  std::string text = fmt::format("softmax tau={:g}", options_.temperature);
  if (options_.initial_value != 0.0) text += fmt::format(" Q1={:g}", options_.initial_value);
  if (options_.alpha > 0.0) text += fmt::format(" alpha={:g}", options_.alpha);
  return text;
}

}  // namespace rl::bandits
