// Dyna-Q+ (Sutton & Barto §8.3): Dyna-Q (tabular/dyna_q.hpp) with an exploration bonus for pairs
// not tried for a long time, so the agent goes and checks whether the world has changed.
// Planning uses the reward
//
//   R + κ √τ        τ = time steps since (S,A) was last tried in a real interaction
//
// and, as the book's footnote says, step (f) may also pick actions never tried from an observed
// state, whose model is "back to the same state with reward 0":
//
//   (f) n times:  S ← a random previously observed state
//                 A ← a random legal action in S                 (tried or not)
//                 R, S′ ← Model(S,A), or 0, S if A was never tried in S
//                 Q(S,A) ← Q(S,A) + α [ R + κ√τ(S,A) + γ max_a Q(S′,a) − Q(S,A) ]
//
// Steps (d) and (e) and act() are those of Dyna-Q: the bonus is only in planning. Time counts
// real steps from the agent's birth, so a pair never tried has τ = all the steps so far.
#pragma once

#include <utility>
#include <vector>

#include "tabular/dyna_q.hpp"

namespace rl::tabular {

struct DynaQPlusOptions {
  double alpha = 0.1;             // step size in (0, 1] (real and planning updates)
  double gamma = 0.95;            // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  int planning_steps = 5;         // n ≥ 0: planning updates per real step
  double kappa = 1e-3;            // κ ≥ 0: weight of the bonus κ√τ (0: no bonus)
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class DynaQPlus {
 public:
  using PlanningObserver = DynaQ::PlanningObserver;

  DynaQPlus(int num_states, int num_actions, DynaQPlusOptions options = {});
  DynaQPlus(const mdp::Environment& env, DynaQPlusOptions options = {});
  DynaQPlus(LegalActions legal, DynaQPlusOptions options = {});

  // ε-greedy with respect to Q, ties broken at random (no bonus in the behaviour).
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(
        legal_(s), epsilon_, [&](Action a) { return q_(s, a); }, rng);
  }
  // Steps (d), (e) and (f) for one real transition; returns the Update of (d).
  Update update(const Transition& t, Rng& rng);
  // One planning update with the bonus; its Update::reward is R + κ√τ. Count 0 while the model
  // is empty.
  Update plan(Rng& rng);

  // τ(s,a): real steps since (s,a) was last tried (all the steps so far if never), and κ√τ.
  long long tau(State s, Action a) const;
  double bonus(State s, Action a) const;

  // Receives every planning update plan() makes (also those inside update()); empty: none.
  void set_planning_observer(PlanningObserver observer) { observer_ = std::move(observer); }

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  const DeterministicModel& model() const { return model_; }
  long long real_steps() const { return real_steps_; }
  long long updates() const { return updates_; }  // Q backups so far, real + planning
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const DynaQPlusOptions& options() const { return options_; }

 private:
  DynaQPlusOptions options_;
  LegalActions legal_;
  ActionValues q_;
  DeterministicModel model_;
  std::vector<long long> last_tried_;  // S × A: the real step (1, 2, ...) of the last try; 0: never
  PlanningObserver observer_;
  double epsilon_;
  long long episodes_done_ = 0;
  long long real_steps_ = 0;
  long long updates_ = 0;
};

}  // namespace rl::tabular
