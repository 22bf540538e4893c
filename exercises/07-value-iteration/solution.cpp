// Exercise 07, solved the way the toolkit does it: rl::tabular::bellman_optimality_backup
// (tabular/dp_backup.cpp) for one state, and rl::tabular::value_iteration
// (tabular/value_iteration.cpp) for the synchronous sweeps.
#include "exercises/07-value-iteration/value_iteration.hpp"

#include <utility>

#include "tabular/dp_backup.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::exercises {

double optimality_backup(const mdp::FiniteMdp& mdp, const mdp::Values& v, double gamma, State s) {
  return tabular::bellman_optimality_backup(mdp, v, gamma, s);  // eq. 4.10, 0 when terminal
}

ValueIterationRun value_iteration_sweeps(const mdp::FiniteMdp& mdp, double gamma, double theta,
                                         int max_sweeps) {
  tabular::ValueIterationResult r =
      tabular::value_iteration(mdp, {.gamma = gamma, .theta = theta, .max_sweeps = max_sweeps});
  return {.values = std::move(r.values), .sweeps = r.sweeps, .converged = r.converged};
}

}  // namespace rl::exercises
