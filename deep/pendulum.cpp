#include "deep/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environments.hpp"
#include "deep/control_render.hpp"

namespace rl::deep {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require_positive(double value, const char* option) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidOption(std::string("PendulumOptions.") + option + " = " + std::to_string(value) +
                        ": must be finite and > 0");
  }
}

}  // namespace

Pendulum::Pendulum(PendulumOptions o) : options_(o) {
  require_positive(o.gravity, "gravity");
  require_positive(o.mass, "mass");
  require_positive(o.length, "length");
  require_positive(o.dt, "dt");
  require_positive(o.max_speed, "max_speed");
  require_positive(o.max_torque, "max_torque");
  if (o.num_torques < 2 || o.num_torques > 1001) {
    throw InvalidOption("PendulumOptions.num_torques = " + std::to_string(o.num_torques) +
                        ": must be in [2, 1001]");
  }
  if (o.time_limit < 1) {
    throw InvalidOption("PendulumOptions.time_limit = " + std::to_string(o.time_limit) +
                        ": must be >= 1");
  }
}

double Pendulum::normalize_angle(double theta) {
  // Python's % has the sign of the divisor: the result of the mod is in [0, 2π).
  double m = std::fmod(theta + kPi, 2.0 * kPi);
  if (m < 0.0) m += 2.0 * kPi;
  return m - kPi;
}

void Pendulum::update_observation() {
  observation_ = {std::cos(state_[0]), std::sin(state_[0]), state_[1]};
}

std::span<const double> Pendulum::reset(Rng& rng) {
  state_ = {-kPi + 2.0 * kPi * uniform01(rng), -1.0 + 2.0 * uniform01(rng)};
  update_observation();
  elapsed_ = 0;
  over_ = false;
  has_acted_ = false;
  last_torque_ = 0.0;
  return observation_;
}

void Pendulum::set_state(const State& state) {
  state_ = state;
  update_observation();
  elapsed_ = 0;
  over_ = false;
  has_acted_ = false;
  last_torque_ = 0.0;
}

double Pendulum::torque(int action) const {
  if (action < 0 || action >= options_.num_torques) {
    throw std::out_of_range("Pendulum-v1: action " + std::to_string(action) + " is not in [0, " +
                            std::to_string(options_.num_torques) + ")");
  }
  const double t = static_cast<double>(action) / (options_.num_torques - 1);
  return options_.max_torque * (2.0 * t - 1.0);
}

ControlStep Pendulum::step_torque(double u) {
  if (over_) {
    throw std::logic_error(
        "Pendulum-v1: step() before reset() or after the episode ended; "
        "call reset()");
  }
  if (std::isnan(u)) throw std::invalid_argument("Pendulum-v1: the torque is NaN");
  const PendulumOptions& o = options_;
  const double theta = state_[0];
  const double theta_dot = state_[1];
  u = std::clamp(u, -o.max_torque, o.max_torque);
  const double theta_n = normalize_angle(theta);
  const double cost = theta_n * theta_n + 0.1 * theta_dot * theta_dot + 0.001 * u * u;
  double new_theta_dot = theta_dot + (3.0 * o.gravity / (2.0 * o.length) * std::sin(theta) +
                                      3.0 / (o.mass * o.length * o.length) * u) *
                                         o.dt;
  new_theta_dot = std::clamp(new_theta_dot, -o.max_speed, o.max_speed);
  state_ = {theta + new_theta_dot * o.dt, new_theta_dot};  // semi-implicit: the new θ̇ moves θ
  update_observation();
  ++elapsed_;
  last_torque_ = u;
  has_acted_ = true;
  ControlStep out;
  out.observation = observation_;
  out.reward = -cost;
  out.terminated = false;
  out.truncated = elapsed_ >= o.time_limit;
  over_ = out.truncated;
  return out;
}

ControlStep Pendulum::step(int action, Rng& /*rng*/) {
  detail::check_step("Pendulum-v1", over_, action, options_.num_torques);
  return step_torque(torque(action));
}

ControlStep Pendulum::step_continuous(std::span<const double> action, Rng& /*rng*/) {
  detail::check_continuous_step("Pendulum-v1", over_, action.size(), 1, action.data());
  return step_torque(action[0]);
}

double Pendulum::observation_low(int i) const {
  return -observation_high(i);
}

double Pendulum::observation_high(int i) const {
  if (i == 0 || i == 1) return 1.0;
  if (i == 2) return options_.max_speed;
  throw std::out_of_range("Pendulum-v1: observation index " + std::to_string(i) +
                          " is not in [0, 3)");
}

double Pendulum::action_low(int i) const {
  return -action_high(i);
}

double Pendulum::action_high(int i) const {
  if (i == 0) return options_.max_torque;
  throw std::out_of_range("Pendulum-v1: action component " + std::to_string(i) +
                          " is not in [0, 1)");
}

std::string Pendulum::action_name(int a) const {
  return detail::signed_fixed(torque(a), 2);
}

// The pendulum in a circle of radius 1: 7 rows and 14 columns per unit; the rod from the pivot to
// the bob at (−sin θ, cos θ) (Gymnasium's drawing: θ = 0 up, positive counterclockwise).
std::string Pendulum::render(bool ascii) const {
  constexpr int kRadiusRows = 7;
  constexpr int kRadiusCols = 14;
  const int rows = 2 * kRadiusRows + 4;  // status line, "0", the circle, "180"
  detail::TextCanvas canvas(rows, 96);
  const double pivot_r = 2 + kRadiusRows + 0.0;
  const double pivot_c = kRadiusCols + 1.0;
  // The bob's path.
  for (int k = 0; k < 48; ++k) {
    const double a = 2.0 * kPi * k / 48.0;
    canvas.put(static_cast<int>(std::lround(pivot_r - kRadiusRows * std::cos(a))),
               static_cast<int>(std::lround(pivot_c + kRadiusCols * std::sin(a))),
               ascii ? "." : "·");
  }
  const double theta = state_[0];
  const double bob_r = pivot_r - kRadiusRows * std::cos(theta);
  const double bob_c = pivot_c - kRadiusCols * std::sin(theta);
  // The rod's glyph from its direction on screen (rows are about twice as tall as columns).
  const double phi =
      std::atan2(std::cos(theta) * 2.0 * kRadiusRows, -std::sin(theta) * kRadiusCols);
  const double a = std::abs(std::remainder(phi, kPi));
  std::string_view rod;
  if (a < kPi / 8.0) {
    rod = ascii ? "-" : "─";
  } else if (a > 3.0 * kPi / 8.0) {
    rod = ascii ? "|" : "│";
  } else if (std::sin(phi) * std::cos(phi) > 0.0) {
    rod = ascii ? "/" : "╱";
  } else {
    rod = ascii ? "\\" : "╲";
  }
  canvas.line(pivot_r, pivot_c, bob_r, bob_c, rod);
  canvas.put(static_cast<int>(pivot_r), static_cast<int>(pivot_c), ascii ? "+" : "┼");
  canvas.put(static_cast<int>(std::lround(bob_r)), static_cast<int>(std::lround(bob_c)),
             ascii ? "O" : "●");
  canvas.put(1, static_cast<int>(pivot_c), "0");  // the upright direction, θ = 0
  canvas.text(3 + 2 * kRadiusRows, static_cast<int>(pivot_c) - 1, "180");

  const double theta_n = normalize_angle(theta);
  std::string status = "step " + std::to_string(elapsed_) + "/" +
                       std::to_string(options_.time_limit) + "  theta " +
                       detail::signed_fixed(theta_n * 180.0 / kPi, 1) + " deg  theta' " +
                       detail::signed_fixed(state_[1], 3) + " rad/s";
  if (has_acted_) {
    status += "  torque " + detail::signed_fixed(last_torque_, 2);
    if (last_torque_ > 0.0) status += ascii ? " (ccw)" : " ↺";
    if (last_torque_ < 0.0) status += ascii ? " (cw)" : " ↻";
  }
  canvas.text(0, 0, status);
  return canvas.str();
}

// In the list of control environments (control_environments.hpp).
namespace {
const ControlEnvironmentRegistrar registrar{
    {.name = "Pendulum-v1",
     .make = [] { return std::unique_ptr<ControlEnvironment>(std::make_unique<Pendulum>()); },
     .order = 40}};
}  // namespace

}  // namespace rl::deep
