#include "pomdp/qmdp.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::pomdp {

QmdpSolution qmdp(const FinitePomdp& pomdp, const QmdpOptions& options) {
  if (!(options.theta > 0.0) || !std::isfinite(options.theta)) {
    throw_invalid_option("QmdpOptions.theta", fmt::format("{}", options.theta),
                         "a finite number > 0");
  }
  if (!(pomdp.gamma() < 1.0)) {
    throw_invalid_option("the POMDP's gamma", fmt::format("{}", pomdp.gamma()),
                         "[0, 1) for QMDP (the MDP's values must be finite)");
  }
  const mdp::FiniteMdp m = pomdp.underlying_mdp();
  const tabular::ValueIterationResult vi =
      tabular::value_iteration(m, {.gamma = pomdp.gamma(), .theta = options.theta});
  QmdpSolution solution;
  solution.sweeps = vi.sweeps;
  // Q_MDP(s,a) = R(s,a) + γ Σ_s′ T(s′|s,a) V_MDP(s′), for every a (the POMDP's actions are all
  // legal everywhere).
  solution.q.resize(pomdp.num_states(), pomdp.num_actions());
  for (Action a = 0; a < pomdp.num_actions(); ++a) {
    solution.q.col(a) = pomdp.rewards().col(a) + pomdp.gamma() * pomdp.transition(a) * vi.values;
    solution.value.vectors.push_back({solution.q.col(a), a});
  }
  return solution;
}

}  // namespace rl::pomdp
