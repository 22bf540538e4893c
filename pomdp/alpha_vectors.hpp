// α-vectors: the value function of a POMDP over beliefs is piecewise linear and convex (Sondik
// 1971; Kaelbling, Littman & Cassandra 1998, §4), the upper envelope of a finite set of vectors:
//
//   V(b) = max_α  α · b,       each α tagged with the action its conditional plan starts with.
//
// Pruning keeps only the vectors that are the maximum somewhere in the belief simplex:
// point-wise dominance first (β ≥ α everywhere), then Lark's filter (White 1991), which asks a
// linear program for a witness belief b where α beats every vector kept so far by δ > 0:
//
//   maximise δ   subject to   (α − β) · b ≥ δ  for every kept β,   Σ_s b(s) = 1,  b ≥ 0.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

struct AlphaVector {
  Eigen::VectorXd alpha;  // one value per state
  Action action = -1;     // the first action of the plan it values (−1: none, the horizon-0 zero)
};

struct ValueFunction {
  std::vector<AlphaVector> vectors;

  int size() const { return static_cast<int>(vectors.size()); }
  // max_α α·b, and the index of the maximising vector (the first of equals).
  double value(const Belief& b) const;
  int best(const Belief& b) const;
  Action action(const Belief& b) const { return vectors[static_cast<std::size_t>(best(b))].action; }
};

// g^{a,o}_α(s) = Σ_s′ T(s′|s,a) Z(o|s′,a) α(s′): the value of α one step back, through (a, o).
Eigen::VectorXd back_project(const FinitePomdp& pomdp, const Eigen::VectorXd& alpha, Action a,
                             Observation o);

// The witness LP: the belief where α most exceeds the upper envelope of `others`, and by how much
// (δ = max_b [α·b − max_β β·b], negative when α is below the envelope everywhere). With `others`
// empty, δ = +∞ and the witness is the vertex where α is largest.
struct Witness {
  double delta = 0.0;
  Belief belief;
};
Witness find_witness(const Eigen::VectorXd& alpha, const std::vector<AlphaVector>& others);

struct PruneStats {
  int candidates = 0;  // vectors given
  int dominated = 0;   // removed by point-wise dominance (or as duplicates)
  int filtered = 0;    // removed by Lark's filter
  int lps = 0;         // witness LPs solved
};

// Removes vectors β-dominated point-wise (β ≥ α in every state, duplicates included).
std::vector<AlphaVector> prune_dominated(std::vector<AlphaVector> vectors,
                                         PruneStats* stats = nullptr);
// Point-wise dominance, then Lark's filter: the result holds only vectors that are the strict
// maximum (by more than `tolerance`) at some belief. The order of the result is deterministic.
std::vector<AlphaVector> prune(std::vector<AlphaVector> vectors, double tolerance = 1e-9,
                               PruneStats* stats = nullptr);

// sup_b |V(b) − W(b)| over the whole belief simplex, by witness LPs.
double max_difference(const ValueFunction& v, const ValueFunction& w);

// The upper envelope of V along the segment b(t) = (1 − t)·from + t·to, t in [0, 1]: the pieces
// in order, each with the action of the maximising vectors there (consecutive vectors with the
// same action make one piece; `vector` is the first of them). On a two-state problem with
// from = (0, 1) and to = (1, 0), t is b(s₀) and the pieces are the policy's regions.
struct EnvelopePiece {
  double begin = 0.0;
  double end = 0.0;
  int vector = -1;
  Action action = -1;
};
std::vector<EnvelopePiece> envelope_on_segment(const ValueFunction& v, const Belief& from,
                                               const Belief& to);

}  // namespace rl::pomdp
