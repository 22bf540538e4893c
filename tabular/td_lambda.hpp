// TD(λ) prediction with eligibility traces (Sutton & Barto §12.2, eqs. 12.5–12.7, tabular):
//
//   z(s) ← γλ z(s) for every s,  then  z(S_t) ← z(S_t) + 1   (accumulating, eq. 12.5)
//                                  or   z(S_t) ← 1            (replacing; S&B 1st ed. §7.8)
//   δ_t = R_{t+1} + γ V(S_{t+1}) − V(S_t)                                        (eq. 12.6)
//   V(s) ← V(s) + α δ_t z(s) for every s                                         (eq. 12.7)
//
// Every step's TD error is credited to all states visited earlier in the episode, in proportion
// to their trace, which fades by γλ per step: λ = 0 is TD(0) (exactly: z is 0 everywhere but
// at S_t, where it is 1), and λ = 1 with γ = 1 approaches every-visit Monte Carlo (online, so not
// exactly). The traces are cleared at the end of each episode.
//
// The book sweeps "for every s". Here the traces also keep the list of states visited in the
// episode (only those can be nonzero), and the decay and the update loop over it: the same
// numbers, in time proportional to the states visited instead of all S.
#pragma once

#include <cstdint>
#include <vector>

#include "mdp/policy.hpp"
#include "tabular/eligibility_traces.hpp"
#include "tabular/prediction_common.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct TdLambdaOptions {
  double lambda = 0.8;                         // trace decay in [0, 1]
  double alpha = 0.1;                          // constant step size in (0, 1]
  double gamma = 1.0;                          // discount in [0, 1]
  TraceKind traces = TraceKind::Accumulating;  // or TraceKind::Replacing
  double initial_value = 0.0;                  // V_0(s) for every state (finite)
};

class TdLambda {
 public:
  // Evaluates the policy that act() samples.
  TdLambda(mdp::TabularPolicy policy, TdLambdaOptions options = {});
  // A Markov reward process such as the random walk: one action, 0, which act() returns.
  TdLambda(int num_states, TdLambdaOptions options = {});

  // A_t ~ π(·|s): the policy being evaluated.
  Action act(State s, Rng& rng) const { return policy_.sample(s, rng); }
  // One step of eqs. 12.5–12.7. The Update describes V(t.state): its old and new value, the
  // one-step target R + γV(S′) and δ; count is the number of states whose trace was updated.
  // Clears the traces when the episode ends. Throws std::invalid_argument for a state out of
  // range.
  Update update(const Transition& t);
  // Clears the traces (the episode loop calls this before each episode).
  void begin_episode();

  const Values& v() const { return v_; }
  void set_v(State s, double value) { v_(s) = value; }
  double trace(State s) const { return z_(s); }
  int num_states() const { return static_cast<int>(v_.size()); }
  const mdp::TabularPolicy& policy() const { return policy_; }
  const TdLambdaOptions& options() const { return options_; }

 private:
  TdLambdaOptions options_;
  mdp::TabularPolicy policy_;
  Values v_;
  Values z_;                          // the eligibility trace of every state
  std::vector<State> active_;         // states visited since the traces were cleared
  std::vector<std::uint8_t> listed_;  // 1 when the state is in active_
};

}  // namespace rl::tabular
