// The student's sarsa_update as a tabular learner (the episode loop's OnPolicyLearner,
// tabular/episode_loop.hpp), so that run_episode, the learner registry and lesson-control run it
// like the toolkit's rl::tabular::Sarsa. It acts ε-greedily with the toolkit's own choice
// (epsilon_greedy_action, ties at random), so only the update is yours. Nothing to edit here.
#pragma once

#include "exercises/10-sarsa/sarsa_update.hpp"
#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

class StudentSarsa {
 public:
  StudentSarsa(const mdp::Environment& env, double alpha, double gamma, double epsilon)
      : legal_(env),
        q_(mdp::ActionValues::Zero(legal_.num_states(), legal_.num_actions())),
        alpha_(alpha),
        gamma_(gamma),
        epsilon_(epsilon) {}

  Action act(State s, Rng& rng) const {
    return tabular::epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  // The episode loop calls act(S′) first, then update(t, A′).
  tabular::Update update(const mdp::Transition& t, Action next_action) {
    tabular::Update u;
    u.state = t.state;
    u.action = t.action;
    u.old_value = q_(t.state, t.action);
    if (!t.terminated) {
      u.discount = gamma_;
      u.next = t.next;
      u.next_action = next_action;
      u.bootstrap = q_(t.next, next_action);
    }
    u.new_value = sarsa_update(q_, t, next_action, alpha_, gamma_);
    u.alpha = alpha_;
    u.reward = t.reward;
    u.td_error = (u.new_value - u.old_value) / alpha_;
    u.target = u.old_value + u.td_error;
    u.kind = t.terminated ? tabular::Target::Terminal : tabular::Target::Sarsa;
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
