// Exercise 18, solved the way the toolkit does it: rl::deep::dqn_targets (deep/dqn.cpp), with
// the discount γ of one-step transitions (the toolkit reads it from batch.discounts, which holds
// γ^k for the n-step returns of deep/n_step.hpp).
#include "exercises/18-dqn-target/dqn_target.hpp"

namespace rl::exercises {

Eigen::VectorXd dqn_td_targets(const deep::ReplayBatch& batch,
                               const Eigen::MatrixXd& /*next_q_online*/,
                               const Eigen::MatrixXd& next_q_target, double gamma) {
  Eigen::VectorXd y(batch.size());
  for (int j = 0; j < batch.size(); ++j) {
    const double bootstrap = next_q_target.col(j).maxCoeff();  // max_a Q(s′, a; θ⁻)
    // y = r + γ (1 − terminated) · bootstrap: truncation does not stop the bootstrap.
    y(j) = batch.rewards(j) + gamma * (1.0 - batch.terminated(j)) * bootstrap;
  }
  return y;
}

}  // namespace rl::exercises
