// The parts of a FiniteMdp that a Bellman backup reads, packed for fast sweeps.
//
// FiniteMdp stores each outcome as a 32-byte Outcome{prob, next, reward, terminal}. A backup only
// needs p(s'|s,a) and s' of each outcome and the expected reward r(s,a) of each pair, so the
// models below keep exactly those, as flat arrays (structure of arrays): a backup then reads
// 12 bytes per successor and 12 per pair, and a sweep is three nested loops over contiguous memory.
//
// Terminal states have no pairs and their value is 0 by definition: sweeps never update it, so
// Σ p v(s') reads 0 for a terminal successor (its reward is already in r(s,a)).
//
// A deterministic model (every action has a single outcome, as in mazes, road maps and the open
// gridworld) needs neither probabilities nor outcome ranges: successor k of pair k, p = 1, so a
// backup reads 12 bytes and the sweep is q = r(s,a) + γ v(s').
#pragma once

#include <vector>

#include "tabular/dp_types.hpp"

namespace rl::tabular {

// The MDP for optimality backups:  max_a [ r(s,a) + γ Σ_s' p(s'|s,a) v(s') ].
struct SweepModel {
  explicit SweepModel(const FiniteMdp& mdp);

  int num_states() const { return static_cast<int>(state_pair_begin.size()) - 1; }
  int num_pairs() const { return static_cast<int>(pair_reward.size()); }

  std::vector<int> state_pair_begin;  // S+1: the pairs of s are [begin[s], begin[s+1])
  std::vector<Action> pair_action;    // per pair: its action
  std::vector<double> pair_reward;    // per pair: r(s,a)
  // Successors. Deterministic: outcome_next[k] is the successor of pair k and the other two are
  // empty. Otherwise the outcomes of pair k are [pair_outcome_begin[k], pair_outcome_begin[k+1]).
  bool deterministic = false;
  std::vector<int> pair_outcome_begin;  // pairs+1
  std::vector<double> outcome_prob;     // p(s'|s,a)
  std::vector<State> outcome_next;      // s'
};

// The Markov chain of a policy, for expectation backups (S&B eq. 4.5 in matrix form):
//   v(s) = r^π(s) + γ Σ_s' P^π(s,s') v(s'),   r^π(s) = Σ_a π(a|s) r(s,a),
// with one branch π(a|s)·p(s'|s,a) per action taken (π(a|s) > 0) and non-terminal successor
// (terminal successors are dropped: they add nothing).
struct PolicyChain {
  PolicyChain(const FiniteMdp& mdp, const TabularPolicy& policy);  // validates the policy

  int num_states() const { return static_cast<int>(state_begin.size()) - 1; }

  std::vector<int> state_begin;  // S+1: the branches of s are [begin[s], begin[s+1])
  std::vector<double> reward;    // r^π(s)
  std::vector<double> prob;      // π(a|s) p(s'|s,a)
  std::vector<State> next;       // s'
  long long num_backups = 0;     // state-action pairs with π(a|s) > 0: the backups of one sweep
};

// A policy chain renumbered in an in-place sweep order, for speed: position i holds state
// order[i], and each successor is given by its position, so an in-place sweep reads every array
// front to back, and the values it reads sit close together (on a grid swept backwards from the
// goal, in the neighbouring anti-diagonals). The branches of each state and their order are
// those of the PolicyChain, so a sweep does the same arithmetic and gives the same values as the
// plain in-place sweep of the chain in that order (tests/tabular/policy_evaluation_test.cpp).
struct OrderedChain {
  OrderedChain() = default;
  OrderedChain(const PolicyChain& chain, const std::vector<State>& order);

  int size() const { return static_cast<int>(state.size()); }

  std::vector<State> state;    // per position: its state (the sweep order)
  std::vector<int> row_begin;  // S+1: the branches of position i are [begin[i], begin[i+1])
  std::vector<double> reward;  // per position: r^π(state[i])
  std::vector<double> prob;    // π(a|s) p(s'|s,a)
  std::vector<int> next;       // the position of s'
};

// The states in the given order (see StateOrder), terminal states included.
std::vector<State> sweep_order(const FiniteMdp& mdp, StateOrder order);

// Boundaries b[0] = 0 < ... < b[parts] = S splitting [0, S) into `parts` contiguous ranges with
// about the same work each, measured by the row offsets `row_begin` (S+1 entries, as in the
// models above).
std::vector<int> split_rows(const std::vector<int>& row_begin, int parts);

}  // namespace rl::tabular
