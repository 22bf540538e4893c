// Pendulum-v1's own dynamics as a batched model for planning (deep/mpc_model.hpp): the equations of
// deep/pendulum.hpp, stepped for a whole population of states at once.
//
// State (θ, θ̇) (a column of the batch), action u (clipped to [−max_torque, max_torque] as the
// environment does):
//   r  = −(θ_n² + 0.1 θ̇² + 0.001 u²),   θ_n = θ normalised to [−π, π)   (of the OLD state)
//   θ̇′ = clip(θ̇ + (3g/(2l) sin θ + 3/(m l²) u)·dt, −max_speed, max_speed);   θ′ = θ + θ̇′ dt
// A test holds every column equal to Pendulum::step_torque from the same state.
#pragma once

#include <Eigen/Core>

#include "deep/mpc_model.hpp"
#include "deep/pendulum.hpp"

namespace rl::deep {

class PendulumModel final : public BatchModel {
 public:
  explicit PendulumModel(PendulumOptions options = {});  // validated as Pendulum's

  int state_size() const override { return 2; }
  int action_size() const override { return 1; }
  void step(const Eigen::Ref<const Eigen::MatrixXd>& states,
            const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::Ref<Eigen::MatrixXd> next,
            Eigen::Ref<Eigen::VectorXd> rewards) override;

  const PendulumOptions& options() const { return options_; }
  ActionBox action_box() const;  // [−max_torque, max_torque]

 private:
  PendulumOptions options_;
};

}  // namespace rl::deep
