// SARSA(λ), tabular (Sutton & Barto §12.7, eqs. 12.5–12.7 with one-hot features):
//
//   δ = R + γ Q(S′,A′) − Q(S,A)                 (0 in place of Q(S′,A′) when S′ is terminal)
//   e ← γλ e;  e(S,A) ← e(S,A) + 1  (accumulating)  or  e(S,A) ← 1  (replacing)
//   Q(s,a) ← Q(s,a) + α δ e(s,a)   for every pair
//
// Each TD error reaches back to every pair of the episode, weighted by (γλ)^k for a pair visited
// k steps ago: λ = 0 is SARSA, λ → 1 approaches Monte Carlo. Traces are cleared when an episode
// ends. On-policy: update(t, A′) receives the action that will be taken next, as for SARSA.
#pragma once

#include "mdp/environment.hpp"
#include "tabular/eligibility_traces.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct SarsaLambdaOptions {
  double lambda = 0.9;  // trace decay in [0, 1]
  TraceKind trace = TraceKind::Accumulating;
  double alpha = 0.1;             // constant step size in (0, 1] (1/N is not defined for traces)
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class SarsaLambda {
 public:
  SarsaLambda(int num_states, int num_actions, SarsaLambdaOptions options = {});
  SarsaLambda(const mdp::Environment& env, SarsaLambdaOptions options = {});
  SarsaLambda(LegalActions legal, SarsaLambdaOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // One TD error, applied to every traced pair. The Update describes the pair (S,A) itself;
  // count is the number of pairs with a trace. next_action is A′ (ignored when t.terminated);
  // std::invalid_argument when it is missing.
  Update update(const Transition& t, Action next_action);
  // Clears the traces (the loop calls this; they are also cleared at the end of each episode).
  void begin_episode() { traces_.clear(); }

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  const EligibilityTraces& traces() const { return traces_; }
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const SarsaLambdaOptions& options() const { return options_; }

 private:
  SarsaLambdaOptions options_;
  LegalActions legal_;
  ActionValues q_;
  EligibilityTraces traces_;
  double epsilon_;
  long long episodes_done_ = 0;
};

}  // namespace rl::tabular
