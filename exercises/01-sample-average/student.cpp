// Exercise 01: write the two functions of sample_average.hpp. README.md says what they do;
// `exercise check 01` tells you how far you are.
#include "exercises/01-sample-average/sample_average.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double sample_average_update(double q, double reward, int n) {
  // TODO: eq. 2.3. Replace the line below by the new estimate.
  RL_EXERCISE_TODO("01-sample-average", "sample_average_update", q, reward, n);
}

int epsilon_greedy(const std::vector<double>& q, double epsilon, Rng& rng) {
  // TODO: explore with probability epsilon, else take an arg-max (ties at random).
  RL_EXERCISE_TODO("01-sample-average", "epsilon_greedy", q, epsilon, rng);
}

}  // namespace rl::exercises
