#include "bandits/epsilon_greedy.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {

std::string to_string(EpsilonDecay schedule) {
  switch (schedule) {
    case EpsilonDecay::Constant:
      return "constant";
    case EpsilonDecay::InverseTime:
      return "1/t";
    case EpsilonDecay::Linear:
      return "linear";
    case EpsilonDecay::CourseNotes:
      return "course-notes";
  }
  return "?";
}

EpsilonGreedy::EpsilonGreedy(int arms, EpsilonGreedyOptions options) : options_(options) {
  if (arms < 1) {
    throw InvalidOption(fmt::format("EpsilonGreedy.arms = {}: allowed: a whole number >= 1", arms));
  }
  if (!(options_.epsilon >= 0.0 && options_.epsilon <= 1.0)) {
    throw InvalidOption(fmt::format(
        "EpsilonGreedyOptions.epsilon = {}: allowed: a probability in [0, 1]", options_.epsilon));
  }
  if (options_.decay_steps < 1) {
    throw InvalidOption(
        fmt::format("EpsilonGreedyOptions.decay_steps = {}: allowed: a whole number >= 1",
                    options_.decay_steps));
  }
  if (!(options_.alpha >= 0.0 && options_.alpha <= 1.0)) {
    throw InvalidOption(fmt::format(
        "EpsilonGreedyOptions.alpha = {}: allowed: 0 (sample averages) or a step size in (0, 1]",
        options_.alpha));
  }
  if (!std::isfinite(options_.initial_value)) {
    throw InvalidOption(
        fmt::format("EpsilonGreedyOptions.initial_value = {}: allowed: a finite number",
                    options_.initial_value));
  }
  q_.assign(static_cast<std::size_t>(arms), options_.initial_value);
  n_.assign(static_cast<std::size_t>(arms), 0);
}

double EpsilonGreedy::epsilon_at(int t) const {
  const double eps = options_.epsilon;
  const double tau = options_.decay_steps;
  const double tt = std::max(t, 1);
  switch (options_.schedule) {
    case EpsilonDecay::Constant:
      return eps;
    case EpsilonDecay::InverseTime:
      return eps * std::min(1.0, tau / tt);
    case EpsilonDecay::Linear:
      return eps * std::max(0.0, 1.0 - (tt - 1.0) / tau);
    case EpsilonDecay::CourseNotes:
      return eps * std::min(1.0, std::cbrt(arms() * std::log(tt) / tt));
  }
  return eps;
}

int EpsilonGreedy::select(Rng& rng) const {
  const bool constant = options_.schedule == EpsilonDecay::Constant;
  const double eps = constant ? options_.epsilon : epsilon_at(t_ + 1);
  if (eps > 0.0 && uniform01(rng) < eps) return uniform_int(rng, arms());  // explore
  return argmax_random_tie(q_, rng);                                       // exploit
}

ArmUpdate EpsilonGreedy::update(int arm, double reward) {
  check_arm(arm, arms(), "EpsilonGreedy");
  ++t_;
  ++n_[arm];
  const double step = options_.alpha > 0.0 ? options_.alpha : 1.0 / n_[arm];
  const double old = q_[arm];
  q_[arm] = old + step * (reward - old);  // Q ← Q + β [R − Q]   (eq. 2.3 / 2.5)
  return {.arm = arm,
          .reward = reward,
          .old_estimate = old,
          .new_estimate = q_[arm],
          .step_size = step,
          .baseline = 0.0};
}

void EpsilonGreedy::reset() {
  std::fill(q_.begin(), q_.end(), options_.initial_value);
  std::fill(n_.begin(), n_.end(), 0);
  t_ = 0;
}

std::string EpsilonGreedy::name() const {
  const EpsilonGreedyOptions& o = options_;
  std::string text;
  if (o.schedule == EpsilonDecay::Constant) {
    if (o.epsilon == 0.0) {
      text = "greedy";
    } else if (o.epsilon == 1.0) {
      text = "uniform";
    } else {
      text = fmt::format("eps-greedy {:g}", o.epsilon);
    }
  } else if (o.schedule == EpsilonDecay::CourseNotes) {
    text = o.epsilon == 1.0 ? "eps-greedy (K ln t/t)^1/3"
                            : fmt::format("eps-greedy {:g}(K ln t/t)^1/3", o.epsilon);
  } else {
    text =
        fmt::format("eps-greedy {:g} {} tau={}", o.epsilon, to_string(o.schedule), o.decay_steps);
  }
  if (o.initial_value != 0.0) text += fmt::format(" Q1={:g}", o.initial_value);
  if (o.alpha > 0.0) text += fmt::format(" alpha={:g}", o.alpha);
  return text;
}

}  // namespace rl::bandits
