// Pendulum-v1 (Gymnasium's pendulum.py): swing a pendulum up and keep it upright.
//
// State (θ, θ̇): θ = 0 is upright, positive counterclockwise; the observation is
// (cos θ, sin θ, θ̇). One step with torque u (clipped to [−2, 2]):
//
//   reward = −(θ_n² + 0.1 θ̇² + 0.001 u²),   θ_n = θ normalised to [−π, π)   (of the OLD state)
//   θ̇ ← clip(θ̇ + (3g/(2l) sin θ + 3/(m l²) u)·dt, −8, 8);   θ ← θ + θ̇·dt   (the NEW θ̇)
//
// with g = 10, m = 1, l = 1, dt = 0.05. Never terminates; truncated after 200 steps. Reset:
// θ ~ U[−π, π), θ̇ ~ U[−1, 1). As in Gymnasium, θ itself is not wrapped (only the reward and the
// drawing normalise it; the observation goes through cos and sin).
//
// Two ways to act:
//   - step_continuous({u}): Pendulum-v1 proper, a torque in [−max_torque, max_torque];
//   - step(a): a discrete variant with num_torques evenly spaced levels from −max_torque to
//     +max_torque (torque(a)); the default 2 levels are the course notes' {−2, +2}, 3 gives
//     {−2, 0, 2}, 5 gives {−2, −1, 0, 1, 2}.
#pragma once

#include <array>
#include <span>
#include <string>

#include "deep/control_environment.hpp"

namespace rl::deep {

struct PendulumOptions {
  double gravity = 10.0;    // g, > 0
  double mass = 1.0;        // m, > 0
  double length = 1.0;      // l, > 0
  double dt = 0.05;         // > 0
  double max_speed = 8.0;   // |θ̇| limit, > 0
  double max_torque = 2.0;  // |u| limit, > 0
  int num_torques = 2;      // discrete levels for step(int), in [2, 1001]
  int time_limit = 200;     // truncate after this many steps, ≥ 1
};

class Pendulum final : public ControlEnvironment {
 public:
  static constexpr int kObservationSize = 3;
  using State = std::array<double, 2>;  // (θ, θ̇)

  explicit Pendulum(PendulumOptions options = {});  // throws rl::InvalidOption

  std::span<const double> reset(Rng& rng) override;
  ControlStep step(int action, Rng& rng) override;                                 // torque(action)
  ControlStep step_continuous(std::span<const double> action, Rng& rng) override;  // {u}
  ControlStep step_torque(double torque);  // the same as step_continuous({torque})

  std::span<const double> observation() const override { return observation_; }
  int observation_size() const override { return kObservationSize; }
  double observation_low(int i) const override;  // (−1, −1, −8)
  double observation_high(int i) const override;
  int num_actions() const override { return options_.num_torques; }
  std::string action_name(int a) const override;  // the torque, e.g. "-2.00"
  int action_size() const override { return 1; }
  double action_low(int i) const override;  // −max_torque
  double action_high(int i) const override;
  int time_limit() const override { return options_.time_limit; }
  int elapsed_steps() const override { return elapsed_; }
  bool episode_over() const override { return over_; }
  std::string name() const override { return "Pendulum-v1"; }
  std::string render(bool ascii) const override;

  double torque(int action) const;  // level `action` of the discrete variant
  const State& state() const { return state_; }
  void set_state(const State& state);  // starts an episode from `state` (elapsed_steps() = 0)
  const PendulumOptions& options() const { return options_; }

  // θ normalised to [−π, π): ((θ + π) mod 2π) − π, as Gymnasium's angle_normalize.
  static double normalize_angle(double theta);

 private:
  void update_observation();

  PendulumOptions options_;
  State state_{};
  std::array<double, kObservationSize> observation_{};
  int elapsed_ = 0;
  bool over_ = true;
  double last_torque_ = 0.0;
  bool has_acted_ = false;
};

}  // namespace rl::deep
