// Exact value iteration for POMDPs over α-vectors (Sondik 1971; Monahan 1982), with incremental
// pruning (Cassandra, Littman & Zhang 1997, "Incremental Pruning: a simple, fast, exact method
// for partially observable Markov decision processes").
//
// One step of the horizon, from V (the value with t − 1 steps to go) to V′:
//
//   Γ^{a,o} = { R(·,a)/|O| + γ g^{a,o}_α : α ∈ V },   g^{a,o}_α(s) = Σ_s′ T(s′|s,a) Z(o|s′,a) α(s′)
//   Γ^a     = prune( … prune( prune(Γ^{a,o₁} ⊕ Γ^{a,o₂}) ⊕ Γ^{a,o₃} ) … ⊕ Γ^{a,o_|O|} )
//   V′      = prune( ∪_a Γ^a )
//
// where A ⊕ B = { α + β : α ∈ A, β ∈ B } (the cross-sum: one choice of future plan for each
// observation) and prune keeps only the vectors that are the maximum at some belief
// (pomdp/alpha_vectors.hpp). V₀ = {0}, so V₁ = { R(·,a) }.
//
// Infinite horizon: repeat until sup_b |V′(b) − V(b)| ≤ epsilon (measured exactly by witness LPs).
// The number of vectors can grow exponentially with the horizon on larger problems; max_vectors
// stops the iteration with `exploded` set rather than run out of memory.
#pragma once

#include <functional>
#include <vector>

#include "pomdp/alpha_vectors.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

struct ExactValueIterationOptions {
  int horizon = 1000;     // at most this many backups, ≥ 0
  double epsilon = 1e-6;  // stop once sup |V′ − V| ≤ epsilon (0: run the whole horizon)
  double prune_tolerance = 1e-9;  // a vector must win by more than this somewhere, > 0
  int max_vectors = 100000;       // stop if a cross-sum would hold more candidates, ≥ 1
  bool keep_history = false;      // keep V_t of every horizon t (for the lesson's plots)
};

struct ExactSweepInfo {
  int horizon = 0;          // t: V_t was just computed
  int vectors = 0;          // |V_t|
  int candidates = 0;       // vectors pruning was given in this backup
  int lps = 0;              // witness LPs solved
  double difference = 0.0;  // sup_b |V_t(b) − V_{t−1}(b)|
};

struct ExactValueIterationResult {
  ValueFunction value;                 // V_t of the last horizon computed
  std::vector<ValueFunction> history;  // V_0 … V_t with keep_history (V_0 = {0})
  int horizon = 0;                     // t
  double difference = 0.0;             // the last sup |V_t − V_{t−1}|
  bool converged = false;              // difference ≤ epsilon
  bool exploded = false;               // stopped by max_vectors
};

// V_t from V_{t−1}: one exact backup with incremental pruning.
ValueFunction exact_backup(const FinitePomdp& pomdp, const ValueFunction& previous,
                           double prune_tolerance = 1e-9, ExactSweepInfo* info = nullptr,
                           int max_vectors = 100000);

// Throws rl::InvalidOption for a bad option; γ = 1 needs a finite horizon (epsilon = 0).
ExactValueIterationResult exact_value_iteration(
    const FinitePomdp& pomdp, const ExactValueIterationOptions& options = {},
    const std::function<void(const ExactSweepInfo&)>& observer = {});

}  // namespace rl::pomdp
