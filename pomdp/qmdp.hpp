// QMDP (Littman, Cassandra & Kaelbling 1995, "Learning policies for partially observable
// environments: scaling up"): solve the fully observed MDP underneath, then act as if the state
// will be known after this one step:
//
//   Q_MDP(s,a) = R(s,a) + γ Σ_s′ T(s′|s,a) V_MDP(s′)        (value iteration on the MDP)
//   a(b) = argmax_a Σ_s b(s) Q_MDP(s,a),     V_QMDP(b) = max_a Σ_s b(s) Q_MDP(s,a)
//
// Its value is an upper bound on the POMDP's (V_QMDP ≥ V*): it values every plan as if the
// uncertainty were about to vanish for free, so it never takes an action only to gather
// information. Each column of Q_MDP is an α-vector, so V_QMDP is a ValueFunction of |A| vectors.
#pragma once

#include <Eigen/Core>

#include "pomdp/alpha_vectors.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

struct QmdpOptions {
  double theta = 1e-10;  // value iteration's stopping threshold on the MDP, > 0
};

struct QmdpSolution {
  Eigen::MatrixXd q;    // Q_MDP, S×A
  ValueFunction value;  // one α-vector Q_MDP(·,a) per action
  int sweeps = 0;       // of value iteration on the underlying MDP
};

// Throws rl::InvalidOption for γ = 1 (the MDP's values need not be finite) or a bad theta.
QmdpSolution qmdp(const FinitePomdp& pomdp, const QmdpOptions& options = {});

}  // namespace rl::pomdp
