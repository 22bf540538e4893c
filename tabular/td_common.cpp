#include "tabular/td_common.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rl::tabular {

LegalActions::LegalActions(int num_states, int num_actions) : num_actions_(num_actions) {
  require_sizes("LegalActions", num_states, num_actions);
  begin_.reserve(static_cast<std::size_t>(num_states) + 1);
  actions_.reserve(static_cast<std::size_t>(num_states) * static_cast<std::size_t>(num_actions));
  for (State s = 0; s < num_states; ++s) {
    begin_.push_back(static_cast<int>(actions_.size()));
    for (Action a = 0; a < num_actions; ++a) actions_.push_back(a);
  }
  begin_.push_back(static_cast<int>(actions_.size()));
}

LegalActions::LegalActions(const mdp::Environment& env) : num_actions_(env.num_actions()) {
  const int num_states = env.num_states();
  require_sizes("LegalActions", num_states, num_actions_);
  begin_.reserve(static_cast<std::size_t>(num_states) + 1);
  for (State s = 0; s < num_states; ++s) {
    begin_.push_back(static_cast<int>(actions_.size()));
    Action previous = -1;
    for (const Action a : env.legal_actions(s)) {
      if (a < 0 || a >= num_actions_) {
        throw InvalidModel(fmt::format("{}: legal action {} of state {} is outside [0, {})",
                                       env.name(), a, s, num_actions_));
      }
      if (a <= previous) {
        throw InvalidModel(fmt::format(
            "{}: the legal actions of state {} are not strictly increasing ({} after {})",
            env.name(), s, a, previous));
      }
      previous = a;
      actions_.push_back(a);
    }
  }
  begin_.push_back(static_cast<int>(actions_.size()));
}

std::string StepSize::describe() const {
  return kind_ == Kind::Constant ? fmt::format("{:g}", alpha_) : std::string("1/N(s,a)");
}

StepSizes::StepSizes(StepSize rule, int num_states, int num_actions)
    : rule_(rule), num_actions_(num_actions) {
  if (!rule.is_constant()) {
    counts_.assign(static_cast<std::size_t>(num_states) * static_cast<std::size_t>(num_actions), 0);
  }
}

EpsilonSchedule EpsilonSchedule::linear(double start, double end, int episodes) {
  return {Kind::Linear, start, end, static_cast<double>(episodes)};
}

EpsilonSchedule EpsilonSchedule::exponential(double start, double rate, double end) {
  return {Kind::Exponential, start, end, rate};
}

EpsilonSchedule EpsilonSchedule::polynomial(double start, double tau, double power) {
  return {Kind::Polynomial, start, 0.0, tau, power};
}

double EpsilonSchedule::operator()(long long episodes_done) const {
  const double k = static_cast<double>(episodes_done);
  switch (kind_) {
    case Kind::Constant:
      return start_;
    case Kind::Linear:
      if (k >= param_) return end_;
      return start_ + (end_ - start_) * (k / param_);
    case Kind::Exponential:
      return std::max(end_, start_ * std::pow(param_, k));
    case Kind::Polynomial:
      return power_ == 1.0 ? start_ / (1.0 + k / param_)
                           : start_ / std::pow(1.0 + k / param_, power_);
  }
  return start_;
}

std::string EpsilonSchedule::describe() const {
  switch (kind_) {
    case Kind::Constant:
      return fmt::format("{:g}", start_);
    case Kind::Linear:
      return fmt::format("{:g} to {:g} linearly over {:g} episodes", start_, end_, param_);
    case Kind::Exponential:
      return fmt::format("max({:g}, {:g}*{:g}^k)", end_, start_, param_);
    case Kind::Polynomial:
      return fmt::format("{:g}/(1+k/{:g})^{:g}", start_, param_, power_);
  }
  return {};
}

void EpsilonSchedule::validate(std::string_view option) const {
  switch (kind_) {
    case Kind::Constant:
      require_range(option, start_, 0.0, 1.0);
      return;
    case Kind::Linear:
      require_range(fmt::format("{} (linear start)", option), start_, 0.0, 1.0);
      require_range(fmt::format("{} (linear end)", option), end_, 0.0, 1.0);
      if (!(param_ >= 1.0)) {
        throw_invalid_option(fmt::format("{} (linear episodes)", option),
                             fmt::format("{:g}", param_), ">= 1");
      }
      return;
    case Kind::Exponential:
      require_range(fmt::format("{} (exponential start)", option), start_, 0.0, 1.0);
      require_range(fmt::format("{} (exponential end)", option), end_, 0.0, 1.0);
      require_range_open_low(fmt::format("{} (exponential rate)", option), param_, 0.0, 1.0);
      return;
    case Kind::Polynomial:
      require_range(fmt::format("{} (polynomial start)", option), start_, 0.0, 1.0);
      if (!(param_ > 0.0) || !std::isfinite(param_)) {
        throw_invalid_option(fmt::format("{} (polynomial tau)", option),
                             fmt::format("{:g}", param_), "a finite number > 0");
      }
      require_range_open_low(fmt::format("{} (polynomial power)", option), power_, 0.0, 1.0);
      return;
  }
}

void require_range(std::string_view option, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw_invalid_option(option, fmt::format("{:g}", value), fmt::format("[{:g}, {:g}]", lo, hi));
  }
}

void require_range_open_low(std::string_view option, double value, double lo, double hi) {
  if (!(value > lo && value <= hi)) {
    throw_invalid_option(option, fmt::format("{:g}", value), fmt::format("({:g}, {:g}]", lo, hi));
  }
}

void require_finite(std::string_view option, double value) {
  if (!std::isfinite(value)) {
    throw_invalid_option(option, fmt::format("{:g}", value), "a finite number");
  }
}

void require_at_least(std::string_view option, int value, int lo) {
  if (value < lo) {
    throw_invalid_option(option, std::to_string(value), fmt::format("a whole number >= {}", lo));
  }
}

void require_step_size(std::string_view option, const StepSize& alpha) {
  if (alpha.is_constant()) require_range_open_low(option, alpha.constant(), 0.0, 1.0);
}

void require_sizes(std::string_view learner, int num_states, int num_actions) {
  require_at_least(fmt::format("{}: num_states", learner), num_states, 1);
  require_at_least(fmt::format("{}: num_actions", learner), num_actions, 1);
}

void validate_td_options(std::string_view prefix, const StepSize& alpha, double gamma,
                         const EpsilonSchedule& epsilon, double initial_q) {
  require_step_size(fmt::format("{}.alpha", prefix), alpha);
  require_range(fmt::format("{}.gamma", prefix), gamma, 0.0, 1.0);
  epsilon.validate(fmt::format("{}.epsilon", prefix));
  require_finite(fmt::format("{}.initial_q", prefix), initial_q);
}

}  // namespace rl::tabular
