#include "bandits/explore_first.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "core/errors.hpp"

namespace rl::bandits {

ExploreFirst::ExploreFirst(int arms, ExploreFirstOptions options) : options_(options) {
  if (arms < 1) {
    throw InvalidOption(fmt::format("ExploreFirst.arms = {}: allowed: a whole number >= 1", arms));
  }
  if (options_.pulls_per_arm < 1) {
    throw InvalidOption(
        fmt::format("ExploreFirstOptions.pulls_per_arm = {}: allowed: a whole number >= 1",
                    options_.pulls_per_arm));
  }
  q_.assign(static_cast<std::size_t>(arms), 0.0);
  n_.assign(static_cast<std::size_t>(arms), 0);
}

int ExploreFirst::select(Rng& rng) {
  if (exploring()) return static_cast<int>(t_ % arms());        // 1. round robin
  if (committed_ < 0) committed_ = argmax_random_tie(q_, rng);  // 2. commit once
  return committed_;
}

ArmUpdate ExploreFirst::update(int arm, double reward) {
  check_arm(arm, arms(), "ExploreFirst");
  ++t_;
  ++n_[arm];
  const double step = 1.0 / n_[arm];
  const double old = q_[arm];
  q_[arm] = old + step * (reward - old);  // μ̂ ← μ̂ + (R − μ̂) / N   (eq. 2.4)
  return {.arm = arm,
          .reward = reward,
          .old_estimate = old,
          .new_estimate = q_[arm],
          .step_size = step,
          .baseline = 0.0};
}

void ExploreFirst::reset() {
  std::fill(q_.begin(), q_.end(), 0.0);
  std::fill(n_.begin(), n_.end(), 0);
  t_ = 0;
  committed_ = -1;
}

std::string ExploreFirst::name() const {
  return fmt::format("explore-first N={}", options_.pulls_per_arm);
}

}  // namespace rl::bandits
