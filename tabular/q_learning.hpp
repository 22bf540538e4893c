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
  // After the last transition of an episode (terminated or truncated): ε moves on to the
  // schedule's value for the next episode.
  void end_episode() { epsilon_ = options_.epsilon(++episodes_done_); }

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
  // max_a Q(S′,a): the value of the greedy action in S′   (eq. 6.8)
  const Bootstrap next = {Target::Max, t.terminated ? 0.0 : max_value(q_, t.next, legal_)};
  return td_backup(q_, alpha_, t, options_.gamma, next);
}

}  // namespace rl::tabular
