#include "deep/pendulum_model.hpp"

#include <algorithm>
#include <cmath>

namespace rl::deep {

PendulumModel::PendulumModel(PendulumOptions options) : options_(options) {
  const Pendulum validate(options);  // throws rl::InvalidOption naming PendulumOptions.<field>
}

ActionBox PendulumModel::action_box() const {
  return {.low = Eigen::VectorXd::Constant(1, -options_.max_torque),
          .high = Eigen::VectorXd::Constant(1, options_.max_torque)};
}

void PendulumModel::step(const Eigen::Ref<const Eigen::MatrixXd>& states,
                         const Eigen::Ref<const Eigen::MatrixXd>& actions,
                         Eigen::Ref<Eigen::MatrixXd> next, Eigen::Ref<Eigen::VectorXd> rewards) {
  const PendulumOptions& o = options_;
  const double gravity_term = 3.0 * o.gravity / (2.0 * o.length);
  const double torque_term = 3.0 / (o.mass * o.length * o.length);
  for (Eigen::Index j = 0; j < states.cols(); ++j) {
    const double theta = states(0, j);
    const double theta_dot = states(1, j);
    const double u = std::clamp(actions(0, j), -o.max_torque, o.max_torque);
    const double theta_n = Pendulum::normalize_angle(theta);
    rewards(j) = -(theta_n * theta_n + 0.1 * theta_dot * theta_dot + 0.001 * u * u);
    const double new_theta_dot =
        std::clamp(theta_dot + (gravity_term * std::sin(theta) + torque_term * u) * o.dt,
                   -o.max_speed, o.max_speed);
    next(0, j) = theta + new_theta_dot * o.dt;
    next(1, j) = new_theta_dot;
  }
}

}  // namespace rl::deep
