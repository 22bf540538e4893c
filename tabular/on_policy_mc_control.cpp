#include "tabular/on_policy_mc_control.hpp"

#include <utility>

namespace rl::tabular {
namespace {
const OnPolicyMcControlOptions& checked(const OnPolicyMcControlOptions& o) {
  require_range("OnPolicyMcControlOptions.gamma", o.gamma, 0.0, 1.0);
  o.epsilon.validate("OnPolicyMcControlOptions.epsilon");
  require_finite("OnPolicyMcControlOptions.initial_q", o.initial_q);
  return o;
}
}  // namespace

OnPolicyMcControl::OnPolicyMcControl(int num_states, int num_actions,
                                     OnPolicyMcControlOptions options)
    : OnPolicyMcControl(LegalActions(num_states, num_actions), options) {}

OnPolicyMcControl::OnPolicyMcControl(const mdp::Environment& env, OnPolicyMcControlOptions options)
    : OnPolicyMcControl(LegalActions(env), options) {}

OnPolicyMcControl::OnPolicyMcControl(LegalActions legal, OnPolicyMcControlOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      counts_(static_cast<std::size_t>(legal_.num_states()) *
                  static_cast<std::size_t>(legal_.num_actions()),
              0),
      in_episode_(counts_.size(), 0),
      epsilon_(options.epsilon(0)) {
  episode_.reserve(64);
  updates_.reserve(64);
}

void OnPolicyMcControl::begin_episode() {
  for (const Step& step : episode_) in_episode_[index(step.state, step.action)] = 0;
  episode_.clear();
}

Update OnPolicyMcControl::update(const Transition& t) {
  episode_.push_back(Step{t.state, t.action, t.reward});
  ++in_episode_[index(t.state, t.action)];
  if (t.terminated || t.truncated) return learn_from_episode();
  Update nothing;  // the returns are known only at the end of the episode
  nothing.state = t.state;
  nothing.action = t.action;
  nothing.old_value = q_(t.state, t.action);
  nothing.new_value = nothing.old_value;
  return nothing;
}

Update OnPolicyMcControl::learn_from_episode() {
  updates_.clear();
  double g = 0.0;
  for (int t = static_cast<int>(episode_.size()) - 1; t >= 0; --t) {
    const Step& step = episode_[static_cast<std::size_t>(t)];
    g = options_.gamma * g + step.reward;  // G ← γ G + R_{t+1}
    const std::size_t i = index(step.state, step.action);
    const bool first_visit = --in_episode_[i] == 0;  // no occurrence left in S_0..S_{t−1}
    if (options_.visits == Visits::First && !first_visit) continue;

    Update u;
    u.state = step.state;
    u.action = step.action;
    u.old_value = q_(step.state, step.action);
    u.reward = g;
    u.target = g;
    u.td_error = g - u.old_value;
    u.alpha = 1.0 / static_cast<double>(++counts_[i]);
    u.new_value = u.old_value + u.alpha * u.td_error;  // Q ← average(Returns(S_t, A_t))
    u.kind = Target::Return;
    u.count = 1;
    q_(step.state, step.action) = u.new_value;
    updates_.push_back(u);
    // The improvement of π(·|S_t) is implicit: act() is ε-greedy w.r.t. the new Q.
  }
  episode_.clear();
  epsilon_ = options_.epsilon(++episodes_done_);
  Update last = updates_.back();  // (S_0, A_0): always a first visit
  last.count = static_cast<int>(updates_.size());
  return last;
}

mdp::TabularPolicy OnPolicyMcControl::soft_policy(double epsilon) const {
  mdp::TabularPolicy pi(legal_.num_states(), legal_.num_actions());
  for (State s = 0; s < legal_.num_states(); ++s) {
    const std::span<const Action> legal = legal_(s);
    if (legal.empty()) continue;
    const double best = max_value(legal, [&](Action a) { return q_(s, a); });
    int ties = 0;
    for (const Action a : legal) ties += q_(s, a) == best ? 1 : 0;
    const double explore = epsilon / static_cast<double>(legal.size());
    for (const Action a : legal) {
      const double greedy = q_(s, a) == best ? (1.0 - epsilon) / static_cast<double>(ties) : 0.0;
      pi.set(s, a, explore + greedy);
    }
  }
  return pi;
}

mdp::TabularPolicy OnPolicyMcControl::policy() const {
  return soft_policy(epsilon_);
}

mdp::TabularPolicy OnPolicyMcControl::greedy_policy() const {
  return soft_policy(0.0);
}

}  // namespace rl::tabular
