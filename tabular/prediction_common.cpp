#include "tabular/prediction_common.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace rl::tabular {

mdp::TabularPolicy single_action_policy(int num_states) {
  require_at_least("single_action_policy: num_states", num_states, 1);
  mdp::TabularPolicy pi(num_states, 1);
  for (State s = 0; s < num_states; ++s) pi.set(s, 0, 1.0);
  return pi;
}

void require_state(std::string_view learner, std::string_view field, State s, int num_states) {
  if (s < 0 || s >= num_states) {
    throw std::invalid_argument(fmt::format("{}: {} {} is out of range: allowed 0 <= {} < {}",
                                            learner, field, s, field, num_states));
  }
}

void require_policy(std::string_view learner, const mdp::TabularPolicy& policy) {
  require_sizes(learner, policy.num_states(), policy.num_actions());
  for (State s = 0; s < policy.num_states(); ++s) {
    double sum = 0.0;
    for (Action a = 0; a < policy.num_actions(); ++a) {
      const double p = policy.prob(s, a);
      if (!(p >= 0.0 && p <= 1.0)) {
        throw InvalidOption(fmt::format(
            "{}: policy probability pi({}|{}) = {:g} is out of range: allowed 0 <= p <= 1", learner,
            a, s, p));
      }
      sum += p;
    }
    if (sum != 0.0 && std::abs(sum - 1.0) > 1e-9) {
      throw InvalidOption(fmt::format(
          "{}: policy row of state {} sums to {:.12g}: allowed 1 (within 1e-9), or 0 for a "
          "terminal state",
          learner, s, sum));
    }
  }
}

void validate_prediction_options(std::string_view prefix, const StepSize& alpha, double gamma,
                                 double initial_value) {
  require_step_size(fmt::format("{}.alpha", prefix), alpha);
  require_range(fmt::format("{}.gamma", prefix), gamma, 0.0, 1.0);
  require_finite(fmt::format("{}.initial_value", prefix), initial_value);
}

}  // namespace rl::tabular
