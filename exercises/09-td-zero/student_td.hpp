// The student's TD(0) update as a tabular learner (the episode loop's PlainLearner: act and
// update), so that tabular::run_episode drives it on the random walk like tabular::TdZero.
// Nothing to edit here.
#pragma once

#include <vector>

#include "core/rng.hpp"
#include "exercises/09-td-zero/td_zero.hpp"
#include "mdp/policy.hpp"
#include "tabular/prediction_common.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

class StudentTdZero {
 public:
  StudentTdZero(int num_states, double alpha, double gamma, double initial_value)
      : policy_(tabular::single_action_policy(num_states)),
        v_(static_cast<std::size_t>(num_states), initial_value),
        alpha_(alpha),
        gamma_(gamma) {}

  // A Markov reward process such as the random walk: one action, 0, drawn from the policy as
  // tabular::TdZero draws it (so that both use the same random numbers).
  Action act(State s, Rng& rng) const { return policy_.sample(s, rng); }

  tabular::Update update(const tabular::Transition& t) {
    tabular::Update u;
    u.state = t.state;
    u.old_value = v_[static_cast<std::size_t>(t.state)];
    u.td_error = td_zero_update(v_, t.state, t.reward, t.next, t.terminated, alpha_, gamma_);
    u.new_value = v_[static_cast<std::size_t>(t.state)];
    u.target = u.old_value + u.td_error;
    u.alpha = alpha_;
    u.reward = t.reward;
    u.kind = t.terminated ? tabular::Target::Terminal : tabular::Target::StateValue;
    u.count = 1;
    return u;
  }

  const std::vector<double>& table() const { return v_; }
  // V as the toolkit's value vector (terminal entries as they are).
  mdp::Values v() const {
    mdp::Values values(static_cast<int>(v_.size()));
    for (std::size_t s = 0; s < v_.size(); ++s) values(static_cast<int>(s)) = v_[s];
    return values;
  }

 private:
  mdp::TabularPolicy policy_;
  std::vector<double> v_;
  double alpha_;
  double gamma_;
};

}  // namespace rl::exercises
