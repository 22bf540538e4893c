// The student's double_q_update as a tabular learner (the episode loop's RandomizedLearner,
// tabular/episode_loop.hpp), so that run_episode, the learner registry and lesson-control run it
// like the toolkit's rl::tabular::DoubleQLearning. It acts ε-greedily on Q1 + Q2 with the
// toolkit's own choice (epsilon_greedy_action, ties at random), so only the update is yours.
// Nothing to edit here.
#pragma once

#include "exercises/12-double-q/double_q_update.hpp"
#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

class StudentDoubleQ {
 public:
  StudentDoubleQ(const mdp::Environment& env, double alpha, double gamma, double epsilon)
      : legal_(env),
        q1_(mdp::ActionValues::Zero(legal_.num_states(), legal_.num_actions())),
        q2_(q1_),
        alpha_(alpha),
        gamma_(gamma),
        epsilon_(epsilon) {}

  Action act(State s, Rng& rng) const {
    return tabular::epsilon_greedy_action(
        legal_(s), epsilon_, [&](Action a) { return q1_(s, a) + q2_(s, a); }, rng);
  }
  // The episode loop calls update(t, rng) first, then act(S′) with the updated values.
  tabular::Update update(const mdp::Transition& t, Rng& rng) {
    const double old1 = q1_(t.state, t.action);
    const double old2 = q2_(t.state, t.action);
    tabular::Update u;
    u.table = double_q_update(q1_, q2_, t, legal_(t.next), alpha_, gamma_, rng);
    u.state = t.state;
    u.action = t.action;
    u.old_value = u.table == 1 ? old1 : old2;
    u.new_value = u.table == 1 ? q1_(t.state, t.action) : q2_(t.state, t.action);
    u.alpha = alpha_;
    u.reward = t.reward;
    u.td_error = (u.new_value - u.old_value) / alpha_;
    u.target = u.old_value + u.td_error;
    u.kind = t.terminated   ? tabular::Target::Terminal
             : u.table == 1 ? tabular::Target::DoubleQ1
                            : tabular::Target::DoubleQ2;
    if (!t.terminated) {
      u.discount = gamma_;
      u.next = t.next;
      u.bootstrap = gamma_ > 0.0 ? (u.target - u.reward) / gamma_ : 0.0;
    }
    u.count = 1;
    return u;
  }
  // The estimate to read off: (Q1 + Q2) / 2.
  mdp::ActionValues q() const { return 0.5 * (q1_ + q2_); }
  const mdp::ActionValues& q1() const { return q1_; }
  const mdp::ActionValues& q2() const { return q2_; }

 private:
  tabular::LegalActions legal_;
  mdp::ActionValues q1_;
  mdp::ActionValues q2_;
  double alpha_;
  double gamma_;
  double epsilon_;
};

}  // namespace rl::exercises
