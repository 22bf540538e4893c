#include "tabular/eligibility_traces.hpp"

#include <fmt/format.h>

namespace rl::tabular {

void throw_diverged(const char* learner, const Update& u) {
  throw InvalidOption(fmt::format(
      "{}: the values diverged (TD error {} at s={}, a={}) with alpha = {:g}; use a smaller "
      "alpha or replacing traces",
      learner, u.td_error, u.state, u.action, u.alpha));
}

EligibilityTraces::EligibilityTraces(int num_states, int num_actions)
    : e_(ActionValues::Zero(num_states, num_actions)),
      listed_(static_cast<std::size_t>(num_states) * static_cast<std::size_t>(num_actions), 0) {
  active_.reserve(listed_.size());
}

}  // namespace rl::tabular
