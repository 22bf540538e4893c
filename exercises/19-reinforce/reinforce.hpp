// Exercise 19: REINFORCE, Monte Carlo policy gradient, for a softmax policy (Sutton & Barto
// §13.3, eqs. 13.8 and 13.9; Example 13.1, the short corridor).
#pragma once

#include <vector>

namespace rl::exercises {

// The gradient of ln π(a) with respect to the action preferences h (one entry per action) of a
// softmax policy π(b) = exp h_b / Σ_c exp h_c:
//   ∂ ln π(a) / ∂h_b = 1[b = a] − π(b)                   (eq. 13.9 with x(s, b) = e_b)
// One entry per action.
std::vector<double> softmax_log_gradient(const std::vector<double>& preferences, int action);

// The returns of an episode S_0, A_0, R_1, …, R_T, with rewards[t] = R_{t+1}:
//   G_t = Σ_{k=t+1}^{T} γ^{k−t−1} R_k = R_{t+1} + γ G_{t+1},     G_T = 0
// One entry per step t = 0 … T − 1.
std::vector<double> reinforce_returns(const std::vector<double>& rewards, double gamma);

// The REINFORCE update (S&B p. 328, eq. 13.8) after an episode of a policy whose preferences
// are the parameters themselves, h(s, b, θ) = θ_b in every state (the short corridor's features
// x(s, b) = e_b). For t = 0, 1, …, T − 1, with actions[t] = A_t and π from the current θ:
//   θ ← θ + α γ^t G_t ∇ ln π(A_t | θ)
// θ changes during the loop: step t uses the θ left by step t − 1, as the book's box does.
void reinforce_corridor_update(std::vector<double>& theta, const std::vector<int>& actions,
                               const std::vector<double>& rewards, double alpha, double gamma);

}  // namespace rl::exercises
