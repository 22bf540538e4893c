// Exercise 05: the Bellman expectation backup and iterative policy evaluation (Sutton & Barto
// §4.1, eq. 4.5, Figure 4.1).
#pragma once

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::exercises {

// The expected update of one state s under the policy π, from the values v = v_k:
//   v_{k+1}(s) = Σ_a π(a|s) Σ_s' p(s'|s,a) [ r + γ v_k(s') ]                    (eq. 4.5)
// over the legal actions of s (mdp.legal_actions(s)) and their outcomes (mdp.outcomes(s, a):
// probability, next state, reward, whether the next state is terminal). A terminal successor
// adds its reward only: v_k(s') counts as 0 there, whatever v holds. A terminal state s has no
// actions, and its backup is 0.
double expected_backup(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                       const mdp::Values& v, double gamma, State s);

struct EvaluationRun {
  mdp::Values values;      // v after the last sweep
  int sweeps = 0;          // sweeps done
  bool converged = false;  // the last sweep changed no value by θ or more
};

// Iterative policy evaluation (§4.1), synchronous: from v_0 = 0, sweep k + 1 computes
// v_{k+1}(s) = expected_backup(v_k, s) for every state from v_k alone (two arrays: no new value
// is used before the sweep is over). Stops after the first sweep whose
//   Δ = max_s |v_{k+1}(s) − v_k(s)|
// is below theta (converged = true), or after max_sweeps sweeps (converged = false).
// max_sweeps ≥ 1, theta ≥ 0.
EvaluationRun iterative_evaluation(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                                   double gamma, double theta, int max_sweeps);

}  // namespace rl::exercises
