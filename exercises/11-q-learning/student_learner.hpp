// The student's q_learning_update as a tabular learner (the episode loop's PlainLearner,
// tabular/episode_loop.hpp), so that run_episode, the learner registry and lesson-control run it
// like the toolkit's rl::tabular::QLearning. It acts ε-greedily with the toolkit's own choice
// (epsilon_greedy_action, ties at random), so only the update is yours. Nothing to edit here.
#pragma once

#include "exercises/11-q-learning/q_learning_update.hpp"
#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

class StudentQLearning {
 public:
  StudentQLearning(const mdp::Environment& env, double alpha, double gamma, double epsilon)
      : legal_(env),
        q_(mdp::ActionValues::Zero(legal_.num_states(), legal_.num_actions())),
        alpha_(alpha),
        gamma_(gamma),
        epsilon_(epsilon) {}

  Action act(State s, Rng& rng) const {
    return tabular::epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // The episode loop calls update(t) first, then act(S′) with the updated values.
  tabular::Update update(const mdp::Transition& t) {
    tabular::Update u;
    u.state = t.state;
    u.action = t.action;
    u.old_value = q_(t.state, t.action);
    u.kind = t.terminated ? tabular::Target::Terminal : tabular::Target::Max;
    if (!t.terminated) {
      u.discount = gamma_;
      u.next = t.next;
      u.bootstrap = tabular::max_value(q_, t.next, legal_);
    }
    u.new_value = q_learning_update(q_, t, legal_(t.next), alpha_, gamma_);
    u.alpha = alpha_;
    u.reward = t.reward;
    u.td_error = (u.new_value - u.old_value) / alpha_;
    u.target = u.old_value + u.td_error;
    u.count = 1;
    return u;
  }
  const mdp::ActionValues& q() const { return q_; }

 private:
  tabular::LegalActions legal_;
  mdp::ActionValues q_;
  double alpha_;
  double gamma_;
  double epsilon_;
};

}  // namespace rl::exercises
