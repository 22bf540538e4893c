#include "deep/option_check.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "core/errors.hpp"

namespace rl::deep {

void OptionCheck::fail(const std::string& what) const {
  throw InvalidOption(who_ + "." + what);
}

void OptionCheck::fail(const char* name, const std::string& value,
                       const std::string& allowed) const {
  throw_invalid_option(who_ + "." + name, value, allowed);
}

void OptionCheck::positive(const char* name, double v) const {
  if (!(v > 0.0) || !std::isfinite(v)) fail(name, fmt::format("{}", v), "a finite number > 0");
}

void OptionCheck::non_negative(const char* name, double v) const {
  if (!(v >= 0.0) || !std::isfinite(v)) fail(name, fmt::format("{}", v), "a finite number >= 0");
}

void OptionCheck::unit(const char* name, double v) const {
  if (!(v >= 0.0 && v <= 1.0)) fail(name, fmt::format("{}", v), "[0, 1]");
}

void OptionCheck::at_least(const char* name, long long v, long long min) const {
  if (v < min) fail(name, std::to_string(v), fmt::format("a whole number >= {}", min));
}

void OptionCheck::hidden_sizes(const char* name, const std::vector<int>& sizes) const {
  for (const int n : sizes) {
    if (n < 1) fail(name, fmt::format("{{{}}}", fmt::join(sizes, ", ")), "sizes >= 1");
  }
}

}  // namespace rl::deep
