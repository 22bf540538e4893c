// Exercise 02: upper-confidence-bound action selection (Sutton & Barto §2.7, eq. 2.10).
#pragma once

#include <vector>

#include "core/rng.hpp"

namespace rl::exercises {

// The upper confidence bound of one arm at time step t (t = 1 for the first pull), from its
// sample average q = Q_t(a) and its count n = N_t(a) (the times it was pulled before step t):
//   Q_t(a) + c · sqrt( ln t / N_t(a) )                                    (eq. 2.10)
// An arm never pulled (n = 0) counts as maximizing: its bound is +infinity.
double ucb_bound(double q, int n, int t, double c);

// The arm UCB pulls at step t: the arm with the largest bound (ucb_bound of q[a], n[a]), ties
// broken uniformly at random, so that the untried arms come first, in random order. q and n have
// one entry per arm. Random numbers come from `rng` only (rl::uniform_int).
int ucb_select(const std::vector<double>& q, const std::vector<int>& n, int t, double c, Rng& rng);

}  // namespace rl::exercises
