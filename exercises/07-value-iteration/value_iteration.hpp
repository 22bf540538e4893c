// Exercise 07: the Bellman optimality backup and value iteration (Sutton & Barto §4.4, eq. 4.10,
// the gambler's problem of Example 4.3 / Figure 4.3).
#pragma once

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::exercises {

// The optimality backup of one state s from the values v = v_k:
//   v_{k+1}(s) = max_a Σ_s' p(s'|s,a) [ r + γ v_k(s') ]                         (eq. 4.10)
// over the legal actions of s (mdp.legal_actions(s)) and their outcomes (mdp.outcomes(s, a)). A
// terminal successor adds its reward only: v_k(s') counts as 0 there, whatever v holds. A
// terminal state s has no actions, and its backup is 0.
double optimality_backup(const mdp::FiniteMdp& mdp, const mdp::Values& v, double gamma, State s);

struct ValueIterationRun {
  mdp::Values values;      // v after the last sweep
  int sweeps = 0;          // sweeps done
  bool converged = false;  // the last sweep changed no value by θ or more
};

// Value iteration (§4.4), synchronous: from v_0 = 0, sweep k + 1 computes
// v_{k+1}(s) = optimality_backup(v_k, s) for every state from v_k alone (two arrays). Stops after
// the first sweep whose Δ = max_s |v_{k+1}(s) − v_k(s)| is below theta (converged = true), or
// after max_sweeps sweeps (converged = false). max_sweeps ≥ 1, theta ≥ 0.
ValueIterationRun value_iteration_sweeps(const mdp::FiniteMdp& mdp, double gamma, double theta,
                                         int max_sweeps);

}  // namespace rl::exercises
