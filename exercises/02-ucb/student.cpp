// Exercise 02: write the two functions of ucb.hpp. README.md says what they do;
// `exercise check 02` tells you how far you are.
#include "exercises/02-ucb/ucb.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double ucb_bound(double q, int n, int t, double c) {
  // TODO: eq. 2.10, with +infinity for an arm that was never pulled.
  RL_EXERCISE_TODO("02-ucb", "ucb_bound", q, n, t, c);
}

int ucb_select(const std::vector<double>& q, const std::vector<int>& n, int t, double c, Rng& rng) {
  // TODO: the arm with the largest ucb_bound, ties broken at random.
  RL_EXERCISE_TODO("02-ucb", "ucb_select", q, n, t, c, rng);
}

}  // namespace rl::exercises
