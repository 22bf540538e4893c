#include "tabular/dyna_q_plus.hpp"

#include <cmath>
#include <utility>

namespace rl::tabular {

namespace {
const DynaQPlusOptions& checked(const DynaQPlusOptions& o) {
  validate_dyna_options("DynaQPlusOptions", o.alpha, o.gamma, o.epsilon, o.planning_steps,
                        o.initial_q);
  require_range("DynaQPlusOptions.kappa", o.kappa, 0.0, 1e6);
  return o;
}
}  // namespace

DynaQPlus::DynaQPlus(int num_states, int num_actions, DynaQPlusOptions options)
    : DynaQPlus(LegalActions(num_states, num_actions), std::move(options)) {}

DynaQPlus::DynaQPlus(const mdp::Environment& env, DynaQPlusOptions options)
    : DynaQPlus(LegalActions(env), std::move(options)) {}

DynaQPlus::DynaQPlus(LegalActions legal, DynaQPlusOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options_.initial_q)),
      model_(legal_.num_states(), legal_.num_actions()),
      last_tried_(static_cast<std::size_t>(legal_.num_states()) *
                      static_cast<std::size_t>(legal_.num_actions()),
                  0),
      epsilon_(options_.epsilon(0)) {}

long long DynaQPlus::tau(State s, Action a) const {
  return real_steps_ - last_tried_[model_.index(s, a)];
}

double DynaQPlus::bonus(State s, Action a) const {
  return options_.kappa * std::sqrt(static_cast<double>(tau(s, a)));
}

Update DynaQPlus::update(const Transition& t, Rng& rng) {
  // (d) direct RL: Q-learning on the real transition, with the real reward (no bonus).
  const Update real = dyna_q_backup(q_, legal_, t.state, t.action, t.reward, t.next, t.terminated,
                                    options_.alpha, options_.gamma);
  ++updates_;
  ++real_steps_;
  last_tried_[model_.index(t.state, t.action)] = real_steps_;  // τ(S,A) = 0 again
  // (e) model learning.
  model_.record(t);
  // (f) planning with the bonus.
  for (int i = 0; i < options_.planning_steps; ++i) plan(rng);
  if (t.terminated || t.truncated) epsilon_ = options_.epsilon(++episodes_done_);
  return real;
}

Update DynaQPlus::plan(Rng& rng) {
  if (model_.empty()) return {};
  const State s = model_.random_observed_state(rng);
  const std::span<const Action> legal = legal_(s);
  const Action a =
      legal[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(legal.size())))];
  // An action never tried from s is modelled as leading back to s with reward 0 (footnote, §8.3).
  DeterministicModel::Prediction m{0.0, s, false};
  if (model_.tried(s, a)) m = model_.predict(s, a);
  const double reward = m.reward + bonus(s, a);  // R + κ√τ
  const Update u =
      dyna_q_backup(q_, legal_, s, a, reward, m.next, m.terminal, options_.alpha, options_.gamma);
  ++updates_;
  if (observer_) observer_(u);
  return u;
}

}  // namespace rl::tabular
