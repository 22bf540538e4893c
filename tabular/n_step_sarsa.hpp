// n-step SARSA (Sutton & Barto §7.2, eqs. 7.4 and 7.5):
//
//   G_{τ:τ+n} = R_{τ+1} + γ R_{τ+2} + … + γ^{n−1} R_{τ+n} + γ^n Q(S_{τ+n}, A_{τ+n})     (7.4)
//   Q(S_τ,A_τ) ← Q(S_τ,A_τ) + α [ G_{τ:τ+n} − Q(S_τ,A_τ) ]                             (7.5)
//
// The pair visited at time τ is updated n steps later, at time t = τ + n − 1, once R_{τ+n},
// S_{τ+n} and A_{τ+n} are known. When the episode terminates at T, the returns of the last n − 1
// pairs are cut at T (no bootstrap) and all of them are updated at once; when it is truncated,
// they bootstrap from the last state and action instead. n = 1 is SARSA (eq. 6.7).
//
// Like SARSA it is on-policy: update(t, A′) receives the action that will be taken next. The last
// n + 1 states, actions and rewards sit in a ring buffer allocated once.
#pragma once

#include <span>
#include <vector>

#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct NStepSarsaOptions {
  int n = 4;                      // steps before bootstrapping, ≥ 1
  StepSize alpha = 0.5;           // constant in (0, 1], or StepSize::inverse_count()
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class NStepSarsa {
 public:
  NStepSarsa(int num_states, int num_actions, NStepSarsaOptions options = {});
  NStepSarsa(const mdp::Environment& env, NStepSarsaOptions options = {});
  NStepSarsa(LegalActions legal, NStepSarsaOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // Records the transition of time t and performs the updates that became possible: none in the
  // first n − 1 steps, then the one of τ = t − n + 1, and at the end of the episode those of every
  // remaining τ. Returns the first update of this call (count = how many were made); all of them
  // are in last_updates(). next_action is A_{t+1} (ignored when t.terminated). Throws
  // std::logic_error when t does not continue the episode (its state and action differ from the
  // previous S′ and A′), std::invalid_argument when next_action is missing.
  Update update(const Transition& t, Action next_action);
  // Drops a partly seen episode (the loop calls this; needed only after an aborted episode).
  void begin_episode() { time_ = 0; }

  std::span<const Update> last_updates() const { return last_updates_; }
  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const NStepSarsaOptions& options() const { return options_; }

 private:
  std::size_t slot(int time) const { return static_cast<std::size_t>(time % (options_.n + 1)); }
  // Updates Q(S_τ, A_τ) towards the return from τ to `end`, bootstrapping at `end` if asked.
  Update update_pair(int tau, int end, bool bootstrap);

  NStepSarsaOptions options_;
  LegalActions legal_;
  ActionValues q_;
  StepSizes alpha_;
  double epsilon_;
  long long episodes_done_ = 0;
  // The ring buffer: S_k, A_k and R_k at slot(k), for the last n + 1 times k.
  std::vector<State> states_;
  std::vector<Action> actions_;
  std::vector<double> rewards_;
  int time_ = 0;  // t: the number of transitions seen in this episode
  std::vector<Update> last_updates_;
};

}  // namespace rl::tabular
