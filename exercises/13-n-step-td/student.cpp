// Exercise 13: write the function of n_step_td.hpp. README.md says what it does;
// `exercise check 13` tells you how far you are.
#include "exercises/13-n-step-td/n_step_td.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double n_step_return(const std::vector<State>& states, const std::vector<double>& rewards,
                     const std::vector<double>& v, int tau, int n, int T, double gamma) {
  // TODO: eq. 7.1. Sum the discounted rewards R_{τ+1} .. R_{min(τ+n, T)}, then add
  // γ^n V(S_{τ+n}) only if τ + n < T.
  RL_EXERCISE_TODO("13-n-step-td", "n_step_return", states, rewards, v, tau, n, T, gamma);
}

}  // namespace rl::exercises
