// The backups of one state that dynamic programming is made of (Sutton & Barto §4.1–4.4).
//
// The expected update of one state-action pair (S&B eq. 4.6):
//   q(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v(s')
// The Bellman optimality backup of one state (S&B eq. 4.10, one step of value iteration):
//   v'(s) = max_a q(s,a) = max_a [ r(s,a) + γ Σ_s' p(s'|s,a) v(s') ]
// Terminal states have no actions and value 0, and v(s') counts as 0 for a terminal s'.
//
// Each comes twice: on a FiniteMdp (plain, for reading, lessons and tests) and on the packed
// SweepModel (what a value-iteration sweep calls for every state). Both do the same arithmetic
// in the same order, so they give the same value bit for bit (tests/tabular/dp_backup_test.cpp).
#pragma once

#include "tabular/dp_types.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {

// q(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v(s')   (eq. 4.6). Throws InvalidModel when v has not one
// entry per state, s is out of range or a is not legal in s.
double expected_update(const FiniteMdp& mdp, const Values& v, double gamma, State s, Action a);

// max_a q(s,a)   (eq. 4.10); 0 for a terminal state. Throws InvalidModel when v has not one
// entry per state or s is out of range.
double bellman_optimality_backup(const FiniteMdp& mdp, const Values& v, double gamma, State s);

// The same on the packed model, for sweeps: pair k of m (see SweepModel), v with one entry per
// state and v(terminal) = 0. No checks. Value iteration calls bellman_optimality_backup once per
// state and sweep, never inlined, so a breakpoint on it stops at every backup.
double expected_update(const SweepModel& m, const double* v, double gamma, int pair);
[[gnu::noinline]] double bellman_optimality_backup(const SweepModel& m, const double* v,
                                                   double gamma, State s);

}  // namespace rl::tabular
