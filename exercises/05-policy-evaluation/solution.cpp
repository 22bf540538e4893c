// Exercise 05, solved the way the toolkit does it: rl::tabular::expected_update
// (tabular/dp_backup.cpp, eq. 4.6) for each action's q(s,a), and rl::tabular::evaluate_policy
// (tabular/policy_evaluation.cpp) for the synchronous sweeps.
#include "exercises/05-policy-evaluation/policy_evaluation.hpp"

#include <utility>

#include "tabular/dp_backup.hpp"
#include "tabular/policy_evaluation.hpp"

namespace rl::exercises {

double expected_backup(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                       const mdp::Values& v, double gamma, State s) {
  // v_{k+1}(s) = Σ_a π(a|s) q(s,a), q(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v_k(s')      (eq. 4.5)
  double value = 0.0;  // a terminal state has no actions: 0
  for (Action a : mdp.legal_actions(s)) {
    value += pi.prob(s, a) * tabular::expected_update(mdp, v, gamma, s, a);
  }
  return value;
}

EvaluationRun iterative_evaluation(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                                   double gamma, double theta, int max_sweeps) {
  tabular::EvaluationResult r =
      tabular::evaluate_policy(mdp, pi, {.gamma = gamma, .theta = theta, .max_sweeps = max_sweeps});
  return {.values = std::move(r.values), .sweeps = r.sweeps, .converged = r.converged};
}

}  // namespace rl::exercises
