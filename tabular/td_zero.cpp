// TD(0) prediction (Sutton & Barto §6.1, eq. 6.2).
#include "tabular/td_zero.hpp"

#include <utility>

namespace rl::tabular {

TdZero::TdZero(mdp::TabularPolicy policy, TdZeroOptions options)
    : options_(options),
      policy_(std::move(policy)),
      v_(Values::Constant(policy_.num_states(), options.initial_value)),
      alpha_(options.alpha, policy_.num_states(), 1) {
  require_policy("TdZero", policy_);
  validate_prediction_options("TdZeroOptions", options_.alpha, options_.gamma,
                              options_.initial_value);
}

TdZero::TdZero(int num_states, TdZeroOptions options)
    : TdZero(single_action_policy(num_states), options) {}

Update TdZero::update(const Transition& t) {
  require_state("TdZero::update", "state", t.state, num_states());
  if (!t.terminated) require_state("TdZero::update", "next", t.next, num_states());

  Update u;
  u.state = t.state;
  u.reward = t.reward;
  if (t.terminated) {  // V(terminal) = 0: the target is the reward alone
    u.kind = Target::Terminal;
  } else {
    u.kind = Target::StateValue;
    u.next = t.next;
    u.discount = options_.gamma;
    u.bootstrap = v_(t.next);
  }
  // V(S) ← V(S) + α [ R + γ V(S′) − V(S) ]   (eq. 6.2)
  u.old_value = v_(t.state);
  u.target = u.reward + u.discount * u.bootstrap;
  u.td_error = u.target - u.old_value;
  u.alpha = alpha_.next(t.state, 0);
  u.new_value = u.old_value + u.alpha * u.td_error;
  v_(t.state) = u.new_value;
  u.count = 1;
  return u;
}

}  // namespace rl::tabular
