// Double Q-learning (Sutton & Barto §6.7, eq. 6.10):
//
//   with probability 1/2:  Q1(S,A) ← Q1(S,A) + α [ R + γ Q2(S′, argmax_a Q1(S′,a)) − Q1(S,A) ]
//   otherwise:             Q2(S,A) ← Q2(S,A) + α [ R + γ Q1(S′, argmax_a Q2(S′,a)) − Q2(S,A) ]
//
// One table picks the maximizing action, the other values it, so the noise that makes
// max_a Q(S′,a) overestimate (maximization bias, Example 6.7) does not pick and value at once.
// act() is ε-greedy with respect to Q1 + Q2. update() takes the Rng for its coin flip.
#pragma once

#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct DoubleQLearningOptions {
  StepSize alpha = 0.5;           // constant in (0, 1], or StepSize::inverse_count() (per table)
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  double initial_q = 0.0;         // Q1_0 = Q2_0 for every pair
};

class DoubleQLearning {
 public:
  DoubleQLearning(int num_states, int num_actions, DoubleQLearningOptions options = {});
  DoubleQLearning(const mdp::Environment& env, DoubleQLearningOptions options = {});
  DoubleQLearning(LegalActions legal, DoubleQLearningOptions options = {});

  // ε-greedy with respect to Q1 + Q2, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(
        legal_(s), epsilon_, [&](Action a) { return q1_(s, a) + q2_(s, a); }, rng);
  }
  // Flips a fair coin and updates Q1 or Q2 by eq. 6.10 (Update::table says which).
  Update update(const Transition& t, Rng& rng);

  // The estimate to read off: (Q1 + Q2) / 2.
  ActionValues q() const { return 0.5 * (q1_ + q2_); }
  const ActionValues& q1() const { return q1_; }
  const ActionValues& q2() const { return q2_; }
  void set_q(int table, State s, Action a, double value) { (table == 1 ? q1_ : q2_)(s, a) = value; }
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const DoubleQLearningOptions& options() const { return options_; }

 private:
  DoubleQLearningOptions options_;
  LegalActions legal_;
  ActionValues q1_;
  ActionValues q2_;
  StepSizes alpha1_;
  StepSizes alpha2_;
  double epsilon_;
  long long episodes_done_ = 0;
};

// Defined here, not in the .cpp, so that the episode loop inlines it: the transition then stays
// in registers and the unused fields of the Update are never written
// (benchmarks/control_bench.cpp).
inline Update DoubleQLearning::update(const Transition& t, Rng& rng) {
  // The coin: which table learns from this transition.
  const bool first = uniform01(rng) < 0.5;
  ActionValues& learner = first ? q1_ : q2_;       // picks the action and is updated
  const ActionValues& critic = first ? q2_ : q1_;  // values the picked action

  Update u;
  u.table = first ? 1 : 2;
  u.state = t.state;
  u.action = t.action;
  u.old_value = learner(t.state, t.action);
  u.reward = t.reward;
  if (t.terminated) {
    u.kind = Target::Terminal;
  } else {
    u.kind = first ? Target::DoubleQ1 : Target::DoubleQ2;
    u.next = t.next;
    u.discount = options_.gamma;
    // A* = argmax_a Q_learner(S′,a) (ties at random), valued by the other table.
    // (greedy_action_branch_free returns what greedy_action returns, without mispredicted
    // branches.)
    u.next_action = greedy_action_branch_free(
        legal_(t.next), [&](Action a) { return learner(t.next, a); }, rng);
    u.bootstrap = u.next_action == kNoAction ? 0.0 : critic(t.next, u.next_action);
  }
  u.target = u.reward + u.discount * u.bootstrap;
  u.td_error = u.target - u.old_value;
  u.alpha = (first ? alpha1_ : alpha2_).next(t.state, t.action);
  u.new_value = u.old_value + u.alpha * u.td_error;  // eq. 6.10
  learner(t.state, t.action) = u.new_value;
  u.count = 1;
  if (t.terminated || t.truncated) epsilon_ = options_.epsilon(++episodes_done_);
  return u;
}

}  // namespace rl::tabular
