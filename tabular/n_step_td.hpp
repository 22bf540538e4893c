// n-step TD prediction (Sutton & Barto §7.1, eqs. 7.1 and 7.2):
//
//   G_{τ:τ+n} = R_{τ+1} + γ R_{τ+2} + … + γ^{n−1} R_{τ+n} + γ^n V(S_{τ+n})          (7.1)
//   V(S_τ) ← V(S_τ) + α [ G_{τ:τ+n} − V(S_τ) ]                                      (7.2)
//
// The state visited at time τ is updated n steps later, at time t = τ + n − 1, once R_{τ+n} and
// S_{τ+n} are known. When the episode terminates at T, the returns of the last states are cut at
// T (G_{τ:T}, no bootstrap) and they are all updated at once, in order τ = T−n+1, ..., T−1; when
// it is truncated they bootstrap from V(S_T) instead. n = 1 is TD(0) (eq. 6.2) and n ≥ T is
// constant-α every-visit Monte Carlo (eq. 6.1), both exactly: the rewards are summed as
// R_{τ+1} + γ (R_{τ+2} + γ (…)), the same operations as G_t = R_{t+1} + γ G_{t+1}.
//
// The last n + 1 states and rewards sit in a ring buffer allocated once (S&B: "all store and
// access operations can take their index mod n + 1").
#pragma once

#include <span>
#include <vector>

#include "mdp/policy.hpp"
#include "tabular/prediction_common.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct NStepTdOptions {
  int n = 4;                   // steps before bootstrapping, in [1, NStepTd::kMaxN]
  StepSize alpha = 0.1;        // constant in (0, 1], or StepSize::inverse_count() (1/N(s))
  double gamma = 1.0;          // discount in [0, 1]
  double initial_value = 0.0;  // V_0(s) for every state (finite)
};

class NStepTd {
 public:
  static constexpr int kMaxN = 1'000'000;  // the ring buffer holds n + 1 entries

  // Evaluates the policy that act() samples.
  NStepTd(mdp::TabularPolicy policy, NStepTdOptions options = {});
  // A Markov reward process such as the random walk: one action, 0, which act() returns.
  NStepTd(int num_states, NStepTdOptions options = {});

  // A_t ~ π(·|s): the policy being evaluated.
  Action act(State s, Rng& rng) const { return policy_.sample(s, rng); }
  // Records the step of time t and makes the updates that became possible: none in the first
  // n − 1 steps, then the one of τ = t − n + 1, and at the end of the episode those of every
  // remaining τ. Returns the first update of this call with count = how many were made (all are
  // in last_updates()). Throws std::logic_error when t does not continue the episode (t.state
  // differs from the previous t.next), std::invalid_argument for a state out of range.
  Update update(const Transition& t);
  // Drops a partly seen episode (the episode loop calls this before each episode).
  void begin_episode() { time_ = 0; }

  std::span<const Update> last_updates() const { return last_updates_; }
  const Values& v() const { return v_; }
  void set_v(State s, double value) { v_(s) = value; }
  int num_states() const { return static_cast<int>(v_.size()); }
  const mdp::TabularPolicy& policy() const { return policy_; }
  const NStepTdOptions& options() const { return options_; }

 private:
  std::size_t slot(int time) const { return static_cast<std::size_t>(time % (options_.n + 1)); }
  // V(S_τ) towards `rewards` (R_{τ+1} + … + γ^(end−τ−1) R_end), plus discount · V(S_end) when
  // `bootstrap` (discount = γ^(end−τ)).
  Update update_state(int tau, double rewards, double discount, int end, bool bootstrap);

  NStepTdOptions options_;
  mdp::TabularPolicy policy_;
  Values v_;
  StepSizes alpha_;
  // The ring buffer: S_k and R_k at slot(k) for the last n + 1 times k (R_0 is unused).
  std::vector<State> states_;
  std::vector<double> rewards_;
  std::vector<double> returns_;    // at the end of an episode: the reward sums of each τ left
  std::vector<double> discounts_;  // ... and their γ^(T−τ)
  int time_ = 0;                   // the number of steps seen in this episode
  std::vector<Update> last_updates_;
};

}  // namespace rl::tabular
