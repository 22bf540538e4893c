// Exercise 20: write the two functions of gae.hpp. README.md says what they do;
// `exercise check 20` tells you how far you are.
#include "exercises/20-gae/gae.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

std::vector<double> gae_td_residuals(const std::vector<double>& rewards,
                                     const std::vector<double>& values,
                                     const std::vector<bool>& dones, double last_value,
                                     double gamma) {
  // TODO: δ_t = r_t + γ (1 − done_t) V(s_{t+1}) − V(s_t) for every step t.
  RL_EXERCISE_TODO("20-gae", "gae_td_residuals", rewards, values, dones, last_value, gamma);
}

std::vector<double> gae_advantages(const std::vector<double>& rewards,
                                   const std::vector<double>& values,
                                   const std::vector<bool>& dones, double last_value, double gamma,
                                   double lambda) {
  // TODO: A_t = δ_t + γλ (1 − done_t) A_{t+1}, backwards from the last step.
  RL_EXERCISE_TODO("20-gae", "gae_advantages", rewards, values, dones, last_value, gamma, lambda);
}

}  // namespace rl::exercises
