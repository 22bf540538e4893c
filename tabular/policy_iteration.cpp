// Policy iteration: alternate policy evaluation and greedy improvement until the policy is stable.
#include "tabular/policy_iteration.hpp"

#include "tabular/dp_checks.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/policy_improvement.hpp"

namespace rl::tabular {

void validate(const PolicyIterationOptions& options) {
  detail::check_gamma("PolicyIterationOptions", options.gamma);
  detail::check_theta("PolicyIterationOptions", options.theta);
  detail::check_count("PolicyIterationOptions", "max_sweeps", options.max_sweeps, 1, 1'000'000'000);
  detail::check_tie_tolerance("PolicyIterationOptions", options.tie_tolerance);
  detail::check_count("PolicyIterationOptions", "max_iterations", options.max_iterations, 1,
                      1'000'000'000);
}

PolicyIterationResult policy_iteration(const FiniteMdp& mdp, const PolicyIterationOptions& options,
                                       const PolicyIterationObserver& on_iteration,
                                       const SweepObserver& on_sweep) {
  return policy_iteration(mdp, options, TabularPolicy::uniform(mdp), on_iteration, on_sweep);
}

PolicyIterationResult policy_iteration(const FiniteMdp& mdp, const PolicyIterationOptions& options,
                                       const TabularPolicy& initial,
                                       const PolicyIterationObserver& on_iteration,
                                       const SweepObserver& on_sweep) {
  validate(options);
  initial.validate(mdp);
  const EvaluationOptions evaluation{.gamma = options.gamma,
                                     .theta = options.theta,
                                     .max_sweeps = options.max_sweeps,
                                     .mode = options.mode,
                                     .order = options.order,
                                     .threads = 1};

  PolicyIterationResult result;
  TabularPolicy policy = initial;
  Values v = Values::Zero(mdp.num_states());
  GreedyPolicy greedy;
  for (int k = 0; k < options.max_iterations; ++k) {
    // 1. Policy evaluation: v = v_π.
    int sweeps = 0;
    if (options.evaluation == EvaluationMethod::Exact) {
      v = evaluate_policy_exact(mdp, policy, options.gamma);
    } else {
      SweepObserver tagged;  // the sweeps, tagged with this iteration
      if (on_sweep) {
        tagged = [&on_sweep, k](const SweepInfo& info) {
          on_sweep(SweepInfo{
              .iteration = k, .sweep = info.sweep, .delta = info.delta, .values = info.values});
        };
      }
      EvaluationResult e = evaluate_policy(mdp, policy, evaluation, std::move(v), tagged);
      v = std::move(e.values);
      sweeps = e.sweeps;
      result.residuals.insert(result.residuals.end(), e.residuals.begin(), e.residuals.end());
      if (!e.converged) {  // report non-convergence instead of improving on wrong values
        result.iterations = k + 1;
        result.sweeps_per_iteration.push_back(sweeps);
        result.values = std::move(v);
        result.policy = std::move(policy);
        return result;
      }
    }

    // 2. Policy improvement: greedy w.r.t. v_π, keeping ties (eq. 4.9).
    greedy = improve_policy(mdp, v, options.gamma, options.tie_tolerance);
    const int changed = count_changed_states(mdp, policy, greedy.actions);
    result.iterations = k + 1;
    result.sweeps_per_iteration.push_back(sweeps);
    result.changed_states.push_back(changed);
    if (on_iteration) {
      on_iteration(PolicyIterationStep{.iteration = k,
                                       .policy = policy,
                                       .values = v,
                                       .greedy_actions = greedy.actions,
                                       .sweeps = sweeps,
                                       .changed_states = changed});
    }
    if (changed == 0) {  // 3. Policy stable: v = v* and the greedy actions are optimal.
      result.converged = true;
      break;
    }
    policy = greedy.policy;
    ++result.improvements;
  }

  result.q = action_values(mdp, v, options.gamma);
  result.values = std::move(v);
  result.policy = std::move(greedy.policy);
  result.optimal_actions = std::move(greedy.actions);
  return result;
}

}  // namespace rl::tabular
