// Policy iteration: alternate policy evaluation and greedy improvement until the policy is stable.
#include "tabular/policy_iteration.hpp"

#include <algorithm>
#include <cmath>

#include "tabular/dp_checks.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {

void validate(const PolicyIterationOptions& options) {
  detail::check_gamma("PolicyIterationOptions", options.gamma);
  detail::check_theta("PolicyIterationOptions", options.theta);
  detail::check_count("PolicyIterationOptions", "max_sweeps", options.max_sweeps, 1, 1'000'000'000);
  detail::check_tie_tolerance("PolicyIterationOptions", options.tie_tolerance);
  detail::check_count("PolicyIterationOptions", "max_iterations", options.max_iterations, 1,
                      1'000'000'000);
  detail::check_count("PolicyIterationOptions", "sweeps_per_check", options.sweeps_per_check, 1,
                      1'000'000'000);
  detail::check_count("PolicyIterationOptions", "max_total_sweeps", options.max_total_sweeps, 1,
                      1'000'000'000);
}

namespace {

struct PartialEvaluation {
  Values values;
  int sweeps = 0;
  bool converged = false;   // max |Δ| < θ
  bool improvable = false;  // stopped early: π takes a non-greedy action for `values`
};

// Sweeps of eq. 4.5 from `v` until max |Δ| < θ (as evaluate_policy), in the given in-place
// order. With check_every > 0 (modified policy iteration) it also stops early, every
// check_every sweeps, when π is no longer greedy for the current values.
PartialEvaluation evaluate_until_improvable(const FiniteMdp& mdp, const TabularPolicy& policy,
                                            const EvaluationOptions& evaluation,
                                            const std::vector<State>& order, int check_every,
                                            double tie_tolerance, Values v,
                                            const SweepObserver& observer,
                                            std::vector<double>& residuals) {
  IterativePolicyEvaluation sweeps(mdp, policy, evaluation, std::move(v), order);
  PartialEvaluation result;
  while (result.sweeps < evaluation.max_sweeps) {
    const double delta = sweeps.sweep();
    ++result.sweeps;
    residuals.push_back(delta);
    if (observer) {
      observer(SweepInfo{
          .iteration = 0, .sweep = result.sweeps, .delta = delta, .values = sweeps.values()});
    }
    if (!std::isfinite(delta)) break;  // diverged: report non-convergence at once
    if (delta < evaluation.theta) {
      result.converged = true;
      break;
    }
    if (check_every > 0 && result.sweeps % check_every == 0 &&
        !is_greedy_for(mdp, policy, sweeps.values(), evaluation.gamma, tie_tolerance)) {
      result.improvable = true;  // π takes a non-greedy action: improve it now
      break;
    }
  }
  result.values = std::move(sweeps.values());
  return result;
}

}  // namespace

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
  EvaluationOptions evaluation{.gamma = options.gamma,
                               .theta = options.theta,
                               .max_sweeps = options.max_sweeps,
                               .mode = options.mode,
                               .order = options.order,
                               .threads = 1};

  PolicyIterationResult result;
  TabularPolicy policy = initial;
  Values v = Values::Zero(mdp.num_states());
  std::vector<State> order;  // the in-place visiting order of every evaluation
  int total_sweeps = 0;      // of all evaluations so far
  GreedyPolicy greedy;
  for (int k = 0; k < options.max_iterations; ++k) {
    // 1. Policy evaluation: v = v_π.
    int sweeps = 0;
    SweepObserver tagged;  // the sweeps, tagged with this iteration
    if (on_sweep) {
      tagged = [&on_sweep, k](const SweepInfo& info) {
        on_sweep(SweepInfo{
            .iteration = k, .sweep = info.sweep, .delta = info.delta, .values = info.values});
      };
    }
    bool evaluated = true;
    if (options.evaluation == EvaluationMethod::Exact) {
      v = evaluate_policy_exact(mdp, policy, options.gamma);
    } else {
      const int check_every =
          options.evaluation == EvaluationMethod::Modified ? options.sweeps_per_check : 0;
      if (order.empty() && options.mode == SweepMode::InPlace) {
        order = sweep_order(mdp, options.order);  // once: it depends on the MDP alone
      }
      // This evaluation may use what is left of max_total_sweeps, at most max_sweeps.
      evaluation.max_sweeps = std::min(options.max_sweeps, options.max_total_sweeps - total_sweeps);
      PartialEvaluation e =
          evaluate_until_improvable(mdp, policy, evaluation, order, check_every,
                                    options.tie_tolerance, std::move(v), tagged, result.residuals);
      v = std::move(e.values);
      sweeps = e.sweeps;
      total_sweeps += sweeps;
      evaluated = e.converged || e.improvable;
    }
    if (!evaluated) {  // report non-convergence instead of improving on wrong values
      result.iterations = k + 1;
      result.sweeps_per_iteration.push_back(sweeps);
      result.values = std::move(v);
      result.policy = std::move(policy);
      return result;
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
    if (options.evaluation != EvaluationMethod::Exact && total_sweeps >= options.max_total_sweeps) {
      break;  // no sweeps left to evaluate the improved policy: not converged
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
