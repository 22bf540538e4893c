// Modified policy iteration: one optimality backup with improvement, then k − 1 evaluation sweeps.
#include "tabular/modified_policy_iteration.hpp"

#include <algorithm>
#include <cmath>

#include "tabular/dp_checks.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/policy_improvement.hpp"

namespace rl::tabular {

void validate(const ModifiedPolicyIterationOptions& options) {
  detail::check_gamma("ModifiedPolicyIterationOptions", options.gamma);
  detail::check_count("ModifiedPolicyIterationOptions", "sweeps", options.sweeps, 1, 1'000'000'000);
  detail::check_theta("ModifiedPolicyIterationOptions", options.theta);
  detail::check_count("ModifiedPolicyIterationOptions", "max_iterations", options.max_iterations, 1,
                      1'000'000'000);
  detail::check_tie_tolerance("ModifiedPolicyIterationOptions", options.tie_tolerance);
}

ModifiedPolicyIterationResult modified_policy_iteration(
    const FiniteMdp& mdp, const ModifiedPolicyIterationOptions& options,
    const SweepObserver& observer) {
  validate(options);
  const EvaluationOptions evaluation{.gamma = options.gamma,
                                     .theta = 0.0,  // exactly k − 1 sweeps
                                     .max_sweeps = std::max(1, options.sweeps - 1),
                                     .mode = options.mode,
                                     .order = options.order,
                                     .threads = 1};
  ModifiedPolicyIterationResult result;
  Values v = Values::Zero(mdp.num_states());
  for (int n = 0; n < options.max_iterations; ++n) {
    // Improvement and the first sweep at once: u = B v = max_a q(·,a), π = greedy(q).
    const ActionValues q = action_values(mdp, v, options.gamma);
    GreedyPolicy greedy = greedy_policy(mdp, q, options.tie_tolerance);
    Values u = Values::Zero(mdp.num_states());
    for (State s = 0; s < mdp.num_states(); ++s) {
      if (!mdp.is_terminal(s)) u[s] = q.row(s).maxCoeff();  // −∞ on illegal actions
    }
    const double residual = (u - v).lpNorm<Eigen::Infinity>();
    v = std::move(u);
    ++result.iterations;
    ++result.sweeps;
    result.residuals.push_back(residual);
    if (observer) observer(SweepInfo{.iteration = n, .sweep = 1, .delta = residual, .values = v});
    if (!std::isfinite(residual)) break;
    if (residual < options.theta) {
      result.converged = true;
      result.sweeps_per_iteration.push_back(1);
      break;
    }
    // Partial evaluation of π: k − 1 sweeps of eq. 4.5.
    int sweeps = 1;
    if (options.sweeps > 1) {
      SweepObserver tagged;
      if (observer) {
        tagged = [&observer, n](const SweepInfo& info) {
          observer(SweepInfo{
              .iteration = n, .sweep = info.sweep + 1, .delta = info.delta, .values = info.values});
        };
      }
      EvaluationResult e = evaluate_policy(mdp, greedy.policy, evaluation, std::move(v), tagged);
      v = std::move(e.values);
      sweeps += e.sweeps;
    }
    result.sweeps += sweeps - 1;
    result.sweeps_per_iteration.push_back(sweeps);
  }

  if (v.allFinite()) {
    result.q = action_values(mdp, v, options.gamma);
    GreedyPolicy greedy = greedy_policy(mdp, result.q, options.tie_tolerance);
    result.policy = std::move(greedy.policy);
    result.optimal_actions = std::move(greedy.actions);
  }
  result.values = std::move(v);
  return result;
}

}  // namespace rl::tabular
