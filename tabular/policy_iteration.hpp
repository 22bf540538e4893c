// Policy iteration (Sutton & Barto §4.3): evaluate π, make it greedy, repeat until stable.
//
//   π₀ →E v_π₀ →I π₁ →E v_π₁ →I π₂ → … → π* →E v*
//
//   evaluation  (I − γ P^π) v = r^π  exactly, or iterative sweeps of eq. 4.5 warm-started from
//               the previous policy's values (as in the book's box), or those sweeps cut short
//               while π is still changing (modified policy iteration, below);
//   improvement π'(s) = argmax_a [ r(s,a) + γ Σ_s' p(s'|s,a) v_π(s') ]        (eq. 4.9)
//               with every tied action kept and given an equal share;
//   stable      when every action π takes is greedy for v_π, so switching between equally good
//               actions never counts as a change (Exercise 4.4) and the loop cannot oscillate.
#pragma once

#include <functional>
#include <vector>

#include "tabular/dp_types.hpp"

namespace rl::tabular {

// Exact: a sparse LU solve of (I − γP^π) v = r^π for every policy.
// Iterative: sweeps of eq. 4.5 until max |Δ| < θ for every policy, from the previous values.
// Modified (modified policy iteration, Puterman §6.5; S&B §4.6 on truncated evaluation): the
//   same sweeps, but every `sweeps_per_check` sweeps the greedy actions for the current v are
//   computed, and if π takes an action that is not among them, π is improved at once without
//   finishing its evaluation. While π is greedy for v, sweeping goes on, so the loop ends as the
//   other two do: with an evaluation that converged (max |Δ| < θ) and a policy that is greedy
//   for its own values. The final policy, values and stable test are therefore those of policy
//   iteration; only the intermediate policies differ (more of them, each evaluated less).
//   (modified_policy_iteration is the fixed-k variant that stops on ‖Bv − v‖∞ < θ instead.)
//   On the 300 × 300 open gridworld at γ = 0.99 this needs 325 sweeps instead of 2856.
enum class EvaluationMethod { Exact, Iterative, Modified };

struct PolicyIterationOptions {
  double gamma = 1.0;  // discount, [0, 1]
  EvaluationMethod evaluation = EvaluationMethod::Exact;
  // Iterative and modified evaluation only:
  double theta = 1e-10;      // stop each evaluation when max |Δ| < θ, [0, ∞)
  int max_sweeps = 100'000;  // per evaluation; without convergence the run stops, ≥ 1
  SweepMode mode = SweepMode::InPlace;
  StateOrder order = StateOrder::Index;
  int sweeps_per_check = 32;  // Modified only: sweeps between two early-improvement checks, ≥ 1
  int max_total_sweeps = 1'000'000'000;  // all evaluations together; reaching it stops the run
                                         // as max_sweeps does (converged = false), ≥ 1
  double tie_tolerance = 1e-9;  // see greedy_policy
  int max_iterations = 10'000;  // policies evaluated at most, ≥ 1
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const PolicyIterationOptions& options);

// What an observer sees after each evaluation and improvement.
struct PolicyIterationStep {
  int iteration;                     // k: π_k was evaluated (0 for the initial policy)
  const TabularPolicy& policy;       // π_k
  const Values& values;              // v_{π_k} (Modified: v when π_k was improved)
  const ActionSets& greedy_actions;  // the greedy actions w.r.t. those values
  int sweeps;                        // evaluation sweeps (0 for the exact solve)
  int changed_states;                // states where π_k takes a non-greedy action; 0: stable
};
using PolicyIterationObserver = std::function<void(const PolicyIterationStep&)>;

struct PolicyIterationResult {
  Values values;               // v of the final policy
  ActionValues q;              // q from those values (eq. 4.6)
  TabularPolicy policy{0, 0};  // greedy w.r.t. the final values, uniform over tied actions
  ActionSets optimal_actions;  // the greedy actions of each state
  int iterations = 0;          // policies evaluated: π₀ … π_n
  int improvements = 0;        // times the policy changed (iterations − 1 once stable)
  bool converged = false;      // the policy became stable (and every evaluation converged)
  std::vector<int> sweeps_per_iteration;  // evaluation sweeps of each iteration (0: exact)
  std::vector<int> changed_states;        // per iteration, see PolicyIterationStep
  std::vector<double> residuals;          // max |Δ| of every evaluation sweep, in order
};

// From the equiprobable random policy, or from `initial`. Exact evaluation throws InvalidModel
// when a policy never terminates under γ = 1; iterative and modified evaluation report it as
// converged = false after max_sweeps (values and policy are then those of the unfinished
// evaluation, q and optimal_actions empty). Running out of max_total_sweeps also ends the run
// with converged = false, after the evaluation that used the last sweep.
PolicyIterationResult policy_iteration(const FiniteMdp& mdp,
                                       const PolicyIterationOptions& options = {},
                                       const PolicyIterationObserver& on_iteration = {},
                                       const SweepObserver& on_sweep = {});
PolicyIterationResult policy_iteration(const FiniteMdp& mdp, const PolicyIterationOptions& options,
                                       const TabularPolicy& initial,
                                       const PolicyIterationObserver& on_iteration = {},
                                       const SweepObserver& on_sweep = {});

}  // namespace rl::tabular
