#include "tabular/n_step_sarsa.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "tabular/learner_registry.hpp"

namespace rl::tabular {
namespace {
const NStepSarsaOptions& checked(const NStepSarsaOptions& o) {
  require_at_least("NStepSarsaOptions.n", o.n, 1);
  validate_td_options("NStepSarsaOptions", o.alpha, o.gamma, o.epsilon, o.initial_q);
  return o;
}
}  // namespace

NStepSarsa::NStepSarsa(int num_states, int num_actions, NStepSarsaOptions options)
    : NStepSarsa(LegalActions(num_states, num_actions), options) {}

NStepSarsa::NStepSarsa(const mdp::Environment& env, NStepSarsaOptions options)
    : NStepSarsa(LegalActions(env), options) {}

NStepSarsa::NStepSarsa(LegalActions legal, NStepSarsaOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      alpha_(options.alpha, legal_.num_states(), legal_.num_actions()),
      epsilon_(options.epsilon(0)),
      states_(static_cast<std::size_t>(options.n) + 1, -1),
      actions_(static_cast<std::size_t>(options.n) + 1, kNoAction),
      rewards_(static_cast<std::size_t>(options.n) + 1, 0.0) {
  last_updates_.reserve(static_cast<std::size_t>(options.n));
}

Update NStepSarsa::update_pair(int tau, int end, bool bootstrap) {
  const State s = states_[slot(tau)];
  const Action a = actions_[slot(tau)];
  Update u;
  u.state = s;
  u.action = a;
  u.old_value = q_(s, a);
  // Σ_{i=τ+1}^{end} γ^{i−τ−1} R_i, then γ^{end−τ} Q(S_end, A_end) unless S_end is terminal.
  double rewards = 0.0;
  double discount = 1.0;
  for (int i = tau + 1; i <= end; ++i) {
    rewards += discount * rewards_[slot(i)];
    discount *= options_.gamma;
  }
  u.reward = rewards;
  if (bootstrap) {
    u.kind = Target::NStep;
    u.next = states_[slot(end)];
    u.next_action = actions_[slot(end)];
    u.discount = discount;
    u.bootstrap = q_(u.next, u.next_action);
  } else {
    u.kind = end - tau == 1 ? Target::Terminal : Target::NStep;
  }
  u.target = u.reward + u.discount * u.bootstrap;  // G_{τ:τ+n}, eq. 7.4
  u.td_error = u.target - u.old_value;
  u.alpha = alpha_.next(s, a);
  u.new_value = u.old_value + u.alpha * u.td_error;  // eq. 7.5
  q_(s, a) = u.new_value;
  u.count = 1;
  return u;
}

Update NStepSarsa::update(const Transition& t, Action next_action) {
  const int time = time_;  // t
  if (time == 0) {
    states_[slot(0)] = t.state;
    actions_[slot(0)] = t.action;
  } else if (states_[slot(time)] != t.state || actions_[slot(time)] != t.action) {
    throw std::logic_error(fmt::format(
        "NStepSarsa::update: transition from (s={}, a={}) does not continue the episode, which is "
        "at (s={}, a={}); call begin_episode() to start a new one",
        t.state, t.action, states_[slot(time)], actions_[slot(time)]));
  }
  if (!t.terminated && next_action < 0) {
    throw std::invalid_argument(
        "NStepSarsa::update: a non-terminal transition needs the next action");
  }
  // Store R_{t+1}, S_{t+1} and A_{t+1}.
  rewards_[slot(time + 1)] = t.reward;
  states_[slot(time + 1)] = t.next;
  actions_[slot(time + 1)] = t.terminated ? kNoAction : next_action;

  // Every update made now ends its return at t + 1 (the newest time), bootstrapping there unless
  // S_{t+1} is terminal: τ = t + 1 − n while the episode goes on, every τ left when it ends.
  const bool ends = t.terminated || t.truncated;
  const int first_tau = std::max(0, time + 1 - options_.n);
  const int last_tau = ends ? time : time + 1 - options_.n;
  last_updates_.clear();
  for (int tau = first_tau; tau <= last_tau; ++tau) {
    last_updates_.push_back(update_pair(tau, time + 1, !t.terminated));
  }

  time_ = time + 1;
  if (ends) {
    time_ = 0;
    epsilon_ = options_.epsilon(++episodes_done_);
  }
  if (last_updates_.empty()) return Update{};  // count = 0: nothing to update yet
  Update first = last_updates_.front();
  first.count = static_cast<int>(last_updates_.size());
  return first;
}

// In the registry of learners (learner_registry.hpp), for lessons that pick one by name.
namespace {
const LearnerRegistrar registrar{
    {.name = "n-step-sarsa",
     .title = "n-step SARSA",
     .formula =
         [](const LearnerSettings& s) {
           return fmt::format(
               "G = R_t+1 + ... + gamma^{} R_t+{} + gamma^{} Q(S_t+{},A_t+{})   (7.4), n = {}",
               s.n - 1, s.n, s.n, s.n, s.n, s.n);
         },
     .make =
         [](const mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(NStepSarsa(
               env, {.n = s.n, .alpha = s.alpha, .gamma = s.gamma, .epsilon = s.epsilon}));
         },
     .order = 50,
     .on_policy = true}};
}  // namespace

}  // namespace rl::tabular
