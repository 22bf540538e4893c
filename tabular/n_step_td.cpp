// n-step TD prediction (Sutton & Barto §7.1, eq. 7.2).
#include "tabular/n_step_td.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace rl::tabular {

NStepTd::NStepTd(mdp::TabularPolicy policy, NStepTdOptions options)
    : options_(options),
      policy_(std::move(policy)),
      v_(Values::Constant(policy_.num_states(), options.initial_value)),
      alpha_(options.alpha, policy_.num_states(), 1) {
  require_policy("NStepTd", policy_);
  if (options_.n < 1 || options_.n > kMaxN) {
    throw InvalidOption(fmt::format("NStepTdOptions.n = {} is out of range: allowed 1 <= n <= {}",
                                    options_.n, kMaxN));
  }
  validate_prediction_options("NStepTdOptions", options_.alpha, options_.gamma,
                              options_.initial_value);
  states_.assign(static_cast<std::size_t>(options_.n) + 1, -1);
  rewards_.assign(static_cast<std::size_t>(options_.n) + 1, 0.0);
  returns_.assign(static_cast<std::size_t>(options_.n) + 1, 0.0);
  discounts_.assign(static_cast<std::size_t>(options_.n) + 1, 0.0);
  last_updates_.reserve(static_cast<std::size_t>(options_.n));
}

NStepTd::NStepTd(int num_states, NStepTdOptions options)
    : NStepTd(single_action_policy(num_states), options) {}

// One backup of V(S_τ). `rewards` is R_{τ+1} + γ R_{τ+2} + … + γ^{end−τ−1} R_end, always summed
// from the back, R_{τ+1} + γ (R_{τ+2} + γ (…)): the operations of G_t = R_{t+1} + γ G_{t+1} in
// Monte Carlo, so that n ≥ T gives MC's numbers exactly.
Update NStepTd::update_state(int tau, double rewards, double discount, int end, bool bootstrap) {
  const State s = states_[slot(tau)];
  Update u;
  u.state = s;
  u.old_value = v_(s);
  u.reward = rewards;
  if (bootstrap) {  // + γ^(end−τ) V(S_end)
    u.kind = Target::StateValue;
    u.next = states_[slot(end)];
    u.discount = discount;
    u.bootstrap = v_(u.next);
  } else {  // the episode ended at `end`: the complete return G_τ
    u.kind = end - tau == 1 ? Target::Terminal : Target::Return;
  }
  // V(S_τ) ← V(S_τ) + α [ G_{τ:τ+n} − V(S_τ) ]   (eqs. 7.1, 7.2)
  u.target = u.reward + u.discount * u.bootstrap;
  u.td_error = u.target - u.old_value;
  u.alpha = alpha_.next(s, 0);
  u.new_value = u.old_value + u.alpha * u.td_error;
  v_(s) = u.new_value;
  u.count = 1;
  return u;
}

Update NStepTd::update(const Transition& t) {
  require_state("NStepTd::update", "state", t.state, num_states());
  if (!t.terminated) require_state("NStepTd::update", "next", t.next, num_states());
  const int time = time_;  // t
  if (time == 0) {
    states_[slot(0)] = t.state;
  } else if (states_[slot(time)] != t.state) {
    throw std::logic_error(fmt::format(
        "NStepTd::update: the transition from state {} does not continue the episode, which is "
        "in state {} (call begin_episode() to start a new one)",
        t.state, states_[slot(time)]));
  }
  // Store R_{t+1} and S_{t+1}.
  const int end = time + 1;
  rewards_[slot(end)] = t.reward;
  states_[slot(end)] = t.next;
  const bool bootstrap = !t.terminated;  // from V(S_{t+1}), unless it is terminal
  last_updates_.clear();

  if (!t.terminated && !t.truncated) {
    // τ = t + 1 − n: its n rewards are known now.
    const int tau = end - options_.n;
    if (tau >= 0) {
      double rewards = 0.0;
      double discount = 1.0;
      for (int i = end; i > tau; --i) {
        rewards = rewards_[slot(i)] + options_.gamma * rewards;
        discount *= options_.gamma;
      }
      last_updates_.push_back(update_state(tau, rewards, discount, end, bootstrap));
    }
  } else {
    // The episode ends at t + 1: every τ not yet updated, τ = max(0, t + 1 − n), ..., t, in that
    // order. Their reward sums are suffixes of one another, so one pass from the back gives all.
    const int first_tau = std::max(0, end - options_.n);
    double rewards = 0.0;
    double discount = 1.0;
    for (int tau = time; tau >= first_tau; --tau) {
      rewards = rewards_[slot(tau + 1)] + options_.gamma * rewards;
      discount *= options_.gamma;
      returns_[slot(tau)] = rewards;
      discounts_[slot(tau)] = discount;
    }
    for (int tau = first_tau; tau <= time; ++tau) {
      last_updates_.push_back(
          update_state(tau, returns_[slot(tau)], discounts_[slot(tau)], end, bootstrap));
    }
  }
  time_ = (t.terminated || t.truncated) ? 0 : end;

  if (last_updates_.empty()) return Update{};  // count = 0: nothing to update yet
  Update first = last_updates_.front();
  first.count = static_cast<int>(last_updates_.size());
  return first;
}

}  // namespace rl::tabular
