// Behaviour cloning: the demonstrations' empirical action distribution per state.
#include "tabular/behaviour_cloning.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::tabular {

void validate(const BehaviourCloningOptions& options) {
  if (!(options.pseudo_count >= 0.0 && options.pseudo_count <= 1e9)) {
    throw_invalid_option("BehaviourCloningOptions.pseudo_count",
                         fmt::format("{}", options.pseudo_count), "[0, 1e9]");
  }
}

BehaviourCloning behaviour_cloning(const mdp::FiniteMdp& mdp, std::span<const Demonstration> demos,
                                   const BehaviourCloningOptions& options) {
  validate(options);
  validate_demonstrations(mdp, demos, 0, "behaviour_cloning");
  BehaviourCloning bc{.policy = mdp::TabularPolicy(mdp.num_states(), mdp.num_actions()),
                      .counts = Eigen::MatrixXd::Zero(mdp.num_states(), mdp.num_actions()),
                      .acted = std::vector<bool>(static_cast<std::size_t>(mdp.num_states()), false),
                      .acted_states = 0};
  for (const Demonstration& d : demos) {
    for (std::size_t t = 0; t < d.actions.size(); ++t) bc.counts(d.states[t], d.actions[t]) += 1.0;
  }
  const double c = options.pseudo_count;
  for (State s = 0; s < mdp.num_states(); ++s) {
    const std::span<const Action> legal = mdp.legal_actions(s);
    if (legal.empty()) continue;  // terminal
    double n = 0.0;
    for (const Action a : legal) n += bc.counts(s, a);
    if (n > 0.0) {
      bc.acted[static_cast<std::size_t>(s)] = true;
      ++bc.acted_states;
    }
    const double total = n + c * static_cast<double>(legal.size());
    for (const Action a : legal) {
      // (n(s,a) + c) / (n(s) + c|A(s)|); the uniform fallback when nothing was counted.
      bc.policy.set(
          s, a,
          total > 0.0 ? (bc.counts(s, a) + c) / total : 1.0 / static_cast<double>(legal.size()));
    }
  }
  return bc;
}

}  // namespace rl::tabular
