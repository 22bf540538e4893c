// Dyna-Q (Sutton & Barto §8.2, the box "Tabular Dyna-Q"): learning, model learning and planning
// interleaved. Each real step S, A → R, S′ does
//
//   (d) Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − Q(S,A) ]      direct RL: Q-learning (eq. 6.8)
//   (e) Model(S,A) ← R, S′                                          (a deterministic environment)
//   (f) n times:  S ← a random previously observed state
//                 A ← a random action previously taken in S
//                 R, S′ ← Model(S,A)
//                 Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − Q(S,A) ]     planning, same rule
//
// With n = 0 this is one-step tabular Q-learning. act() is ε-greedy with respect to Q, ties at
// random. update(t, rng) does (d)–(f) and returns the Update of the real step (d); each planning
// update goes to the planning observer, if one is set (for --trace).
//
//   DynaQ agent(env, {.alpha = 0.1, .gamma = 0.95, .epsilon = 0.1, .planning_steps = 50});
//   run_episodes(env, agent, rng, 50);     // tabular/episode_loop.hpp
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

// ---------------------------------------------------------------------------------------------
// The model of a deterministic environment (§8.1): for every pair tried so far, the last reward
// and next state seen. Flat S × A arrays, plus the lists that step (f) samples from: the states
// observed so far, and the actions taken in each. Nothing is allocated after construction.
class DeterministicModel {
 public:
  DeterministicModel(int num_states, int num_actions);

  // What the model predicts for (s, a): R, S′, and whether S′ is terminal.
  struct Prediction {
    double reward = 0.0;
    State next = -1;
    bool terminal = false;
  };

  // Model(S,A) ← R, S′. A later observation of the same pair replaces the earlier one (the world
  // may change: the blocking and shortcut mazes of §8.3).
  void record(const Transition& t);

  bool tried(State s, Action a) const { return tried_[index(s, a)] != 0; }
  // The prediction for a tried pair (for an untried one: reward 0, next −1).
  Prediction predict(State s, Action a) const { return model_[index(s, a)]; }

  // Step (f): a uniformly random previously observed state, then a uniformly random action
  // previously taken in it. The model must not be empty.
  State random_observed_state(Rng& rng) const;
  Action random_tried_action(State s, Rng& rng) const;

  std::span<const State> observed_states() const { return observed_states_; }
  std::span<const Action> tried_actions(State s) const {
    return {tried_actions_.data() + index(s, 0),
            static_cast<std::size_t>(num_tried_[static_cast<std::size_t>(s)])};
  }
  int num_tried_pairs() const { return num_tried_pairs_; }
  bool empty() const { return observed_states_.empty(); }
  int num_states() const { return num_states_; }
  int num_actions() const { return num_actions_; }
  // The flat index s·A + a used by every S × A array here.
  std::size_t index(State s, Action a) const {
    return static_cast<std::size_t>(s) * static_cast<std::size_t>(num_actions_) +
           static_cast<std::size_t>(a);
  }

 private:
  int num_states_;
  int num_actions_;
  std::vector<Prediction> model_;       // S × A
  std::vector<std::uint8_t> tried_;     // S × A: 1 once (s, a) was observed
  std::vector<Action> tried_actions_;   // S × A: row s lists the actions tried in s, in order
  std::vector<int> num_tried_;          // S: how many of row s are used
  std::vector<State> observed_states_;  // in the order first seen (capacity S)
  int num_tried_pairs_ = 0;
};

// One Q-learning backup of Q(s,a) towards R + γ max_a′ Q(S′,a′) (eq. 6.8), or towards R alone
// when S′ is terminal. The rule that Dyna-Q, Dyna-Q+ and prioritized sweeping use for real and
// simulated experience alike; returns what it did.
Update dyna_q_backup(ActionValues& q, const LegalActions& legal, State s, Action a, double reward,
                     State next, bool terminal, double alpha, double gamma);

// Checks options shared by the Dyna family; `prefix` names the options struct.
void validate_dyna_options(std::string_view prefix, double alpha, double gamma,
                           const EpsilonSchedule& epsilon, int planning_steps, double initial_q);

// ---------------------------------------------------------------------------------------------

struct DynaQOptions {
  double alpha = 0.1;             // step size in (0, 1] (real and planning updates)
  double gamma = 0.95;            // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  int planning_steps = 5;         // n ≥ 0: planning updates per real step
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class DynaQ {
 public:
  using PlanningObserver = std::function<void(const Update&)>;

  DynaQ(int num_states, int num_actions, DynaQOptions options = {});
  DynaQ(const mdp::Environment& env, DynaQOptions options = {});
  DynaQ(LegalActions legal, DynaQOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(
        legal_(s), epsilon_, [&](Action a) { return q_(s, a); }, rng);
  }
  // Steps (d), (e) and (f) for one real transition; returns the Update of (d).
  Update update(const Transition& t, Rng& rng);
  // One planning update, step (f). Does nothing (count 0) while the model is empty.
  Update plan(Rng& rng);

  // Receives every planning update plan() makes (also those inside update()); empty: none.
  void set_planning_observer(PlanningObserver observer) { observer_ = std::move(observer); }

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  const DeterministicModel& model() const { return model_; }
  long long real_steps() const { return real_steps_; }  // update() calls so far
  long long updates() const { return updates_; }        // Q backups so far, real + planning
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const DynaQOptions& options() const { return options_; }

 private:
  DynaQOptions options_;
  LegalActions legal_;
  ActionValues q_;
  DeterministicModel model_;
  PlanningObserver observer_;
  double epsilon_;
  long long episodes_done_ = 0;
  long long real_steps_ = 0;
  long long updates_ = 0;
};

}  // namespace rl::tabular
