// Exercise 13: the n-step return (Sutton & Barto §7.1, eqs. 7.1 and 7.2).
#pragma once

#include <limits>
#include <vector>

#include "core/types.hpp"

namespace rl::exercises {

// T while the episode has not ended yet (the book's T = ∞).
inline constexpr int kEpisodeRunning = std::numeric_limits<int>::max();

// The n-step return of time τ, from an episode stored as states[k] = S_k and rewards[k] = R_{k+1}:
//
//   G_{τ:τ+n} = R_{τ+1} + γ R_{τ+2} + … + γ^{n−1} R_{τ+n} + γ^n V(S_{τ+n})         (7.1)
//
// when τ + n < T. When the episode ends first (τ + n ≥ T) the sum stops at R_T and nothing is
// bootstrapped: G_{τ:τ+n} = G_τ, the Monte Carlo return (S_T is terminal, its value is 0).
// `T` is the episode's length once it has ended, or kEpisodeRunning before. The entries needed
// are rewards[τ .. min(τ+n, T) − 1] and, when bootstrapping, states[τ + n]; `v` is the table V,
// one entry per state. Requires 0 ≤ τ < T and n ≥ 1.
double n_step_return(const std::vector<State>& states, const std::vector<double>& rewards,
                     const std::vector<double>& v, int tau, int n, int T, double gamma);

}  // namespace rl::exercises
