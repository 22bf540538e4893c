// TD(λ) prediction (Sutton & Barto §12.2, eqs. 12.5–12.7).
#include "tabular/td_lambda.hpp"

#include <utility>

#include <fmt/format.h>

namespace rl::tabular {

TdLambda::TdLambda(mdp::TabularPolicy policy, TdLambdaOptions options)
    : options_(options),
      policy_(std::move(policy)),
      v_(Values::Constant(policy_.num_states(), options.initial_value)),
      z_(Values::Zero(policy_.num_states())),
      listed_(static_cast<std::size_t>(policy_.num_states()), 0) {
  require_policy("TdLambda", policy_);
  require_range("TdLambdaOptions.lambda", options_.lambda, 0.0, 1.0);
  require_range_open_low("TdLambdaOptions.alpha", options_.alpha, 0.0, 1.0);
  require_range("TdLambdaOptions.gamma", options_.gamma, 0.0, 1.0);
  require_finite("TdLambdaOptions.initial_value", options_.initial_value);
  active_.reserve(static_cast<std::size_t>(policy_.num_states()));
}

TdLambda::TdLambda(int num_states, TdLambdaOptions options)
    : TdLambda(single_action_policy(num_states), options) {}

void TdLambda::begin_episode() {
  for (const State s : active_) {
    z_(s) = 0.0;
    listed_[static_cast<std::size_t>(s)] = 0;
  }
  active_.clear();
}

Update TdLambda::update(const Transition& t) {
  require_state("TdLambda::update", "state", t.state, num_states());
  if (!t.terminated) require_state("TdLambda::update", "next", t.next, num_states());
  const State s = t.state;

  // z ← γλ z, then the visit of S_t   (eq. 12.5, or a replacing trace)
  const double decay = options_.gamma * options_.lambda;
  for (const State i : active_) z_(i) *= decay;
  if (listed_[static_cast<std::size_t>(s)] == 0) {
    listed_[static_cast<std::size_t>(s)] = 1;
    active_.push_back(s);
  }
  z_(s) = options_.traces == TraceKind::Accumulating ? z_(s) + 1.0 : 1.0;

  // δ = R + γ V(S′) − V(S)   (eq. 12.6; V(terminal) = 0)
  Update u;
  u.state = s;
  u.reward = t.reward;
  if (t.terminated) {
    u.kind = Target::Terminal;
  } else {
    u.kind = Target::StateValue;
    u.next = t.next;
    u.discount = options_.gamma;
    u.bootstrap = v_(t.next);
  }
  u.old_value = v_(s);
  u.target = u.reward + u.discount * u.bootstrap;
  u.td_error = u.target - u.old_value;
  u.alpha = options_.alpha;

  // V ← V + α δ z   (eq. 12.7)
  const double step = u.alpha * u.td_error;
  for (const State i : active_) v_(i) += step * z_(i);
  u.new_value = v_(s);
  u.count = static_cast<int>(active_.size());

  if (t.terminated || t.truncated) begin_episode();
  return u;
}

}  // namespace rl::tabular
