// Exercise 21: PPO's clipped surrogate objective and its gradient (Schulman, Wolski, Dhariwal,
// Radford & Klimov 2017, "Proximal policy optimization algorithms", eq. 7).
#pragma once

namespace rl::exercises {

// One sample's term of L^CLIP, with the probability ratio r = π_θ(a|s) / π_old(a|s) ≥ 0, the
// advantage A and the clip range ε in (0, 1):
//   L = min( r A, clip(r, 1 − ε, 1 + ε) A )                                       (eq. 7)
double ppo_clipped_objective(double ratio, double advantage, double epsilon);

// ∂L/∂ log π_θ(a|s), the number PPO hands to the policy network's backward pass. The ratio is
// r = exp(log π_θ − log π_old), so ∂r/∂ log π_θ = r and ∂L/∂ log π_θ = r ∂L/∂r, where ∂L/∂r is
// A when the unclipped term r A is the minimum and 0 when the clipped term is (at a tie, count
// the unclipped term: r A).
double ppo_clipped_objective_gradient(double ratio, double advantage, double epsilon);

}  // namespace rl::exercises
