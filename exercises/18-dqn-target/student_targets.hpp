// The student's targets as the targets of deep::Dqn (the DqnOptions::targets_function hook of
// deep/dqn.hpp), so that the toolkit's DQN trains with them. Nothing to edit here.
#pragma once

#include <stdexcept>

#include <fmt/format.h>

#include "deep/dqn.hpp"
#include "exercises/18-dqn-target/dqn_target.hpp"

namespace rl::exercises {

// The options with dqn_td_targets in place of the toolkit's targets (γ = options.gamma).
inline deep::DqnOptions with_student_targets(deep::DqnOptions options) {
  const double gamma = options.gamma;
  options.targets_function = [gamma](const deep::ReplayBatch& batch,
                                     const Eigen::MatrixXd& next_q_online,
                                     const Eigen::MatrixXd& next_q_target, Eigen::VectorXd& y) {
    y = dqn_td_targets(batch, next_q_online, next_q_target, gamma);
    if (y.size() != batch.size()) {
      throw std::length_error(fmt::format("dqn_td_targets returned {} targets for a batch of {}",
                                          y.size(), batch.size()));
    }
  };
  return options;
}

}  // namespace rl::exercises
