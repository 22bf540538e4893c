#include "deep/cartpole_model.hpp"

namespace rl::deep {

CartPoleModel::CartPoleModel(CartPoleOptions options) : options_(options) {
  const CartPole validate(options);  // throws rl::InvalidOption naming CartPoleOptions.<field>
}

Eigen::VectorXd CartPoleModel::model_state(const CartPole::State& s) {
  Eigen::VectorXd v(5);
  v << s[0], s[1], s[2], s[3], 1.0;
  return v;
}

ActionBox CartPoleModel::action_box() const {
  return {.low = Eigen::VectorXd::Constant(1, -1.0), .high = Eigen::VectorXd::Constant(1, 1.0)};
}

void CartPoleModel::step(const Eigen::Ref<const Eigen::MatrixXd>& states,
                         const Eigen::Ref<const Eigen::MatrixXd>& actions,
                         Eigen::Ref<Eigen::MatrixXd> next, Eigen::Ref<Eigen::VectorXd> rewards) {
  const CartPoleOptions& o = options_;
  for (Eigen::Index j = 0; j < states.cols(); ++j) {
    if (states(4, j) <= 0.0) {  // the episode has ended: nothing moves, nothing is earned
      next.col(j) = states.col(j);
      rewards(j) = 0.0;
      continue;
    }
    const CartPole::State s{states(0, j), states(1, j), states(2, j), states(3, j)};
    const CartPole::State s2 = CartPole::dynamics(s, discrete_action(actions(0, j)), o);
    const bool terminated = s2[0] < -o.x_threshold || s2[0] > o.x_threshold ||
                            s2[2] < -o.theta_threshold || s2[2] > o.theta_threshold;
    for (int i = 0; i < 4; ++i) next(i, j) = s2[static_cast<std::size_t>(i)];
    next(4, j) = terminated ? 0.0 : 1.0;
    rewards(j) = 1.0;
  }
}

}  // namespace rl::deep
