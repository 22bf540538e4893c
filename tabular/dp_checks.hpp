// Option checks shared by the dynamic-programming algorithms. Each throws rl::InvalidOption with
// a message that names the option, its value and the allowed range, e.g.
//   "ValueIterationOptions.gamma = 1.5 is out of range [0, 1]".
#pragma once

#include <string_view>

namespace rl::tabular::detail {

void check_gamma(std::string_view options, double gamma);              // [0, 1]
void check_theta(std::string_view options, double theta);              // [0, ∞), finite
void check_tie_tolerance(std::string_view options, double tolerance);  // [0, ∞), finite
void check_count(std::string_view options, std::string_view name, int value, int min, int max);

}  // namespace rl::tabular::detail
