// Exercise 03: the gradient bandit algorithm (Sutton & Barto §2.8, eqs. 2.11 and 2.12).
#pragma once

#include <vector>

namespace rl::exercises {

// The soft-max policy of the preferences H (one per arm):
//   π(a) = e^{H(a)} / Σ_b e^{H(b)}                                        (eq. 2.11)
// Returns π, one probability per arm, summing to 1. Must not overflow for large preferences
// (subtracting max_b H(b) from every H changes nothing in π).
std::vector<double> softmax_policy(const std::vector<double>& h);

// One step of stochastic gradient ascent on the preferences after arm A_t = `arm` paid R_t =
// `reward`, with π_t = `pi` (the policy that chose the arm) and the baseline R̄_t = `baseline`
// (0 without a baseline):
//   H_{t+1}(A_t) = H_t(A_t) + α (R_t − R̄_t) (1 − π_t(A_t))
//   H_{t+1}(a)   = H_t(a)   − α (R_t − R̄_t) π_t(a)            for all a ≠ A_t     (eq. 2.12)
// Returns H_{t+1}; h and pi have one entry per arm.
std::vector<double> gradient_bandit_update(const std::vector<double>& h,
                                           const std::vector<double>& pi, int arm, double reward,
                                           double baseline, double alpha);

}  // namespace rl::exercises
