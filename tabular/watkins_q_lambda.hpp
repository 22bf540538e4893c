// Watkins' Q(λ), tabular (Sutton & Barto §12.10; Watkins 1989):
//
//   if A was exploratory (not greedy in S):  e ← 0      otherwise  e ← γλ e
//   δ = R + γ max_a Q(S′,a) − Q(S,A)             (0 in place of the max when S′ is terminal)
//   e(S,A) ← e(S,A) + 1  (accumulating)  or  e(S,A) ← 1  (replacing)
//   Q(s,a) ← Q(s,a) + α δ e(s,a)   for every pair
//
// The target policy is greedy, so the λ-return may only follow the episode while the agent acts
// greedily: the first exploratory action cuts the traces. The cut is decided when the action
// is updated, against the values it was chosen with (the loop chooses A′ after the previous
// update, as for Q-learning); ties with the maximum count as greedy. λ = 0 is Q-learning exactly.
#pragma once

#include "mdp/environment.hpp"
#include "tabular/eligibility_traces.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct WatkinsQLambdaOptions {
  double lambda = 0.9;  // trace decay in [0, 1]
  TraceKind trace = TraceKind::Accumulating;
  double alpha = 0.1;             // constant step size in (0, 1] (1/N is not defined for traces)
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class WatkinsQLambda {
 public:
  WatkinsQLambda(int num_states, int num_actions, WatkinsQLambdaOptions options = {});
  WatkinsQLambda(const mdp::Environment& env, WatkinsQLambdaOptions options = {});
  WatkinsQLambda(LegalActions legal, WatkinsQLambdaOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // One TD error, applied to every traced pair. The Update describes the pair (S,A) itself;
  // count is the number of pairs with a trace.
  Update update(const Transition& t);
  // Clears the traces (the loop calls this; they are also cleared at the end of each episode).
  void begin_episode() { traces_.clear(); }

  // How many times the traces were cut by an exploratory action.
  long long cuts() const { return cuts_; }
  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  const EligibilityTraces& traces() const { return traces_; }
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const WatkinsQLambdaOptions& options() const { return options_; }

 private:
  WatkinsQLambdaOptions options_;
  LegalActions legal_;
  ActionValues q_;
  EligibilityTraces traces_;
  double epsilon_;
  long long episodes_done_ = 0;
  long long cuts_ = 0;
};

}  // namespace rl::tabular
