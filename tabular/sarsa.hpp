// SARSA, on-policy TD control (Sutton & Barto §6.4, eq. 6.7):
//
//   Q(S,A) ← Q(S,A) + α [ R + γ Q(S′,A′) − Q(S,A) ]
//
// A′ is the action the agent will actually take in S′ (chosen ε-greedily before the update), so
// Q approaches q of the ε-greedy policy itself; with ε → 0 (GLIE) and a decaying α, q*.
// The episode loop (tabular/episode_loop.hpp) calls act(S′) first and passes A′ to update.
#pragma once

#include <stdexcept>

#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct SarsaOptions {
  StepSize alpha = 0.5;           // constant in (0, 1], or StepSize::inverse_count()
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class Sarsa {
 public:
  Sarsa(int num_states, int num_actions, SarsaOptions options = {});
  Sarsa(const mdp::Environment& env, SarsaOptions options = {});
  Sarsa(LegalActions legal, SarsaOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // One backup of Q(t.state, t.action) by eq. 6.7. next_action is A′, the action that will be
  // taken in t.next (ignored, and may be kNoAction, when t.terminated). Throws
  // std::invalid_argument when it is missing on a non-terminal transition.
  Update update(const Transition& t, Action next_action);
  // After the last transition of an episode (terminated or truncated): ε moves on to the
  // schedule's value for the next episode.
  void end_episode() { epsilon_ = options_.epsilon(++episodes_done_); }

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const SarsaOptions& options() const { return options_; }

 private:
  SarsaOptions options_;
  LegalActions legal_;
  ActionValues q_;
  StepSizes alpha_;
  double epsilon_;
  long long episodes_done_ = 0;
};

// Defined here, not in the .cpp, so that the episode loop inlines it: the transition then stays
// in registers and the unused fields of the Update are never written
// (benchmarks/control_bench.cpp).
inline Update Sarsa::update(const Transition& t, Action next_action) {
  if (!t.terminated && next_action < 0) {
    throw std::invalid_argument("Sarsa::update: a non-terminal transition needs the next action");
  }
  // Q(S′,A′): the value of the action that will be taken in S′   (eq. 6.7)
  const Bootstrap next = {Target::Sarsa, t.terminated ? 0.0 : q_(t.next, next_action), next_action};
  return td_backup(q_, alpha_, t, options_.gamma, next);
}

}  // namespace rl::tabular
