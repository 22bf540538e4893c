// Exercise 18: write the function of dqn_target.hpp. README.md says what it does;
// `exercise check 18` tells you how far you are.
#include "exercises/18-dqn-target/dqn_target.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

Eigen::VectorXd dqn_td_targets(const deep::ReplayBatch& batch, const Eigen::MatrixXd& next_q_online,
                               const Eigen::MatrixXd& next_q_target, double gamma) {
  // TODO: y_j = r_j + γ (1 − terminated_j) max_a′ Q(s′_j, a′; θ⁻) for every sample j.
  RL_EXERCISE_TODO("18-dqn-target", "dqn_td_targets", batch, next_q_online, next_q_target, gamma);
}

}  // namespace rl::exercises
