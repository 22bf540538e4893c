// Point-based value iteration (Pineau, Gordon & Thrun 2003, "Point-based value iteration: an
// anytime algorithm for POMDPs"). Exact backups grow the set of α-vectors without bound; PBVI
// backs up only at a finite set B of beliefs, one vector per belief:
//
//   α^{a,o}_b = argmax_{g ∈ {g^{a,o}_α : α ∈ V}} g·b,    g^{a,o}_α(s) = Σ_s′ T(s′|s,a) Z(o|s′,a)
//   α(s′) α^a_b     = R(·,a) + γ Σ_o α^{a,o}_b backup(b) = argmax_a α^a_b · b
//
// and grows B between rounds of backups by stochastic simulation with explorative action: from
// each b ∈ B, simulate one step of every action (s ~ b, s′ ~ T, o ~ Z) and keep the successor
// b^a farthest from B in L1 distance, if it is not already in B.
//
// V starts at the blind lower bound min_{s,a} R(s,a) / (1 − γ), so every backup improves it and
// V stays a lower bound on V* at every belief.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "pomdp/alpha_vectors.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

struct PbviOptions {
  int expansions = 6;      // rounds of belief expansion, ≥ 0 (B doubles at most each round)
  int backups = 200;       // backups over B after each expansion (and before the first), ≥ 1
  double epsilon = 1e-7;   // a round stops early once no belief's value changes by more
  int max_beliefs = 1024;  // B stops growing at this size, ≥ 1
  std::uint64_t seed = 1;  // the expansion's simulations
};

struct PbviRound {
  int beliefs = 0;              // |B| in this round
  int vectors = 0;              // |V| after it (distinct vectors, at most |B|)
  int backups = 0;              // backups done in it
  double value_at_start = 0.0;  // V(b₀) after it
};

struct PbviResult {
  ValueFunction value;
  std::vector<Belief> beliefs;  // B
  std::vector<PbviRound> rounds;
};

// One point-based backup of V at every belief of B; returns the new vectors (one per belief,
// duplicates removed).
ValueFunction point_based_backup(const FinitePomdp& pomdp, const ValueFunction& v,
                                 const std::vector<Belief>& beliefs);

// Throws rl::InvalidOption for a bad option or γ = 1.
PbviResult pbvi(const FinitePomdp& pomdp, const PbviOptions& options = {},
                const std::function<void(const PbviRound&)>& observer = {});

}  // namespace rl::pomdp
