// Exercise 03: write the two functions of gradient_bandit.hpp. README.md says what they do;
// `exercise check 03` tells you how far you are.
#include "exercises/03-gradient-bandit/gradient_bandit.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

std::vector<double> softmax_policy(const std::vector<double>& h) {
  // TODO: eq. 2.11, without overflowing for large H.
  RL_EXERCISE_TODO("03-gradient-bandit", "softmax_policy", h);
}

std::vector<double> gradient_bandit_update(const std::vector<double>& h,
                                           const std::vector<double>& pi, int arm, double reward,
                                           double baseline, double alpha) {
  // TODO: eq. 2.12 for every arm: the pulled one and the others.
  RL_EXERCISE_TODO("03-gradient-bandit", "gradient_bandit_update", h, pi, arm, reward, baseline,
                   alpha);
}

}  // namespace rl::exercises
