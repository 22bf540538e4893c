// Exercise 09: write the function of td_zero.hpp. README.md says what it does;
// `exercise check 09` tells you how far you are.
#include "exercises/09-td-zero/td_zero.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double td_zero_update(std::vector<double>& v, State s, double reward, State next, bool terminal,
                      double alpha, double gamma) {
  // TODO: eq. 6.2. Move v[s] towards the one-step target and return the TD error.
  RL_EXERCISE_TODO("09-td-zero", "td_zero_update", v, s, reward, next, terminal, alpha, gamma);
}

}  // namespace rl::exercises
