// Exercise 19: write the three functions of reinforce.hpp. README.md says what they do;
// `exercise check 19` tells you how far you are.
#include "exercises/19-reinforce/reinforce.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

std::vector<double> softmax_log_gradient(const std::vector<double>& preferences, int action) {
  // TODO: π = softmax(h), then 1[b = a] − π(b) for every action b.
  RL_EXERCISE_TODO("19-reinforce", "softmax_log_gradient", preferences, action);
}

std::vector<double> reinforce_returns(const std::vector<double>& rewards, double gamma) {
  // TODO: G_t = R_{t+1} + γ G_{t+1}, backwards from the end of the episode.
  RL_EXERCISE_TODO("19-reinforce", "reinforce_returns", rewards, gamma);
}

void reinforce_corridor_update(std::vector<double>& theta, const std::vector<int>& actions,
                               const std::vector<double>& rewards, double alpha, double gamma) {
  // TODO: for each step t, θ ← θ + α γ^t G_t ∇ ln π(A_t | θ) (eq. 13.8).
  RL_EXERCISE_TODO("19-reinforce", "reinforce_corridor_update", theta, actions, rewards, alpha,
                   gamma);
}

}  // namespace rl::exercises
