// The most-likely-state heuristic (Nourbakhsh, Powers & Birchfield 1995; Cassandra, Kaelbling &
// Kurien 1996, "Acting under uncertainty: discrete Bayesian models for mobile-robot navigation"):
// plan as if the state with the largest belief were the true one,
//
//   s* = argmax_s b(s),     a(b) = argmax_a Q_MDP(s*, a).
//
// Cheaper than QMDP and blinder: it ignores everything but the top of the belief, so with two
// equally likely states it commits to one of them (the first, here).
#pragma once

#include <Eigen/Core>

#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

class MostLikelyState {
 public:
  // q: Q_MDP of the underlying MDP (pomdp/qmdp.hpp), S×A.
  explicit MostLikelyState(Eigen::MatrixXd q);
  State most_likely(const Belief& b) const;  // the first state of largest belief
  Action act(const Belief& b) const;         // argmax_a Q_MDP(s*, a), the first of equals
  const Eigen::MatrixXd& q() const { return q_; }

 private:
  Eigen::MatrixXd q_;
};

}  // namespace rl::pomdp
