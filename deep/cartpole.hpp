// CartPole-v1 (Barto, Sutton & Anderson 1983; Gymnasium's classic_control/cartpole.py).
//
// A pole hinged on a cart that moves on a frictionless track. State = observation =
// (x, ẋ, θ, θ̇): cart position (m), cart velocity (m/s), pole angle from upright (rad, positive
// leaning right), pole angular velocity (rad/s). Action 0 pushes left with force −F, action 1
// pushes right with +F. The dynamics (Florian 2007, as Gymnasium), with M = masscart,
// m = masspole, l = half the pole length:
//
//   temp = (F + m l θ̇² sin θ) / (M + m)
//   θ̈ = (g sin θ − cos θ · temp) / (l (4/3 − m cos²θ / (M + m)))
//   ẍ = temp − m l θ̈ cos θ / (M + m)
//
// integrated by explicit Euler with τ = 0.02 s, positions first, from the OLD velocities:
//   x += τ ẋ;  ẋ += τ ẍ;  θ += τ θ̇;  θ̇ += τ θ̈.
//
// Reward +1 on every step, including the one that terminates. Terminated when |x| > 2.4 or
// |θ| > 12° (12·2π/360 = 0.20944 rad), after the update; truncated after 500 steps. Reset draws
// each of the four components uniformly from [−0.05, 0.05). Constants from PROBLEMS.md: from
// (0,0,0,0), action 1 gives (0, 0.195122, 0, −0.292683). Gymnasium keeps the state in float64
// and returns a float32 copy; here everything is double.
#pragma once

#include <array>
#include <span>
#include <string>

#include "deep/control_environment.hpp"

namespace rl::deep {

struct CartPoleOptions {
  double gravity = 9.8;      // g (m/s²), finite and > 0
  double masscart = 1.0;     // M (kg), > 0
  double masspole = 0.1;     // m (kg), > 0
  double length = 0.5;       // l, HALF the pole's length (m), > 0
  double force_mag = 10.0;   // F (N), > 0
  double tau = 0.02;         // Euler time step (s), > 0
  double x_threshold = 2.4;  // terminate when |x| > this, > 0
  double theta_threshold = 12.0 * 2.0 * 3.14159265358979323846 / 360.0;  // |θ| limit, in (0, π)
  double reset_bound = 0.05;  // reset draws each component from U[−bound, bound), in [0, 1]
  int time_limit = 500;       // truncate after this many steps, ≥ 1
};

class CartPole final : public ControlEnvironment {
 public:
  static constexpr int kObservationSize = 4;
  using State = std::array<double, kObservationSize>;  // (x, ẋ, θ, θ̇)

  explicit CartPole(CartPoleOptions options = {});  // throws rl::InvalidOption

  std::span<const double> reset(Rng& rng) override;
  ControlStep step(int action, Rng& rng) override;  // action 0 = push left, 1 = push right

  std::span<const double> observation() const override { return state_; }
  int observation_size() const override { return kObservationSize; }
  double observation_low(int i) const override;  // Gymnasium: (−4.8, −inf, −0.418879, −inf)
  double observation_high(int i) const override;
  int num_actions() const override { return 2; }
  std::string action_name(int a) const override;  // "left", "right"
  int time_limit() const override { return options_.time_limit; }
  int elapsed_steps() const override { return elapsed_; }
  bool episode_over() const override { return over_; }
  std::string name() const override { return "CartPole-v1"; }
  std::string render(bool ascii) const override;

  // The state (equal to the observation).
  const State& state() const { return state_; }
  // Starts an episode from a given state (elapsed_steps() = 0), for tests and demonstrations.
  void set_state(const State& state);
  const CartPoleOptions& options() const { return options_; }

  // One Euler step of the dynamics from `state` with action 0/1, without any bookkeeping.
  static State dynamics(const State& state, int action, const CartPoleOptions& options);

 private:
  CartPoleOptions options_;
  State state_{};
  int elapsed_ = 0;
  bool over_ = true;
};

}  // namespace rl::deep
