#include "deep/acrobot.hpp"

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
    throw InvalidOption(std::string("AcrobotOptions.") + option + " = " + std::to_string(value) +
                        ": allowed: a finite number > 0");
  }
}

// Gymnasium's wrap(x, m, M): shift by M − m until x is in [m, M].
double wrap(double x, double m, double big_m) {
  const double diff = big_m - m;
  while (x > big_m) x -= diff;
  while (x < m) x += diff;
  return x;
}

}  // namespace

Acrobot::Acrobot(AcrobotOptions o) : options_(o) {
  require_positive(o.link_length_1, "link_length_1");
  require_positive(o.link_length_2, "link_length_2");
  require_positive(o.link_mass_1, "link_mass_1");
  require_positive(o.link_mass_2, "link_mass_2");
  require_positive(o.link_com_pos_1, "link_com_pos_1");
  require_positive(o.link_com_pos_2, "link_com_pos_2");
  require_positive(o.link_moi, "link_moi");
  require_positive(o.gravity, "gravity");
  require_positive(o.dt, "dt");
  require_positive(o.max_vel_1, "max_vel_1");
  require_positive(o.max_vel_2, "max_vel_2");
  if (!(o.torque_noise_max >= 0.0 && std::isfinite(o.torque_noise_max))) {
    throw InvalidOption("AcrobotOptions.torque_noise_max = " + std::to_string(o.torque_noise_max) +
                        ": allowed: a finite number >= 0");
  }
  if (!(o.reset_bound >= 0.0 && o.reset_bound <= kPi)) {
    throw InvalidOption("AcrobotOptions.reset_bound = " + std::to_string(o.reset_bound) +
                        ": allowed: [0, pi]");
  }
  if (o.time_limit < 1) {
    throw InvalidOption("AcrobotOptions.time_limit = " + std::to_string(o.time_limit) +
                        ": allowed: a whole number >= 1");
  }
}

void Acrobot::update_observation() {
  observation_ = {std::cos(state_[0]), std::sin(state_[0]), std::cos(state_[1]),
                  std::sin(state_[1]), state_[2],           state_[3]};
}

std::span<const double> Acrobot::reset(Rng& rng) {
  const double b = options_.reset_bound;
  for (double& v : state_) v = -b + 2.0 * b * uniform01(rng);
  update_observation();
  elapsed_ = 0;
  over_ = false;
  last_action_ = -1;
  return observation_;
}

void Acrobot::set_state(const State& state) {
  state_ = state;
  update_observation();
  elapsed_ = 0;
  over_ = false;
  last_action_ = -1;
}

Acrobot::State Acrobot::derivatives(const State& s, double torque, const AcrobotOptions& o) {
  const double m1 = o.link_mass_1, m2 = o.link_mass_2, l1 = o.link_length_1;
  const double lc1 = o.link_com_pos_1, lc2 = o.link_com_pos_2;
  const double i1 = o.link_moi, i2 = o.link_moi, g = o.gravity;
  const double theta1 = s[0], theta2 = s[1], dtheta1 = s[2], dtheta2 = s[3];
  const double d1 =
      m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * std::cos(theta2)) + i1 + i2;
  const double d2 = m2 * (lc2 * lc2 + l1 * lc2 * std::cos(theta2)) + i2;
  const double phi2 = m2 * lc2 * g * std::cos(theta1 + theta2 - kPi / 2.0);
  const double phi1 = -m2 * l1 * lc2 * dtheta2 * dtheta2 * std::sin(theta2) -
                      2.0 * m2 * l1 * lc2 * dtheta2 * dtheta1 * std::sin(theta2) +
                      (m1 * lc1 + m2 * l1) * g * std::cos(theta1 - kPi / 2.0) + phi2;
  const double centripetal =
      o.book_dynamics ? m2 * l1 * lc2 * dtheta1 * dtheta1 * std::sin(theta2) : 0.0;
  const double ddtheta2 =
      (torque + d2 / d1 * phi1 - centripetal - phi2) / (m2 * lc2 * lc2 + i2 - d2 * d2 / d1);
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  return {dtheta1, dtheta2, ddtheta1, ddtheta2};
}

Acrobot::State Acrobot::dynamics(const State& s, double torque, const AcrobotOptions& o) {
  // Classical RK4, one step of dt (the torque is held constant over the step).
  const double h = o.dt;
  auto shifted = [](const State& y, double c, const State& k) {
    return State{y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2], y[3] + c * k[3]};
  };
  const State k1 = derivatives(s, torque, o);
  const State k2 = derivatives(shifted(s, h / 2.0, k1), torque, o);
  const State k3 = derivatives(shifted(s, h / 2.0, k2), torque, o);
  const State k4 = derivatives(shifted(s, h, k3), torque, o);
  State next;
  for (int i = 0; i < 4; ++i) {
    next[i] = s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  next[0] = wrap(next[0], -kPi, kPi);
  next[1] = wrap(next[1], -kPi, kPi);
  next[2] = std::clamp(next[2], -o.max_vel_1, o.max_vel_1);
  next[3] = std::clamp(next[3], -o.max_vel_2, o.max_vel_2);
  return next;
}

double Acrobot::tip_height() const {
  return -std::cos(state_[0]) - std::cos(state_[1] + state_[0]);
}

ControlStep Acrobot::step(int action, Rng& rng) {
  detail::check_step("Acrobot-v1", over_, action, 3);
  double torque = static_cast<double>(action - 1);  // AVAIL_TORQUE = [−1, 0, +1]
  if (options_.torque_noise_max > 0.0) {
    torque += options_.torque_noise_max * (2.0 * uniform01(rng) - 1.0);
  }
  state_ = dynamics(state_, torque, options_);
  update_observation();
  ++elapsed_;
  last_action_ = action;
  ControlStep out;
  out.observation = observation_;
  out.terminated = tip_height() > 1.0;
  out.reward = out.terminated ? 0.0 : -1.0;
  out.truncated = elapsed_ >= options_.time_limit;
  over_ = out.terminated || out.truncated;
  return out;
}

double Acrobot::observation_low(int i) const {
  return -observation_high(i);
}

double Acrobot::observation_high(int i) const {
  if (i >= 0 && i < 4) return 1.0;
  if (i == 4) return options_.max_vel_1;
  if (i == 5) return options_.max_vel_2;
  throw std::out_of_range("Acrobot-v1: observation index " + std::to_string(i) +
                          " is not in [0, 6)");
}

std::string Acrobot::action_name(int a) const {
  switch (a) {
    case 0:
      return "-1";
    case 1:
      return "0";
    case 2:
      return "+1";
    default:
      throw std::out_of_range("Acrobot-v1: action " + std::to_string(a) + " is not in [0, 3)");
  }
}

namespace {

// The glyph for a segment at angle `phi` in the picture (0 = pointing right, counterclockwise).
std::string_view segment_glyph(double dx_cols, double dy_rows, bool ascii) {
  const double phi = std::atan2(dy_rows * 2.0, dx_cols);  // rows are about twice as tall
  const double a = std::abs(std::remainder(phi, kPi));    // in [0, π/2]
  if (a < kPi / 8.0) return ascii ? "-" : "─";
  if (a > 3.0 * kPi / 8.0) return ascii ? "|" : "│";
  const bool rising = std::sin(phi) * std::cos(phi) > 0.0;
  if (rising) return ascii ? "/" : "╱";
  return ascii ? "\\" : "╲";
}

}  // namespace

// Front view, the pivot in the middle: 4 rows and 8 columns per unit of length. The dashed line
// is the goal height (1 above the pivot).
std::string Acrobot::render(bool ascii) const {
  constexpr int kUnitRows = 4;
  constexpr int kUnitCols = 8;
  const double reach = options_.link_length_1 + options_.link_length_2;
  const int half_rows = static_cast<int>(std::ceil(reach * kUnitRows));
  const int half_cols = static_cast<int>(std::ceil(reach * kUnitCols));
  const int rows = 2 * half_rows + 2;  // status line + picture
  const int cols = 2 * half_cols + 1;
  detail::TextCanvas canvas(rows, std::max(cols + 6, 96));  // room for the status line
  const double pivot_r = 1 + half_rows;
  const double pivot_c = half_cols;
  // Positions in (right, up) units: θ = 0 hangs straight down.
  const double x1 = options_.link_length_1 * std::sin(state_[0]);
  const double y1 = -options_.link_length_1 * std::cos(state_[0]);
  const double x2 = x1 + options_.link_length_2 * std::sin(state_[0] + state_[1]);
  const double y2 = y1 - options_.link_length_2 * std::cos(state_[0] + state_[1]);
  auto r_of = [&](double y) { return pivot_r - y * kUnitRows; };
  auto c_of = [&](double x) { return pivot_c + x * kUnitCols; };

  const int goal_r = static_cast<int>(std::lround(r_of(1.0)));
  for (int c = 0; c < cols; c += 2) canvas.put(goal_r, c, ascii ? "-" : "┄");
  canvas.text(goal_r, cols + 1, "goal");
  canvas.line(r_of(0.0), c_of(0.0), r_of(y1), c_of(x1),
              segment_glyph(x1 * kUnitCols, y1 * kUnitRows, ascii));
  canvas.line(r_of(y1), c_of(x1), r_of(y2), c_of(x2),
              segment_glyph((x2 - x1) * kUnitCols, (y2 - y1) * kUnitRows, ascii));
  auto put_at = [&](double x, double y, std::string_view glyph) {
    canvas.put(static_cast<int>(std::lround(r_of(y))), static_cast<int>(std::lround(c_of(x))),
               glyph);
  };
  put_at(0.0, 0.0, ascii ? "@" : "◉");
  put_at(x1, y1, ascii ? "o" : "●");
  put_at(x2, y2, ascii ? "*" : "◆");

  std::string status = "step " + std::to_string(elapsed_) + "/" +
                       std::to_string(options_.time_limit) + "  theta1 " +
                       detail::signed_fixed(state_[0] * 180.0 / kPi, 1) + " deg  theta2 " +
                       detail::signed_fixed(state_[1] * 180.0 / kPi, 1) + " deg  tip height " +
                       detail::signed_fixed(tip_height(), 2);
  if (last_action_ >= 0) status += "  torque " + action_name(last_action_);
  canvas.text(0, 0, status);
  return canvas.str();
}

// In the list of control environments (control_environments.hpp).
namespace {
const ControlEnvironmentRegistrar registrar{
    {.name = "Acrobot-v1",
     .make = [] { return std::unique_ptr<ControlEnvironment>(std::make_unique<Acrobot>()); },
     .order = 30}};
}  // namespace

}  // namespace rl::deep
