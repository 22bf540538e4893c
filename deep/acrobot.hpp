// Acrobot-v1 (Sutton 1996; Sutton & Barto §11.3 of the 1st edition; Gymnasium's acrobot.py).
//
// Two links hang from a fixed pivot; only the joint between them is actuated. The goal is to
// swing the tip above the pivot by one link length. State (θ1, θ2, θ̇1, θ̇2): θ1 is the angle of
// the first link from straight down, θ2 that of the second link relative to the first. Actions
// 0, 1, 2 apply torque −1, 0, +1 at the joint. The observation is
// (cos θ1, sin θ1, cos θ2, sin θ2, θ̇1, θ̇2).
//
// Dynamics: Gymnasium's default "book" variant (the equations of the book and of Sutton's Java
// code; the "nips" variant drops the −m2 l1 lc2 θ̇1² sin θ2 term), with g = 9.8, m = l = 1,
// lc = 0.5, I = 1 for both links:
//   d1 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos θ2) + I1 + I2,  d2 = m2 (lc2² + l1 lc2 cos θ2) +
//   I2 φ2 = m2 lc2 g cos(θ1 + θ2 − π/2) φ1 = −m2 l1 lc2 θ̇2² sin θ2 − 2 m2 l1 lc2 θ̇2 θ̇1 sin θ2 + (m1
//   lc1 + m2 l1) g cos(θ1 − π/2) + φ2 θ̈2 = (τ + d2/d1 φ1 − m2 l1 lc2 θ̇1² sin θ2 − φ2) / (m2 lc2² +
//   I2 − d2²/d1) θ̈1 = −(d2 θ̈2 + φ1) / d1
// integrated by ONE classical Runge-Kutta 4 step of dt = 0.2 s (Gymnasium's rk4 over [0, dt]),
// then θ1, θ2 wrapped to [−π, π] and θ̇1, θ̇2 clipped to ±4π, ±9π.
//
// Reward −1 per step and 0 on the step that terminates. Terminated when the tip's height above the
// pivot, −cos θ1 − cos(θ1 + θ2), exceeds 1; truncated after 500 steps. Reset: each of the four
// state components ~ U[−0.1, 0.1).
#pragma once

#include <array>
#include <span>
#include <string>

#include "deep/control_environment.hpp"

namespace rl::deep {

struct AcrobotOptions {
  double link_length_1 = 1.0;  // l1 (m), > 0 (l2 only affects drawing and the goal height)
  double link_length_2 = 1.0;
  double link_mass_1 = 1.0;  // m1, m2 (kg), > 0
  double link_mass_2 = 1.0;
  double link_com_pos_1 = 0.5;  // lc1, lc2: position of each link's centre of mass (m), > 0
  double link_com_pos_2 = 0.5;
  double link_moi = 1.0;  // moment of inertia of each link, > 0
  double gravity = 9.8;
  double dt = 0.2;                                  // the one RK4 step per env step (s), > 0
  double max_vel_1 = 4.0 * 3.14159265358979323846;  // |θ̇1| limit, > 0
  double max_vel_2 = 9.0 * 3.14159265358979323846;  // |θ̇2| limit, > 0
  double torque_noise_max = 0.0;  // ≥ 0: adds U[−noise, noise) to the torque (Gymnasium: 0)
  bool book_dynamics = true;      // false: the "nips" variant
  double reset_bound = 0.1;       // reset draws each state component from U[−bound, bound)
  int time_limit = 500;           // truncate after this many steps, ≥ 1
};

class Acrobot final : public ControlEnvironment {
 public:
  static constexpr int kObservationSize = 6;
  using State = std::array<double, 4>;  // (θ1, θ2, θ̇1, θ̇2)

  explicit Acrobot(AcrobotOptions options = {});  // throws rl::InvalidOption

  std::span<const double> reset(Rng& rng) override;
  ControlStep step(int action, Rng& rng) override;  // torque −1, 0, +1

  std::span<const double> observation() const override { return observation_; }
  int observation_size() const override { return kObservationSize; }
  double observation_low(int i) const override;  // (−1, −1, −1, −1, −4π, −9π)
  double observation_high(int i) const override;
  int num_actions() const override { return 3; }
  std::string action_name(int a) const override;  // "-1", "0", "+1"
  int time_limit() const override { return options_.time_limit; }
  int elapsed_steps() const override { return elapsed_; }
  bool episode_over() const override { return over_; }
  std::string name() const override { return "Acrobot-v1"; }
  std::string render(bool ascii) const override;

  const State& state() const { return state_; }
  void set_state(const State& state);  // starts an episode from `state` (elapsed_steps() = 0)
  const AcrobotOptions& options() const { return options_; }

  // The time derivative (θ̇1, θ̇2, θ̈1, θ̈2) of `state` under torque `torque`.
  static State derivatives(const State& state, double torque, const AcrobotOptions& options);
  // One RK4 step of dt, the wrap and the clip: the next state from `state` under `torque`.
  static State dynamics(const State& state, double torque, const AcrobotOptions& options);
  // Gymnasium's termination test quantity −cos θ1 − cos(θ1 + θ2): the tip's height above the
  // pivot for links of length 1 (the test ignores link_length_1/2, as Gymnasium's does).
  double tip_height() const;

 private:
  void update_observation();

  AcrobotOptions options_;
  State state_{};
  std::array<double, kObservationSize> observation_{};
  int elapsed_ = 0;
  bool over_ = true;
  int last_action_ = -1;
};

}  // namespace rl::deep
