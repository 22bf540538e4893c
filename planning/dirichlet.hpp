// Dirichlet noise for MCTS root priors (AlphaZero): P(s0, a) ← (1 − ε) p_a + ε η_a, η ~ Dir(α).
//
// Own samplers from uniform01, so the numbers are the same with every standard library.
#pragma once

#include <span>
#include <vector>

#include "core/types.hpp"

namespace rl::planning {

// A standard normal by Box–Muller.
double sample_normal(Rng& rng);
// Gamma(shape, 1) by Marsaglia & Tsang (2000); shape < 1 via Gamma(shape + 1) · U^(1/shape).
double sample_gamma(double shape, Rng& rng);
// η ~ Dirichlet(α, ..., α) with n components (normalised Gamma(α) draws).
std::vector<double> sample_dirichlet(int n, double alpha, Rng& rng);
// priors ← (1 − ε) priors + ε η, η ~ Dir(α). Throws InvalidOption unless α > 0 and ε ∈ [0, 1].
void add_dirichlet_noise(std::span<double> priors, double alpha, double epsilon, Rng& rng);

}  // namespace rl::planning
