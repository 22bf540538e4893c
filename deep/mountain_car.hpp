// MountainCar-v0 (Moore 1990; Sutton & Barto Example 10.1; Gymnasium's mountain_car.py).
//
// An under-powered car in a valley must rock back and forth to reach the flag on the right hill.
// State = observation = (x, v): position in [−1.2, 0.6], velocity in [−0.07, 0.07]. Actions
// 0 = accelerate left, 1 = coast, 2 = accelerate right. One step:
//
//   v ← clip(v + (a − 1)·0.001 − 0.0025·cos(3x), −0.07, 0.07)
//   x ← clip(x + v, −1.2, 0.6);   if x = −1.2 and v < 0 then v ← 0   (the inelastic left wall)
//
// Reward −1 on every step. Terminated when x ≥ 0.5 (and v ≥ goal_velocity = 0); truncated after
// 200 steps. Reset: x ~ U[−0.6, −0.4), v = 0. The hill's height is sin(3x)·0.45 + 0.55 (only used
// for drawing). Gymnasium keeps the state in float64 and returns float32; here everything is
// double.
#pragma once

#include <array>
#include <span>
#include <string>

#include "deep/control_environment.hpp"

namespace rl::deep {

struct MountainCarOptions {
  double force = 0.001;        // acceleration per unit of (a − 1), > 0
  double gravity = 0.0025;     // the cos(3x) term's coefficient, ≥ 0
  double min_position = -1.2;  // left wall; min_position < goal_position ≤ max_position
  double max_position = 0.6;
  double max_speed = 0.07;  // |v| limit, > 0
  double goal_position = 0.5;
  double goal_velocity = 0.0;  // terminate only with v ≥ this (Gymnasium's default 0)
  double reset_low = -0.6;     // reset x ~ U[reset_low, reset_high), inside the positions
  double reset_high = -0.4;
  int time_limit = 200;  // truncate after this many steps, ≥ 1
};

class MountainCar final : public ControlEnvironment {
 public:
  static constexpr int kObservationSize = 2;
  using State = std::array<double, kObservationSize>;  // (x, v)

  explicit MountainCar(MountainCarOptions options = {});  // throws rl::InvalidOption

  std::span<const double> reset(Rng& rng) override;
  ControlStep step(int action, Rng& rng) override;  // 0 = left, 1 = coast, 2 = right

  std::span<const double> observation() const override { return state_; }
  int observation_size() const override { return kObservationSize; }
  double observation_low(int i) const override;   // (−1.2, −0.07)
  double observation_high(int i) const override;  // (0.6, 0.07)
  int num_actions() const override { return 3; }
  std::string action_name(int a) const override;  // "left", "coast", "right"
  int time_limit() const override { return options_.time_limit; }
  int elapsed_steps() const override { return elapsed_; }
  bool episode_over() const override { return over_; }
  std::string name() const override { return "MountainCar-v0"; }
  std::string render(bool ascii) const override;

  const State& state() const { return state_; }
  // Starts an episode from a given state (elapsed_steps() = 0); x and v must be in range.
  void set_state(const State& state);
  const MountainCarOptions& options() const { return options_; }

  // One step of the dynamics from `state`, without any bookkeeping.
  static State dynamics(const State& state, int action, const MountainCarOptions& options);
  // The height of the hill at x: sin(3x)·0.45 + 0.55.
  static double height(double x);

 private:
  MountainCarOptions options_;
  State state_{};
  int elapsed_ = 0;
  bool over_ = true;
  int last_action_ = -1;  // for render(); −1 before the first step
};

}  // namespace rl::deep
