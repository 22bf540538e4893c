#include "tabular/dyna_q.hpp"

#include <utility>

namespace rl::tabular {

// ---------------------------------------------------------------------------------------------
// DeterministicModel

DeterministicModel::DeterministicModel(int num_states, int num_actions)
    : num_states_(num_states), num_actions_(num_actions) {
  require_sizes("DeterministicModel", num_states, num_actions);
  const std::size_t pairs =
      static_cast<std::size_t>(num_states) * static_cast<std::size_t>(num_actions);
  model_.assign(pairs, Prediction{});
  tried_.assign(pairs, 0);
  tried_actions_.assign(pairs, kNoAction);
  num_tried_.assign(static_cast<std::size_t>(num_states), 0);
  observed_states_.reserve(static_cast<std::size_t>(num_states));
}

void DeterministicModel::record(const Transition& t) {
  const std::size_t i = index(t.state, t.action);
  model_[i] = Prediction{t.reward, t.next, t.terminated};
  if (tried_[i] != 0) return;
  tried_[i] = 1;
  ++num_tried_pairs_;
  int& tried_in_state = num_tried_[static_cast<std::size_t>(t.state)];
  if (tried_in_state == 0) observed_states_.push_back(t.state);  // capacity S: no allocation
  tried_actions_[index(t.state, tried_in_state)] = t.action;
  ++tried_in_state;
}

State DeterministicModel::random_observed_state(Rng& rng) const {
  return observed_states_[static_cast<std::size_t>(
      uniform_int(rng, static_cast<int>(observed_states_.size())))];
}

Action DeterministicModel::random_tried_action(State s, Rng& rng) const {
  const int k = uniform_int(rng, num_tried_[static_cast<std::size_t>(s)]);
  return tried_actions_[index(s, k)];
}

// ---------------------------------------------------------------------------------------------
// The shared backup and option checks

Update dyna_q_backup(ActionValues& q, const LegalActions& legal, State s, Action a, double reward,
                     State next, bool terminal, double alpha, double gamma) {
  Update u;
  u.state = s;
  u.action = a;
  u.old_value = q(s, a);
  u.reward = reward;
  if (terminal) {
    u.kind = Target::Terminal;  // nothing follows a terminal state: the target is R
  } else {
    u.kind = Target::Max;
    u.next = next;
    u.discount = gamma;
    u.bootstrap = max_value(legal(next), [&](Action b) { return q(next, b); });
  }
  u.target = u.reward + u.discount * u.bootstrap;  // R + γ max_a Q(S′,a)
  u.td_error = u.target - u.old_value;
  u.alpha = alpha;
  u.new_value = u.old_value + alpha * u.td_error;  // eq. 6.8
  q(s, a) = u.new_value;
  u.count = 1;
  return u;
}

void validate_dyna_options(std::string_view prefix, double alpha, double gamma,
                           const EpsilonSchedule& epsilon, int planning_steps, double initial_q) {
  const std::string p(prefix);
  require_range_open_low(p + ".alpha", alpha, 0.0, 1.0);
  require_range(p + ".gamma", gamma, 0.0, 1.0);
  epsilon.validate(p + ".epsilon");
  require_at_least(p + ".planning_steps", planning_steps, 0);
  require_finite(p + ".initial_q", initial_q);
}

// ---------------------------------------------------------------------------------------------
// DynaQ

namespace {
const DynaQOptions& checked(const DynaQOptions& o) {
  validate_dyna_options("DynaQOptions", o.alpha, o.gamma, o.epsilon, o.planning_steps, o.initial_q);
  return o;
}
}  // namespace

DynaQ::DynaQ(int num_states, int num_actions, DynaQOptions options)
    : DynaQ(LegalActions(num_states, num_actions), std::move(options)) {}

DynaQ::DynaQ(const mdp::Environment& env, DynaQOptions options)
    : DynaQ(LegalActions(env), std::move(options)) {}

DynaQ::DynaQ(LegalActions legal, DynaQOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options_.initial_q)),
      model_(legal_.num_states(), legal_.num_actions()),
      epsilon_(options_.epsilon(0)) {}

Update DynaQ::update(const Transition& t, Rng& rng) {
  // (d) direct RL: Q-learning on the real transition.
  const Update real = dyna_q_backup(q_, legal_, t.state, t.action, t.reward, t.next, t.terminated,
                                    options_.alpha, options_.gamma);
  ++updates_;
  ++real_steps_;
  // (e) model learning.
  model_.record(t);
  // (f) planning: n Q-learning updates on simulated experience.
  for (int i = 0; i < options_.planning_steps; ++i) plan(rng);
  if (t.terminated || t.truncated) epsilon_ = options_.epsilon(++episodes_done_);
  return real;
}

Update DynaQ::plan(Rng& rng) {
  if (model_.empty()) return {};
  const State s = model_.random_observed_state(rng);
  const Action a = model_.random_tried_action(s, rng);
  const DeterministicModel::Prediction m = model_.predict(s, a);  // R, S′ ← Model(S,A)
  const Update u =
      dyna_q_backup(q_, legal_, s, a, m.reward, m.next, m.terminal, options_.alpha, options_.gamma);
  ++updates_;
  if (observer_) observer_(u);
  return u;
}

}  // namespace rl::tabular
