// Monte Carlo prediction (Sutton & Barto §5.1, eq. 6.1).
#include "tabular/mc_prediction.hpp"

#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace rl::tabular {

McPrediction::McPrediction(mdp::TabularPolicy policy, McPredictionOptions options)
    : options_(options),
      policy_(std::move(policy)),
      v_(Values::Constant(policy_.num_states(), options.initial_value)),
      alpha_(options.alpha, policy_.num_states(), 1),
      first_visit_(static_cast<std::size_t>(policy_.num_states()), -1) {
  require_policy("McPrediction", policy_);
  validate_prediction_options("McPredictionOptions", options_.alpha, options_.gamma,
                              options_.initial_value);
}

McPrediction::McPrediction(int num_states, McPredictionOptions options)
    : McPrediction(single_action_policy(num_states), options) {}

void McPrediction::begin_episode() {
  states_.clear();
  rewards_.clear();
}

Update McPrediction::update(const Transition& t) {
  require_state("McPrediction::update", "state", t.state, num_states());
  if (!t.terminated) require_state("McPrediction::update", "next", t.next, num_states());
  if (!states_.empty() && next_state_ != t.state) {
    throw std::logic_error(fmt::format(
        "McPrediction::update: the transition from state {} does not continue the episode, "
        "which is in state {} (call begin_episode() to start a new one)",
        t.state, next_state_));
  }
  updates_.clear();
  states_.push_back(t.state);
  rewards_.push_back(t.reward);
  next_state_ = t.next;
  if (t.terminated) {
    learn_from_buffer();
    ++episodes_learned_;
    begin_episode();
  } else if (t.truncated) {  // no complete return: nothing to learn from
    ++episodes_dropped_;
    begin_episode();
  }
  Update first = updates_.empty() ? Update{} : updates_.front();
  first.count = static_cast<int>(updates_.size());
  return first;
}

std::span<const Update> McPrediction::update_episode(const mdp::Episode& episode) {
  if (episode.states.size() != episode.rewards.size()) {
    throw std::invalid_argument(fmt::format(
        "McPrediction::update_episode: the episode has {} states S_0..S_(T-1) but {} rewards",
        episode.states.size(), episode.rewards.size()));
  }
  for (const State s : episode.states) {
    require_state("McPrediction::update_episode", "state", s, num_states());
  }
  begin_episode();
  updates_.clear();
  if (!episode.terminated) {
    ++episodes_dropped_;
    return updates_;
  }
  states_.assign(episode.states.begin(), episode.states.end());
  rewards_.assign(episode.rewards.begin(), episode.rewards.end());
  learn_from_buffer();
  ++episodes_learned_;
  begin_episode();
  return updates_;
}

void McPrediction::learn_from_buffer() {
  const int T = static_cast<int>(states_.size());
  // G_t = R_{t+1} + γ G_{t+1}, backwards from G_T = 0   (eq. 3.9)
  returns_.resize(states_.size());
  double g = 0.0;
  for (int t = T - 1; t >= 0; --t) {
    g = rewards_[static_cast<std::size_t>(t)] + options_.gamma * g;
    returns_[static_cast<std::size_t>(t)] = g;
  }
  // First visits: the first t at which each state occurs.
  for (int t = T - 1; t >= 0; --t) first_visit_[static_cast<std::size_t>(states_[t])] = t;

  updates_.clear();
  for (int t = 0; t < T; ++t) {
    const State s = states_[static_cast<std::size_t>(t)];
    if (options_.visits == Visits::First && first_visit_[static_cast<std::size_t>(s)] != t) {
      continue;
    }
    // V(S_t) ← V(S_t) + α [ G_t − V(S_t) ]   (eq. 6.1; α = 1/N(S_t) gives the sample average)
    Update u;
    u.state = s;
    u.kind = Target::Return;
    u.reward = returns_[static_cast<std::size_t>(t)];
    u.target = u.reward;
    u.old_value = v_(s);
    u.td_error = u.target - u.old_value;
    u.alpha = alpha_.next(s, 0);
    u.new_value = u.old_value + u.alpha * u.td_error;
    v_(s) = u.new_value;
    u.count = 1;
    updates_.push_back(u);
  }
  for (const State s : states_) first_visit_[static_cast<std::size_t>(s)] = -1;
}

}  // namespace rl::tabular
