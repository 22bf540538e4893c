// TD(0) prediction (Sutton & Barto §6.1, eq. 6.2):
//
//   V(S) ← V(S) + α [ R + γ V(S′) − V(S) ]
//
// After every step the estimate of the state just left moves towards the one-step target: the
// reward plus the discounted estimate of the next state (0 when S′ is terminal). It learns v_π of
// the policy that generates the steps, here the TabularPolicy that act() samples.
//
//   TdZero td(mdp::TabularPolicy::uniform(mdp), {.alpha = 0.1, .initial_value = 0.5});
//   run_episodes(env, td, rng, 100);         // tabular/episode_loop.hpp
//   Update u = td.update({s, a, r, s2, terminated, truncated});   // or by hand
#pragma once

#include "mdp/policy.hpp"
#include "tabular/prediction_common.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct TdZeroOptions {
  StepSize alpha = 0.1;        // constant in (0, 1], or StepSize::inverse_count() (1/N(s))
  double gamma = 1.0;          // discount in [0, 1]
  double initial_value = 0.0;  // V_0(s) for every state (finite); terminal next states count 0
};

class TdZero {
 public:
  // Evaluates the policy that act() samples.
  TdZero(mdp::TabularPolicy policy, TdZeroOptions options = {});
  // A Markov reward process such as the random walk: one action, 0, which act() returns.
  TdZero(int num_states, TdZeroOptions options = {});

  // A_t ~ π(·|s): the policy being evaluated.
  Action act(State s, Rng& rng) const { return policy_.sample(s, rng); }
  // One backup of V(t.state) by eq. 6.2 (target R when t.terminated). Throws
  // std::invalid_argument when a state is out of range.
  Update update(const Transition& t);

  const Values& v() const { return v_; }
  void set_v(State s, double value) { v_(s) = value; }
  int num_states() const { return static_cast<int>(v_.size()); }
  const mdp::TabularPolicy& policy() const { return policy_; }
  const TdZeroOptions& options() const { return options_; }

 private:
  TdZeroOptions options_;
  mdp::TabularPolicy policy_;
  Values v_;
  StepSizes alpha_;
};

}  // namespace rl::tabular
