#include "deep/mountain_car.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environments.hpp"
#include "deep/control_render.hpp"

namespace rl::deep {

namespace {

[[noreturn]] void bad_option(const char* option, double value, const std::string& allowed) {
  throw InvalidOption(std::string("MountainCarOptions.") + option + " = " + std::to_string(value) +
                      ": " + allowed);
}

}  // namespace

MountainCar::MountainCar(MountainCarOptions o) : options_(o) {
  if (!std::isfinite(o.force) || o.force <= 0.0) bad_option("force", o.force, "must be > 0");
  if (!std::isfinite(o.gravity) || o.gravity < 0.0) {
    bad_option("gravity", o.gravity, "must be >= 0");
  }
  if (!std::isfinite(o.max_speed) || o.max_speed <= 0.0) {
    bad_option("max_speed", o.max_speed, "must be > 0");
  }
  if (!std::isfinite(o.min_position) || !std::isfinite(o.max_position) ||
      !(o.min_position < o.goal_position && o.goal_position <= o.max_position)) {
    bad_option("goal_position", o.goal_position,
               "need min_position < goal_position <= max_position, all finite");
  }
  if (!std::isfinite(o.goal_velocity)) {
    bad_option("goal_velocity", o.goal_velocity, "must be finite");
  }
  if (!(o.reset_low >= o.min_position && o.reset_low < o.reset_high &&
        o.reset_high <= o.max_position)) {
    bad_option("reset_low", o.reset_low,
               "need min_position <= reset_low < reset_high <= max_position");
  }
  if (o.time_limit < 1) {
    bad_option("time_limit", o.time_limit, "must be >= 1");
  }
}

std::span<const double> MountainCar::reset(Rng& rng) {
  state_ = {options_.reset_low + (options_.reset_high - options_.reset_low) * uniform01(rng), 0.0};
  elapsed_ = 0;
  over_ = false;
  last_action_ = -1;
  return state_;
}

void MountainCar::set_state(const State& state) {
  if (!(state[0] >= options_.min_position && state[0] <= options_.max_position &&
        std::abs(state[1]) <= options_.max_speed)) {
    throw std::invalid_argument("MountainCar-v0: set_state(" + std::to_string(state[0]) + ", " +
                                std::to_string(state[1]) + "): position or velocity out of range");
  }
  state_ = state;
  elapsed_ = 0;
  over_ = false;
  last_action_ = -1;
}

MountainCar::State MountainCar::dynamics(const State& s, int action, const MountainCarOptions& o) {
  double x = s[0];
  double v = s[1];
  v += (action - 1) * o.force + std::cos(3.0 * x) * (-o.gravity);  // push and the hill's slope
  v = std::clamp(v, -o.max_speed, o.max_speed);
  x += v;
  x = std::clamp(x, o.min_position, o.max_position);
  if (x == o.min_position && v < 0.0) v = 0.0;  // the left wall stops the car
  return {x, v};
}

ControlStep MountainCar::step(int action, Rng& /*rng: the dynamics are deterministic*/) {
  detail::check_step("MountainCar-v0", over_, action, 3);
  state_ = dynamics(state_, action, options_);
  ++elapsed_;
  last_action_ = action;
  ControlStep out;
  out.observation = state_;
  out.reward = -1.0;
  out.terminated = state_[0] >= options_.goal_position && state_[1] >= options_.goal_velocity;
  out.truncated = elapsed_ >= options_.time_limit;
  over_ = out.terminated || out.truncated;
  return out;
}

double MountainCar::observation_low(int i) const {
  if (i == 0) return options_.min_position;
  if (i == 1) return -options_.max_speed;
  throw std::out_of_range("MountainCar-v0: observation index " + std::to_string(i) +
                          " is not in [0, 2)");
}

double MountainCar::observation_high(int i) const {
  if (i == 0) return options_.max_position;
  if (i == 1) return options_.max_speed;
  throw std::out_of_range("MountainCar-v0: observation index " + std::to_string(i) +
                          " is not in [0, 2)");
}

std::string MountainCar::action_name(int a) const {
  switch (a) {
    case 0:
      return "left";
    case 1:
      return "coast";
    case 2:
      return "right";
    default:
      throw std::out_of_range("MountainCar-v0: action " + std::to_string(a) + " is not in [0, 3)");
  }
}

double MountainCar::height(double x) {
  return std::sin(3.0 * x) * 0.45 + 0.55;
}

// The valley in profile, 81 columns for [min_position, max_position]; the car sits just above
// the curve, the flag marks the goal.
std::string MountainCar::render(bool ascii) const {
  constexpr int kCols = 81;
  constexpr int kHillRows = 11;
  const int rows = kHillRows + 3;  // status, a row above the highest point, the hill
  detail::TextCanvas canvas(rows, kCols);
  const double lo = options_.min_position;
  const double span = options_.max_position - lo;
  auto col_of = [&](double x) { return (x - lo) / span * (kCols - 1); };
  auto x_of = [&](int c) { return lo + span * c / (kCols - 1.0); };
  // Heights of the drawn range: [0.1, 1.0] for the default hill.
  double h_lo = 1e9, h_hi = -1e9;
  for (int c = 0; c < kCols; ++c) {
    h_lo = std::min(h_lo, height(x_of(c)));
    h_hi = std::max(h_hi, height(x_of(c)));
  }
  auto row_of = [&](double h) {
    return 2 + static_cast<int>(std::lround((h_hi - h) / (h_hi - h_lo) * (kHillRows - 1)));
  };
  for (int c = 0; c < kCols; ++c) {
    const int r = row_of(height(x_of(c)));
    const int left = row_of(height(x_of(std::max(0, c - 1))));
    const int right = row_of(height(x_of(std::min(kCols - 1, c + 1))));
    std::string_view glyph;
    if (right < r || left > r) {
      glyph = ascii ? "/" : "╱";  // rising to the right
    } else if (right > r || left < r) {
      glyph = ascii ? "\\" : "╲";
    } else {
      glyph = ascii ? "_" : "─";
    }
    canvas.put(r, c, glyph);
  }
  const int goal_c = static_cast<int>(std::lround(col_of(options_.goal_position)));
  canvas.put(row_of(height(options_.goal_position)) - 1, goal_c, ascii ? "F" : "⚑");
  // The car, and an arrow for its push.
  const int car_c = static_cast<int>(std::lround(col_of(state_[0])));
  const int car_r = row_of(height(state_[0])) - 1;
  canvas.put(car_r, car_c, ascii ? "O" : "●");
  if (last_action_ == 0) canvas.put(car_r, car_c - 1, ascii ? "<" : "◂");
  if (last_action_ == 2) canvas.put(car_r, car_c + 1, ascii ? ">" : "▸");

  std::string status = "step " + std::to_string(elapsed_) + "/" +
                       std::to_string(options_.time_limit) + "  position " +
                       detail::signed_fixed(state_[0], 3) + "  velocity " +
                       detail::signed_fixed(state_[1], 4);
  if (last_action_ >= 0) status += "  action " + action_name(last_action_);
  if (state_[0] >= options_.goal_position) status += "  (goal reached)";
  canvas.text(0, 0, status);
  return canvas.str();
}

// In the list of control environments (control_environments.hpp).
namespace {
const ControlEnvironmentRegistrar registrar{
    {.name = "MountainCar-v0",
     .make = [] { return std::unique_ptr<ControlEnvironment>(std::make_unique<MountainCar>()); },
     .order = 20}};
}  // namespace

}  // namespace rl::deep
