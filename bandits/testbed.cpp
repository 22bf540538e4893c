#include "bandits/testbed.hpp"

#include <cmath>
#include <utility>

#include <fmt/core.h>

#include "core/errors.hpp"

namespace rl::bandits {

std::string to_string(ArmKind kind) {
  return kind == ArmKind::Gaussian ? "gaussian" : "bernoulli";
}

namespace {

void check_non_negative(const char* name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw InvalidOption(fmt::format("{} = {}: allowed: a finite number >= 0", name, value));
  }
}

void check_means(ArmKind kind, const std::vector<double>& means, const char* name) {
  for (std::size_t a = 0; a < means.size(); ++a) {
    const double m = means[a];
    if (!std::isfinite(m)) {
      throw InvalidOption(fmt::format("{}[{}] = {}: allowed: a finite number", name, a, m));
    }
    if (kind == ArmKind::Bernoulli && (m < 0.0 || m > 1.0)) {
      throw InvalidOption(fmt::format(
          "{}[{}] = {} for a Bernoulli arm: allowed: a probability in [0, 1]", name, a, m));
    }
  }
}

}  // namespace

Testbed::Testbed(ArmKind kind, std::vector<double> means, double reward_sd, double walk_sd)
    : kind_(kind), means_(std::move(means)), reward_sd_(reward_sd), walk_sd_(walk_sd) {
  if (means_.empty()) throw InvalidOption("a testbed needs at least one arm; got 0 means");
  check_means(kind_, means_, "means");
  check_non_negative("TestbedOptions.reward_sd", reward_sd_);
  check_non_negative("TestbedOptions.walk_sd", walk_sd_);
  find_best();
}

void Testbed::walk(Rng& rng) {
  for (double& m : means_) {
    m += walk_sd_ * standard_normal(rng);
    if (kind_ == ArmKind::Bernoulli) m = std::clamp(m, 0.0, 1.0);
  }
  find_best();
}

void Testbed::find_best() {
  best_arm_ = 0;
  best_mean_ = means_[0];
  for (int a = 1; a < arms(); ++a) {
    if (means_[a] > best_mean_) {
      best_mean_ = means_[a];
      best_arm_ = a;
    }
  }
}

void validate(const TestbedOptions& options) {
  if (options.arms < 1 || options.arms > 100000) {
    throw InvalidOption(fmt::format(
        "TestbedOptions.arms = {}: allowed: a whole number in [1, 100000]", options.arms));
  }
  if (!std::isfinite(options.mean_offset)) {
    throw InvalidOption(fmt::format("TestbedOptions.mean_offset = {}: allowed: a finite number",
                                    options.mean_offset));
  }
  check_non_negative("TestbedOptions.means_sd", options.means_sd);
  check_non_negative("TestbedOptions.reward_sd", options.reward_sd);
  check_non_negative("TestbedOptions.walk_sd", options.walk_sd);
  if (!options.fixed_means.empty()) {
    if (static_cast<int>(options.fixed_means.size()) != options.arms) {
      throw InvalidOption(fmt::format(
          "TestbedOptions.fixed_means = {} values: allowed: one mean per arm (arms = {})",
          options.fixed_means.size(), options.arms));
    }
    check_means(options.kind, options.fixed_means, "TestbedOptions.fixed_means");
  }
}

Testbed make_testbed(const TestbedOptions& options, Rng& rng) {
  validate(options);
  std::vector<double> means = options.fixed_means;
  if (means.empty()) {
    means.resize(static_cast<std::size_t>(options.arms));
    if (options.kind == ArmKind::Gaussian) {
      for (double& m : means) m = options.mean_offset + options.means_sd * standard_normal(rng);
    } else {
      for (double& m : means) m = uniform01(rng);
    }
  }
  return Testbed(options.kind, std::move(means), options.reward_sd, options.walk_sd);
}

std::string describe(const TestbedOptions& o) {
  std::string text;
  if (o.kind == ArmKind::Gaussian) {
    if (!o.fixed_means.empty()) {
      text = fmt::format("{} Gaussian arms with fixed means, R ~ N(q*(a), {:g})", o.arms,
                         o.reward_sd * o.reward_sd);
    } else if (o.means_sd == 0.0) {
      text = fmt::format("{} Gaussian arms, q*(a) = {:g} at start, R ~ N(q*(a), {:g})", o.arms,
                         o.mean_offset, o.reward_sd * o.reward_sd);
    } else {
      text = fmt::format("{} Gaussian arms, q*(a) ~ N({:g}, {:g}), R ~ N(q*(a), {:g})", o.arms,
                         o.mean_offset, o.means_sd * o.means_sd, o.reward_sd * o.reward_sd);
    }
  } else {
    text = o.fixed_means.empty()
               ? fmt::format("{} Bernoulli arms, q*(a) ~ U(0, 1), R in {{0, 1}}", o.arms)
               : fmt::format("{} Bernoulli arms with fixed means, R in {{0, 1}}", o.arms);
  }
  if (o.walk_sd > 0.0) {
    text += fmt::format(", q*(a) random walk N(0, {:g}^2) per step", o.walk_sd);
  }
  return text;
}

}  // namespace rl::bandits
