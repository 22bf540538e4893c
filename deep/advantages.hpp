// Returns and advantages over one rollout, for policy gradients and actor-critic methods.
//
// A rollout is T consecutive steps t = 0..T−1 of one environment, possibly spanning several
// episodes: step t starts in s_t, takes a_t, receives r_t and lands in s_{t+1}. An episode ends at
// step t when terminated[t] (a terminal state: the future is worth 0) or truncated[t] (a time
// limit: the future is still worth V(s_{t+1}), so returns bootstrap from it; Pardo et al. 2018,
// "Time limits in reinforcement learning"). If both flags are set, termination wins.
// After an episode end, s_{t+1} in the rollout is the first state of the next episode.
//
// The value of the state step t led to, written V(s′_t) below, is therefore
//   - 0                     if terminated[t];
//   - values[t + 1]          if step t did not end its episode and t < T − 1;
//   - last_value             if t = T − 1 and its episode goes on, or it was truncated: V(s_T),
//                            the bootstrap value of the state after the last step;
//   - next_values[t]         if truncated[t] and t < T − 1: the value of the episode's final
//                            state, which the rollout does not otherwise hold. next_values may be
//                            left empty if no episode is truncated before the last step; if it is
//                            given (T entries), it is used for every step that did not terminate.
//
// Every function validates (rl::InvalidOption naming the problem): all vectors of T ≥ 1 entries
// (next_values: 0 or T), finite rewards and values, γ and λ in [0, 1], n ≥ 1.
#pragma once

#include <vector>

namespace rl::deep {

struct Rollout {
  std::vector<double> rewards = {};   // r_t
  std::vector<double> values = {};    // V(s_t), the critic's estimate (the baseline)
  std::vector<bool> terminated = {};  // step t reached a terminal state
  std::vector<bool> truncated = {};   // step t hit a time limit (bootstrap from V(s′_t))
  double last_value = 0.0;  // V(s_T), the bootstrap value of the state after the last step
  std::vector<double> next_values = {};  // optional: V(s′_t) for every step (see above)
};

// Reward-to-go (the discounted return from step t to the end of its episode; Sutton & Barto
// eq. 3.8), computed backwards:
//   G_t = r_t + γ V(s′_t)            if step t ends its episode or the rollout
//   G_t = r_t + γ G_{t+1}            otherwise
// so a terminated episode gives the Monte Carlo return Σ_l γ^l r_{t+l}, and a truncated or
// unfinished one adds γ^k V of the state where it was cut. This is the target of REINFORCE with
// reward-to-go and the critic's Monte Carlo target.
std::vector<double> reward_to_go(const Rollout& rollout, double gamma);

// The Monte Carlo return of the whole episode, given to each of its steps: step t of an episode
// whose first step in the rollout is t0 gets G_{t0} (the reward-to-go above at t0). This is the
// R(τ) of the simplest policy gradient (Spinning Up, "Intro to policy optimization", part 3),
// before reward-to-go lowers its variance. An episode that began before the rollout starts at 0.
std::vector<double> episode_returns(const Rollout& rollout, double gamma);

// n-step returns (Sutton & Barto eq. 7.1): with k = min(n, steps from t to the end of its
// episode or the rollout),
//   G_t^(n) = Σ_{l=0}^{k−1} γ^l r_{t+l} + γ^k V(s′_{t+k−1})
// where V(s′) is values[t + n] when the n steps stay inside the episode, and 0 after a
// termination. n = 1 is the one-step TD target; n ≥ T the reward-to-go.
std::vector<double> n_step_returns(const Rollout& rollout, double gamma, int n);

// One-step TD errors δ_t = r_t + γ V(s′_t) − V(s_t), with V(s′_t) as above (0 if terminated).
std::vector<double> td_errors(const Rollout& rollout, double gamma);

// Generalized advantage estimation (Schulman et al. 2016, "High-dimensional continuous control
// using generalized advantage estimation", eq. 16):
//   δ_t = r_t + γ (1 − done_t) V(s_{t+1}) − V(s_t)       (bootstrapping on truncation)
//   A_t = Σ_{l≥0} (γλ)^l δ_{t+l}, the sum stopping at the end of the episode,
// computed backwards: A_t = δ_t + γλ A_{t+1}, with A_{t+1} taken as 0 when step t ends its
// episode or the rollout. λ = 0 gives A_t = δ_t; λ = 1 gives reward_to_go − values.
struct GaeResult {
  std::vector<double> advantages;  // A_t
  std::vector<double> returns;     // A_t + V(s_t): the TD(λ) targets for the critic
};
GaeResult gae(const Rollout& rollout, double gamma, double lambda);
// The same into `out`, reusing its vectors' storage (no allocation once they are large enough).
void gae(const Rollout& rollout, double gamma, double lambda, GaeResult& out);

// Advantages minus a baseline: returns[t] − values[t] (the REINFORCE-with-baseline weights).
// Throws rl::InvalidOption if the sizes differ.
std::vector<double> subtract_baseline(const std::vector<double>& returns,
                                      const std::vector<double>& values);

// Normalisation in place (as in PPO implementations): A_t ← (A_t − mean) / (std + ε), with the
// population standard deviation std = √((1/T) Σ (A_t − mean)²). The result has mean 0 and
// standard deviation std/(std + ε) ≈ 1; ε > 0 keeps a constant batch finite (it becomes all 0).
// Throws rl::InvalidOption if empty, non-finite or ε ≤ 0.
void normalize_advantages(std::vector<double>& advantages, double epsilon = 1e-8);

}  // namespace rl::deep
