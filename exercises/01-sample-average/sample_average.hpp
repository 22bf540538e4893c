// Exercise 01: the incremental sample average and ε-greedy selection (Sutton & Barto §2.2–2.4).
#pragma once

#include <vector>

#include "core/rng.hpp"

namespace rl::exercises {

// The estimate of an arm after its n-th reward (n ≥ 1), from the estimate after n − 1 rewards:
//   Q_{n+1} = Q_n + (1/n) [R_n − Q_n]                                    (eq. 2.3)
double sample_average_update(double q, double reward, int n);

// ε-greedy selection: with probability ε an arm drawn uniformly from all of them, otherwise an
// arm with the largest estimate, ties broken uniformly at random. Random numbers come from `rng`
// only (rl::uniform01, rl::uniform_int).
int epsilon_greedy(const std::vector<double>& q, double epsilon, Rng& rng);

}  // namespace rl::exercises
