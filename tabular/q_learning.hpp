// Q-learning, off-policy TD control (Sutton & Barto §6.5, eq. 6.8):
//
//   Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − Q(S,A) ]
//
// The behaviour policy is ε-greedy with respect to Q; the target is greedy, so Q approaches q*
// whatever the exploration (as long as every pair keeps being tried and α decays, eq. 2.7).
#pragma once

#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct QLearningOptions {
  StepSize alpha = 0.5;           // constant in (0, 1], or StepSize::inverse_count()
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class QLearning {
 public:
  QLearning(int num_states, int num_actions, QLearningOptions options = {});
  QLearning(const mdp::Environment& env, QLearningOptions options = {});
  QLearning(LegalActions legal, QLearningOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // One backup of Q(t.state, t.action) by eq. 6.8.
  Update update(const Transition& t);

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  double epsilon() const { return epsilon_; }  // the ε act() uses now
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const QLearningOptions& options() const { return options_; }

 private:
  QLearningOptions options_;
  LegalActions legal_;
  ActionValues q_;
  StepSizes alpha_;
  double epsilon_;
  long long episodes_done_ = 0;
};

// Defined here, not in the .cpp, so that the episode loop inlines it: the transition then stays
// in registers and the unused fields of the Update are never written
// (benchmarks/control_bench.cpp).
inline Update QLearning::update(const Transition& t) {
  Update u;
  u.state = t.state;
  u.action = t.action;
  u.old_value = q_(t.state, t.action);
  u.reward = t.reward;
  if (t.terminated) {
    u.kind = Target::Terminal;  // no future after a terminal state: the target is R
  } else {
    u.kind = Target::Max;
    u.next = t.next;
    u.discount = options_.gamma;
    u.bootstrap = max_value(q_, t.next, legal_);
  }
  u.target = u.reward + u.discount * u.bootstrap;  // R + γ max_a Q(S′,a)
  u.td_error = u.target - u.old_value;
  u.alpha = alpha_.next(t.state, t.action);
  u.new_value = u.old_value + u.alpha * u.td_error;  // eq. 6.8
  q_(t.state, t.action) = u.new_value;
  u.count = 1;
  if (t.terminated || t.truncated) epsilon_ = options_.epsilon(++episodes_done_);
  return u;
}

}  // namespace rl::tabular
