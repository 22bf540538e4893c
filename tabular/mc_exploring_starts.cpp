#include "tabular/mc_exploring_starts.hpp"

#include <utility>

#include <fmt/format.h>

namespace rl::tabular {

// ---------------------------------------------------------------------------------------------
// Start states

mdp::FiniteMdp with_start_distribution(const mdp::FiniteMdp& mdp, std::vector<double> d0) {
  mdp::MdpBuilder b(mdp.num_states(), mdp.num_actions());
  b.set_name(mdp.name());
  for (State s = 0; s < mdp.num_states(); ++s) {
    b.set_state_name(s, mdp.state_name(s));
    if (mdp.is_terminal(s)) b.set_terminal(s);
    for (const Action a : mdp.legal_actions(s)) {
      for (const mdp::Outcome& o : mdp.outcomes(s, a)) {
        b.add_transition(s, a, o.prob, o.next, o.reward);
      }
    }
  }
  for (Action a = 0; a < mdp.num_actions(); ++a) b.set_action_name(a, mdp.action_name(a));
  b.set_gamma(mdp.gamma());
  if (mdp.grid()) b.set_grid(*mdp.grid());
  b.set_start_distribution(std::move(d0));
  return std::move(b).build();
}

mdp::FiniteMdp exploring_starts_model(const mdp::FiniteMdp& mdp) {
  std::vector<double> d0(static_cast<std::size_t>(mdp.num_states()), 0.0);
  int free = 0;
  for (State s = 0; s < mdp.num_states(); ++s) free += mdp.is_terminal(s) ? 0 : 1;
  if (free == 0) {
    throw InvalidOption(
        fmt::format("exploring_starts_model: {} has no non-terminal state", mdp.name()));
  }
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (!mdp.is_terminal(s)) d0[static_cast<std::size_t>(s)] = 1.0 / static_cast<double>(free);
  }
  return with_start_distribution(mdp, std::move(d0));
}

mdp::FiniteMdp with_start_state(const mdp::FiniteMdp& mdp, State s) {
  if (s < 0 || s >= mdp.num_states() || mdp.is_terminal(s)) {
    throw InvalidOption(fmt::format(
        "with_start_state: state {} is not a non-terminal state of {} (allowed: [0, {}) without "
        "the terminal states)",
        s, mdp.name(), mdp.num_states()));
  }
  std::vector<double> d0(static_cast<std::size_t>(mdp.num_states()), 0.0);
  d0[static_cast<std::size_t>(s)] = 1.0;
  return with_start_distribution(mdp, std::move(d0));
}

// ---------------------------------------------------------------------------------------------
// Monte Carlo ES

namespace {
const MonteCarloESOptions& checked(const MonteCarloESOptions& o) {
  require_range("MonteCarloESOptions.gamma", o.gamma, 0.0, 1.0);
  require_finite("MonteCarloESOptions.initial_q", o.initial_q);
  return o;
}
}  // namespace

MonteCarloES::MonteCarloES(int num_states, int num_actions, MonteCarloESOptions options)
    : MonteCarloES(LegalActions(num_states, num_actions), options) {}

MonteCarloES::MonteCarloES(const mdp::Environment& env, MonteCarloESOptions options)
    : MonteCarloES(LegalActions(env), options) {}

MonteCarloES::MonteCarloES(LegalActions legal, MonteCarloESOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      policy_(static_cast<std::size_t>(legal_.num_states()), kNoAction),
      counts_(static_cast<std::size_t>(legal_.num_states()) *
                  static_cast<std::size_t>(legal_.num_actions()),
              0),
      in_episode_(counts_.size(), 0) {
  for (State s = 0; s < legal_.num_states(); ++s) {
    if (!legal_(s).empty()) policy_[static_cast<std::size_t>(s)] = legal_(s).front();
  }
  episode_.reserve(64);
  updates_.reserve(64);
}

void MonteCarloES::set_policy(State s, Action a) {
  if (s < 0 || s >= legal_.num_states()) {
    throw InvalidOption(fmt::format("MonteCarloES::set_policy: state {} is out of range [0, {})", s,
                                    legal_.num_states()));
  }
  for (const Action legal : legal_(s)) {
    if (legal == a) {
      policy_[static_cast<std::size_t>(s)] = a;
      return;
    }
  }
  throw InvalidOption(
      fmt::format("MonteCarloES::set_policy: action {} is not legal in state {}", a, s));
}

void MonteCarloES::begin_episode() {
  for (const Step& step : episode_) in_episode_[index(step.state, step.action)] = 0;
  episode_.clear();
}

Update MonteCarloES::update(const Transition& t) {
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

Update MonteCarloES::learn_from_episode() {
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

    // π(S_t) ← argmax_a Q(S_t, a); a tie keeps the current action, so π changes only when
    // another action becomes strictly better.
    Action& greedy = policy_[static_cast<std::size_t>(step.state)];
    for (const Action a : legal_(step.state)) {
      if (q_(step.state, a) > q_(step.state, greedy)) greedy = a;
    }
    updates_.push_back(u);
  }
  episode_.clear();
  ++episodes_done_;
  Update last = updates_.back();  // (S_0, A_0): always a first visit
  last.count = static_cast<int>(updates_.size());
  return last;
}

}  // namespace rl::tabular
