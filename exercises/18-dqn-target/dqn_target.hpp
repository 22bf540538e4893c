// Exercise 18: the TD targets of DQN, computed with the target network (Mnih et al. 2015,
// "Human-level control through deep reinforcement learning", Algorithm 1).
#pragma once

#include <Eigen/Core>

#include "deep/replay_buffer.hpp"

namespace rl::exercises {

// The targets of a mini-batch of B transitions (s_j, a_j, r_j, s′_j), one entry per sample:
//   y_j = r_j + γ (1 − terminated_j) max_a′ Q(s′_j, a′; θ⁻)
// batch.rewards(j) is r_j and batch.terminated(j) is 1.0 if s′_j is terminal (else 0.0);
// batch.truncated(j) is 1.0 if a time limit ended the episode at s′_j, which is NOT a terminal
// state. next_q_target (A×B, column j) holds Q(s′_j, ·; θ⁻) of the target network and
// next_q_online (A×B) Q(s′_j, ·; θ) of the online network, which DQN's target does not use.
Eigen::VectorXd dqn_td_targets(const deep::ReplayBatch& batch, const Eigen::MatrixXd& next_q_online,
                               const Eigen::MatrixXd& next_q_target, double gamma);

}  // namespace rl::exercises
