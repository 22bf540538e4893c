// Expected SARSA (Sutton & Barto §6.6, eq. 6.9):
//
//   Q(S,A) ← Q(S,A) + α [ R + γ Σ_a π(a|S′) Q(S′,a) − Q(S,A) ]
//
// π is the ε-greedy policy with respect to Q that act() follows, so the sum is
// ε · mean_a Q(S′,a) + (1 − ε) · max_a Q(S′,a). Averaging over A′ instead of sampling it removes
// the variance SARSA has from its choice of A′; α = 1 is then safe on deterministic problems.
#pragma once

#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct ExpectedSarsaOptions {
  StepSize alpha = 0.5;           // constant in (0, 1], or StepSize::inverse_count()
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // ε of the behaviour and target policy, per completed episode
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class ExpectedSarsa {
 public:
  ExpectedSarsa(int num_states, int num_actions, ExpectedSarsaOptions options = {});
  ExpectedSarsa(const mdp::Environment& env, ExpectedSarsaOptions options = {});
  ExpectedSarsa(LegalActions legal, ExpectedSarsaOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // One backup of Q(t.state, t.action) by eq. 6.9, with the current ε.
  Update update(const Transition& t);
  // After the last transition of an episode (terminated or truncated): ε moves on to the
  // schedule's value for the next episode.
  void end_episode() { epsilon_ = options_.epsilon(++episodes_done_); }

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const ExpectedSarsaOptions& options() const { return options_; }

 private:
  ExpectedSarsaOptions options_;
  LegalActions legal_;
  ActionValues q_;
  StepSizes alpha_;
  double epsilon_;
  long long episodes_done_ = 0;
};

// Defined here, not in the .cpp, so that the episode loop inlines it: the transition then stays
// in registers and the unused fields of the Update are never written
// (benchmarks/control_bench.cpp).
inline Update ExpectedSarsa::update(const Transition& t) {
  // Σ_a π(a|S′) Q(S′,a): the expected value of the next action under the ε-greedy π, which is
  // ε · mean_a Q(S′,a) + (1 − ε) · max_a Q(S′,a)   (eq. 6.9)
  const Bootstrap next = {
      Target::Expected,
      t.terminated ? 0.0 : epsilon_greedy_expectation(q_, t.next, legal_, epsilon_)};
  return td_backup(q_, alpha_, t, options_.gamma, next);
}

}  // namespace rl::tabular
