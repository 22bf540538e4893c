#include "bandits/ucb.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "core/errors.hpp"

namespace rl::bandits {

Ucb::Ucb(int arms, UcbOptions options) : options_(options) {
  if (arms < 1) {
    throw InvalidOption(fmt::format("Ucb.arms = {}: allowed: a whole number >= 1", arms));
  }
  if (!(options_.c >= 0.0) || !std::isfinite(options_.c)) {
    throw InvalidOption(
        fmt::format("UcbOptions.c = {}: allowed: a finite number >= 0", options_.c));
  }
  q_.assign(static_cast<std::size_t>(arms), 0.0);
  n_.assign(static_cast<std::size_t>(arms), 0);
  inv_sqrt_n_.assign(static_cast<std::size_t>(arms), 0.0);
}

int Ucb::select(Rng& rng) const {
  const double c_sqrt_ln_t = options_.c * std::sqrt(std::log(steps() + 1.0));  // for every arm
  ArgmaxTies best;
  for (int a = 0; a < arms(); ++a) best.offer(a, bound(a, c_sqrt_ln_t), rng);  // eq. 2.10
  return best.arm();
}

ArmUpdate Ucb::update(int arm, double reward) {
  check_arm(arm, arms(), "Ucb");
  ++t_;
  ++n_[arm];
  inv_sqrt_n_[arm] = 1.0 / std::sqrt(static_cast<double>(n_[arm]));
  const double step = 1.0 / n_[arm];
  const double old = q_[arm];
  q_[arm] = old + step * (reward - old);  // Q ← Q + (R − Q) / N   (eq. 2.4)
  return {.arm = arm,
          .reward = reward,
          .old_estimate = old,
          .new_estimate = q_[arm],
          .step_size = step,
          .baseline = 0.0};
}

void Ucb::reset() {
  std::fill(q_.begin(), q_.end(), 0.0);
  std::fill(n_.begin(), n_.end(), 0);
  std::fill(inv_sqrt_n_.begin(), inv_sqrt_n_.end(), 0.0);
  t_ = 0;
}

std::string Ucb::name() const {
  if (options_.c == std::sqrt(2.0)) return "UCB1";
  return fmt::format("UCB c={:g}", options_.c);
}

}  // namespace rl::bandits
