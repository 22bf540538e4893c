// CartPole-v1's own dynamics as a batched model for planning (deep/mpc_model.hpp).
//
// CartPole's actions are discrete (push left or right); a planner searches over a continuous
// number a ∈ [−1, 1] per step, and the model pushes right when a > 0 and left otherwise. The state
// is (x, ẋ, θ, θ̇, alive): the first four as in deep/cartpole.hpp, stepped by
// CartPole::dynamics (the environment's own Euler step), and alive = 1 until the episode would
// have terminated (|x| > x_threshold or |θ| > theta_threshold after a step), 0 from then on. The
// reward is +1 for every step taken alive (the terminating one included, as in Gymnasium); a
// column that is no longer alive keeps its state and earns 0, so a sequence scores the number of
// steps the pole stays up. A test holds every column equal to CartPole::step.
#pragma once

#include <Eigen/Core>

#include "deep/cartpole.hpp"
#include "deep/mpc_model.hpp"

namespace rl::deep {

class CartPoleModel final : public BatchModel {
 public:
  explicit CartPoleModel(CartPoleOptions options = {});  // validated as CartPole's

  int state_size() const override { return 5; }
  int action_size() const override { return 1; }
  void step(const Eigen::Ref<const Eigen::MatrixXd>& states,
            const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::Ref<Eigen::MatrixXd> next,
            Eigen::Ref<Eigen::VectorXd> rewards) override;

  // The discrete action a continuous one stands for: 1 (right) if a > 0, else 0 (left).
  static int discrete_action(double a) { return a > 0.0 ? 1 : 0; }
  // The model state of an environment state: (x, ẋ, θ, θ̇, 1).
  static Eigen::VectorXd model_state(const CartPole::State& state);
  ActionBox action_box() const;  // [−1, 1]
  const CartPoleOptions& options() const { return options_; }

 private:
  CartPoleOptions options_;
};

}  // namespace rl::deep
