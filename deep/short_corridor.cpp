#include "deep/short_corridor.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"

namespace rl::deep {

State ShortCorridor::reset(Rng& /*rng*/) {
  state_ = kStart;
  return state_;
}

State ShortCorridor::next_state(State s, Action a) {
  if (a != kRight && a != kLeft) {
    throw std::out_of_range(
        fmt::format("ShortCorridor: action {} is not 0 (right) or 1 (left)", a));
  }
  if (s < 0 || s >= kGoal) {
    throw std::out_of_range(fmt::format("ShortCorridor: state {} is not 0, 1 or 2", s));
  }
  const bool moves_right = (s == 1) ? (a == kLeft) : (a == kRight);  // state 1 is switched
  if (moves_right) return s + 1;
  return s == 0 ? 0 : s - 1;  // left in state 0 bumps into the wall
}

rl::mdp::StepResult ShortCorridor::step(Action action, Rng& /*rng*/) {
  if (state_ == kGoal) {
    throw std::logic_error("ShortCorridor: step() after the episode ended (call reset())");
  }
  state_ = next_state(state_, action);
  return {.next = state_, .reward = -1.0, .terminated = state_ == kGoal, .truncated = false};
}

std::span<const Action> ShortCorridor::legal_actions(State /*s*/) const {
  return kActions;
}

std::string ShortCorridor::state_name(State s) const {
  switch (s) {
    case 0:
      return "0";
    case 1:
      return "1 (switched)";
    case 2:
      return "2";
    case kGoal:
      return "G";
    default:
      return Environment::state_name(s);
  }
}

std::string ShortCorridor::action_name(Action a) const {
  if (a == kRight) return "right";
  if (a == kLeft) return "left";
  return Environment::action_name(a);
}

namespace {
void check_probability(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw InvalidOption(fmt::format(
        "short corridor: p = pi(right) must be in (0, 1) (the goal is never reached at 0 or 1), "
        "got {}",
        p));
  }
}
}  // namespace

std::array<double, 3> short_corridor_values(double p) {
  check_probability(p);
  const double q = 1.0 - p;
  const double v1 = -(3.0 - p) / (p * q);
  return {v1 - 1.0 / p, v1, -3.0 / p};  // v0 = v1 − 1/p (from v0's equation), v2 = −3/p
}

double short_corridor_start_value(double p) {
  check_probability(p);
  return (2.0 * p - 4.0) / (p * (1.0 - p));
}

double short_corridor_optimal_probability() {
  // v0 = N/D with N = 2p − 4, D = p − p²; dv0/dp = (N′D − N D′)/D² has the sign of
  // N′D − N D′ = 2(p − p²) − (2p − 4)(1 − 2p): positive near 0 (4), negative at 1 (−2).
  auto slope_sign = [](double p) { return 2.0 * (p - p * p) - (2.0 * p - 4.0) * (1.0 - 2.0 * p); };
  double lo = 0.0, hi = 1.0;
  while (true) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) return mid;  // no double left between lo and hi
    (slope_sign(mid) > 0.0 ? lo : hi) = mid;
  }
}

}  // namespace rl::deep
