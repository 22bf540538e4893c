// Exercise 13, solved the way the toolkit does it: rl::tabular::NStepTd (tabular/n_step_td.cpp)
// sums the rewards from the back, R_{τ+1} + γ (R_{τ+2} + γ (…)), and adds γ^n V(S_{τ+n}) only
// when the episode has not ended by τ + n.
#include <algorithm>

#include "exercises/13-n-step-td/n_step_td.hpp"

namespace rl::exercises {

double n_step_return(const std::vector<State>& states, const std::vector<double>& rewards,
                     const std::vector<double>& v, int tau, int n, int T, double gamma) {
  // h = min(τ + n, T), without overflowing when T is kEpisodeRunning.
  const int h = T - tau > n ? tau + n : T;
  double g = 0.0;
  double discount = 1.0;
  for (int k = h - 1; k >= tau; --k) {
    g = rewards[static_cast<std::size_t>(k)] + gamma * g;
    discount *= gamma;
  }
  if (h < T) {  // + γ^n V(S_{τ+n})   (7.1)
    g += discount * v[static_cast<std::size_t>(states[static_cast<std::size_t>(h)])];
  }
  return g;
}

}  // namespace rl::exercises
