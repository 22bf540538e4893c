#include "tabular/dp_checks.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::tabular::detail {

void check_gamma(std::string_view options, double gamma) {
  if (!(gamma >= 0.0 && gamma <= 1.0)) {
    throw InvalidOption(fmt::format("{}.gamma = {} is out of range [0, 1]", options, gamma));
  }
}

void check_theta(std::string_view options, double theta) {
  if (!(theta >= 0.0 && std::isfinite(theta))) {
    throw InvalidOption(
        fmt::format("{}.theta = {} is out of range: expected a finite θ ≥ 0", options, theta));
  }
}

void check_tie_tolerance(std::string_view options, double tolerance) {
  if (!(tolerance >= 0.0 && std::isfinite(tolerance))) {
    throw InvalidOption(
        fmt::format("{}.tie_tolerance = {} is out of range: expected a finite tolerance ≥ 0",
                    options, tolerance));
  }
}

void check_count(std::string_view options, std::string_view name, int value, int min, int max) {
  if (value < min || value > max) {
    throw InvalidOption(
        fmt::format("{}.{} = {} is out of range [{}, {}]", options, name, value, min, max));
  }
}

}  // namespace rl::tabular::detail
