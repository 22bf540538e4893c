// The student's planning step inside the Tabular Dyna-Q agent (Sutton & Barto §8.2), a learner
// for the toolkit's episode loop like tabular::DynaQ: (d) direct RL by tabular::dyna_q_backup,
// (e) the model update by tabular::DeterministicModel::record, (f) your dyna_q_planning.
// Nothing to edit here.
#pragma once

#include "core/rng.hpp"
#include "exercises/14-dyna-q/dyna_q.hpp"
#include "mdp/environment.hpp"
#include "tabular/dyna_q.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

class StudentDynaQ {
 public:
  StudentDynaQ(const mdp::Environment& env, tabular::DynaQOptions options)
      : options_(options),
        legal_(env),
        q_(tabular::ActionValues::Constant(legal_.num_states(), legal_.num_actions(),
                                           options.initial_q)),
        model_(legal_.num_states(), legal_.num_actions()),
        epsilon_(options.epsilon(0)) {}

  // ε-greedy with respect to Q, ties at random, as tabular::DynaQ::act.
  Action act(State s, Rng& rng) const {
    return tabular::epsilon_greedy_action(
        legal_(s), epsilon_, [&](Action a) { return q_(s, a); }, rng);
  }

  tabular::Update update(const tabular::Transition& t, Rng& rng) {
    // (d) direct RL: Q-learning on the real transition.
    const tabular::Update real =
        tabular::dyna_q_backup(q_, legal_, t.state, t.action, t.reward, t.next, t.terminated,
                               options_.alpha, options_.gamma);
    model_.record(t);  // (e) Model(S,A) ← R, S′
    // (f) planning: yours.
    dyna_q_planning(q_, model_, legal_, options_.planning_steps, options_.alpha, options_.gamma,
                    rng);
    if (t.terminated || t.truncated) epsilon_ = options_.epsilon(++episodes_done_);
    return real;
  }

  const tabular::ActionValues& q() const { return q_; }

 private:
  tabular::DynaQOptions options_;
  tabular::LegalActions legal_;
  tabular::ActionValues q_;
  tabular::DeterministicModel model_;
  double epsilon_;
  long long episodes_done_ = 0;
};

}  // namespace rl::exercises
