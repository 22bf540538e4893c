// Exercise 08: write the function of first_visit_mc.hpp. README.md says what it does;
// `exercise check 08` tells you how far you are.
#include "exercises/08-first-visit-mc/first_visit_mc.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

std::vector<FirstVisitReturn> first_visit_returns(const std::vector<State>& states,
                                                  const std::vector<double>& rewards,
                                                  double gamma) {
  // TODO: G ← γG + R backwards over the episode; keep G_t where S_t is visited for the first
  // time, and return those in the order of the first visits.
  RL_EXERCISE_TODO("08-first-visit-mc", "first_visit_returns", states, rewards, gamma);
}

}  // namespace rl::exercises
