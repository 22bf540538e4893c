// The student's expected_sarsa_update as a tabular learner (the episode loop's PlainLearner,
// tabular/episode_loop.hpp), so that run_episode, the learner registry and lesson-control run it
// like the toolkit's rl::tabular::ExpectedSarsa. It acts ε-greedily with the toolkit's own choice
// (epsilon_greedy_action, ties at random), and starts from Q_0 = initial_q in every entry.
// Nothing to edit here.
#pragma once

#include "exercises/22-find-the-bug/expected_sarsa_update.hpp"
#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

class StudentExpectedSarsa {
 public:
  StudentExpectedSarsa(const mdp::Environment& env, double alpha, double gamma, double epsilon,
                       double initial_q = 0.0)
      : legal_(env),
        q_(mdp::ActionValues::Constant(legal_.num_states(), legal_.num_actions(), initial_q)),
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
    u.new_value = expected_sarsa_update(q_, t, alpha_, gamma_, epsilon_);
    u.alpha = alpha_;
    u.reward = t.reward;
    u.td_error = (u.new_value - u.old_value) / alpha_;
    u.target = u.old_value + u.td_error;
    u.kind = t.terminated ? tabular::Target::Terminal : tabular::Target::Expected;
    if (!t.terminated) {
      u.discount = gamma_;
      u.next = t.next;
      u.bootstrap = gamma_ > 0.0 ? (u.target - u.reward) / gamma_ : 0.0;
    }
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
