// Exercise 20: generalized advantage estimation (Schulman, Moritz, Levine, Jordan & Abbeel 2016,
// "High-dimensional continuous control using generalized advantage estimation", eq. 16).
//
// A rollout is T consecutive steps t = 0 .. T − 1 of one environment, possibly spanning several
// episodes: step t starts in s_t with value values[t] = V(s_t) and receives rewards[t] = r_t.
// dones[t] says that step t reached a terminal state: its episode ended, the terminal state is
// worth 0, and s_{t+1} (values[t + 1]) is the first state of the next episode. last_value is
// V(s_T), the value of the state after the last step: a rollout cut in the middle of an episode
// bootstraps from it.
#pragma once

#include <vector>

namespace rl::exercises {

// The one-step TD residuals, T entries:
//   δ_t = r_t + γ (1 − done_t) V(s_{t+1}) − V(s_t)
// with V(s_{t+1}) = values[t + 1] for t < T − 1 and last_value for t = T − 1.
std::vector<double> gae_td_residuals(const std::vector<double>& rewards,
                                     const std::vector<double>& values,
                                     const std::vector<bool>& dones, double last_value,
                                     double gamma);

// The GAE(γ, λ) advantages, T entries:
//   A_t = Σ_{l ≥ 0} (γλ)^l δ_{t+l}, the sum stopping at the end of step t's episode,
// that is, backwards from the end: A_t = δ_t + γλ (1 − done_t) A_{t+1}, with A_T = 0.
std::vector<double> gae_advantages(const std::vector<double>& rewards,
                                   const std::vector<double>& values,
                                   const std::vector<bool>& dones, double last_value, double gamma,
                                   double lambda);

}  // namespace rl::exercises
