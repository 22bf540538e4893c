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

#include <algorithm>
#include <limits>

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
// state and sweep. It is inline, so an optimized sweep pays no call per state; in the debug
// preset it is an ordinary function, and a breakpoint on it stops at every backup.
double expected_update(const SweepModel& m, const double* v, double gamma, int pair);

inline double bellman_optimality_backup(const SweepModel& m, const double* v, double gamma,
                                        State s) {
  const int* pair_begin = m.state_pair_begin.data();
  const double* reward = m.pair_reward.data();
  const State* next = m.outcome_next.data();
  if (pair_begin[s] == pair_begin[s + 1]) return 0.0;  // terminal
  // v'(s) = max_a [ r(s,a) + γ Σ_s' p(s'|s,a) v(s') ]              (S&B eq. 4.10)
  double best = -std::numeric_limits<double>::infinity();
  if (m.deterministic) {  // one successor per pair, p = 1: q(s,a) = r(s,a) + γ v(s')
    for (int k = pair_begin[s]; k < pair_begin[s + 1]; ++k) {
      best = std::max(best, reward[k] + gamma * v[next[k]]);
    }
    return best;
  }
  const int* outcome_begin = m.pair_outcome_begin.data();
  const double* prob = m.outcome_prob.data();
  for (int k = pair_begin[s]; k < pair_begin[s + 1]; ++k) {
    double expected = 0.0;  // Σ_s' p(s'|s,a) v(s')
    for (int j = outcome_begin[k]; j < outcome_begin[k + 1]; ++j) expected += prob[j] * v[next[j]];
    best = std::max(best, reward[k] + gamma * expected);
  }
  return best;
}

}  // namespace rl::tabular
