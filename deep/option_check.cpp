#include "deep/option_check.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "core/errors.hpp"

namespace rl::deep {

void OptionCheck::fail(const std::string& what) const {
  throw InvalidOption(who_ + ": " + what);
}

void OptionCheck::positive(const char* name, double v) const {
  if (!(v > 0.0) || !std::isfinite(v))
    fail(fmt::format("{} must be finite and > 0, got {}", name, v));
}

void OptionCheck::non_negative(const char* name, double v) const {
  if (!(v >= 0.0) || !std::isfinite(v))
    fail(fmt::format("{} must be finite and >= 0, got {}", name, v));
}

void OptionCheck::unit(const char* name, double v) const {
  if (!(v >= 0.0 && v <= 1.0)) fail(fmt::format("{} must be in [0, 1], got {}", name, v));
}

void OptionCheck::at_least(const char* name, long long v, long long min) const {
  if (v < min) fail(fmt::format("{} must be >= {}, got {}", name, min, v));
}

void OptionCheck::hidden_sizes(const char* name, const std::vector<int>& sizes) const {
  for (const int n : sizes) {
    if (n < 1) fail(fmt::format("{} must all be >= 1, got {{{}}}", name, fmt::join(sizes, ", ")));
  }
}

}  // namespace rl::deep
