// Exercise 03, solved the way the toolkit does it: rl::bandits::GradientBandit
// (bandits/gradient_bandit.cpp: compute_probabilities for eq. 2.11, update for eq. 2.12).
#include <algorithm>
#include <cmath>

#include "exercises/03-gradient-bandit/gradient_bandit.hpp"

namespace rl::exercises {

std::vector<double> softmax_policy(const std::vector<double>& h) {
  // Subtracting max H changes nothing mathematically and keeps exp() from overflowing.
  const double max_h = *std::max_element(h.begin(), h.end());
  std::vector<double> pi(h.size());
  double sum = 0.0;
  for (std::size_t a = 0; a < h.size(); ++a) {
    pi[a] = std::exp(h[a] - max_h);
    sum += pi[a];
  }
  for (double& p : pi) p /= sum;
  return pi;
}

std::vector<double> gradient_bandit_update(const std::vector<double>& h,
                                           const std::vector<double>& pi, int arm, double reward,
                                           double baseline, double alpha) {
  std::vector<double> next = h;
  const double step = alpha * (reward - baseline);
  for (std::size_t a = 0; a < h.size(); ++a) {
    const double indicator = static_cast<int>(a) == arm ? 1.0 : 0.0;
    next[a] += step * (indicator - pi[a]);  // H(a) ← H(a) + α (R − R̄) (1[a = A] − π(a))  (2.12)
  }
  return next;
}

}  // namespace rl::exercises
