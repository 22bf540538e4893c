// A small dense linear program, solved by the simplex method (Dantzig's rule, then Bland's, which
// never cycles). Exact POMDP value iteration needs one LP per candidate α-vector to find a belief
// where it is the best (Lark's filter, pomdp/alpha_vectors.hpp): a handful of variables and at most
// a few hundred constraints, which a dense tableau handles well.
//
//   maximise cᵀx  subject to  A x ≤ b,  x ≥ 0,   with b ≥ 0
//
// b ≥ 0 makes x = 0 feasible, so the slack variables are the first basis and one phase suffices;
// the witness LP of pomdp/alpha_vectors.cpp is written in this form.
#pragma once

#include <Eigen/Core>

namespace rl::pomdp {

enum class LpStatus { optimal, unbounded };

struct LpResult {
  LpStatus status = LpStatus::optimal;
  Eigen::VectorXd x;   // an optimal vertex (when optimal)
  double value = 0.0;  // cᵀx
  int pivots = 0;
};

// Throws rl::InvalidModel if the sizes disagree or some b(i) < 0 or an entry is not finite.
LpResult maximize(const Eigen::VectorXd& c, const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace rl::pomdp
