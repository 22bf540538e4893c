#include "deep/cartpole.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environments.hpp"
#include "deep/control_render.hpp"

namespace rl::deep {

namespace {

void require_positive(double value, const char* option) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidOption(std::string("CartPoleOptions.") + option + " = " + std::to_string(value) +
                        ": allowed: a finite number > 0");
  }
}

}  // namespace

CartPole::CartPole(CartPoleOptions options) : options_(options) {
  require_positive(options_.gravity, "gravity");
  require_positive(options_.masscart, "masscart");
  require_positive(options_.masspole, "masspole");
  require_positive(options_.length, "length");
  require_positive(options_.force_mag, "force_mag");
  require_positive(options_.tau, "tau");
  require_positive(options_.x_threshold, "x_threshold");
  if (!(options_.theta_threshold > 0.0 && options_.theta_threshold < 3.14159265358979323846)) {
    throw InvalidOption("CartPoleOptions.theta_threshold = " +
                        std::to_string(options_.theta_threshold) + ": allowed: (0, pi) radians");
  }
  if (!(options_.reset_bound >= 0.0 && options_.reset_bound <= 1.0)) {
    throw InvalidOption("CartPoleOptions.reset_bound = " + std::to_string(options_.reset_bound) +
                        ": allowed: [0, 1]");
  }
  if (options_.time_limit < 1) {
    throw InvalidOption("CartPoleOptions.time_limit = " + std::to_string(options_.time_limit) +
                        ": allowed: a whole number >= 1");
  }
}

std::span<const double> CartPole::reset(Rng& rng) {
  const double b = options_.reset_bound;
  for (double& v : state_) v = -b + 2.0 * b * uniform01(rng);  // U[−0.05, 0.05) each
  elapsed_ = 0;
  over_ = false;
  return state_;
}

void CartPole::set_state(const State& state) {
  state_ = state;
  elapsed_ = 0;
  over_ = false;
}

CartPole::State CartPole::dynamics(const State& s, int action, const CartPoleOptions& o) {
  const double x = s[0], x_dot = s[1], theta = s[2], theta_dot = s[3];
  const double force = action == 1 ? o.force_mag : -o.force_mag;
  const double cos_t = std::cos(theta);
  const double sin_t = std::sin(theta);
  const double total_mass = o.masscart + o.masspole;
  const double polemass_length = o.masspole * o.length;
  // Florian (2007), eq. 23 and 24 with the friction terms dropped, as in Gymnasium.
  const double temp = (force + polemass_length * theta_dot * theta_dot * sin_t) / total_mass;
  const double theta_acc = (o.gravity * sin_t - cos_t * temp) /
                           (o.length * (4.0 / 3.0 - o.masspole * cos_t * cos_t / total_mass));
  const double x_acc = temp - polemass_length * theta_acc * cos_t / total_mass;
  // Explicit Euler: every position moves with the velocity from before the step.
  return {x + o.tau * x_dot, x_dot + o.tau * x_acc, theta + o.tau * theta_dot,
          theta_dot + o.tau * theta_acc};
}

ControlStep CartPole::step(int action, Rng& /*rng: the dynamics are deterministic*/) {
  detail::check_step("CartPole-v1", over_, action, 2);
  state_ = dynamics(state_, action, options_);
  ++elapsed_;
  ControlStep out;
  out.observation = state_;
  out.reward = 1.0;  // +1 for every step, the terminating one included
  out.terminated = state_[0] < -options_.x_threshold || state_[0] > options_.x_threshold ||
                   state_[2] < -options_.theta_threshold || state_[2] > options_.theta_threshold;
  out.truncated = elapsed_ >= options_.time_limit;
  over_ = out.terminated || out.truncated;
  return out;
}

double CartPole::observation_low(int i) const {
  return -observation_high(i);
}

double CartPole::observation_high(int i) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  switch (i) {
    case 0:
      return 2.0 * options_.x_threshold;
    case 1:
      return inf;
    case 2:
      return 2.0 * options_.theta_threshold;
    case 3:
      return inf;
    default:
      throw std::out_of_range("CartPole-v1: observation index " + std::to_string(i) +
                              " is not in [0, 4)");
  }
}

std::string CartPole::action_name(int a) const {
  if (a == 0) return "left";
  if (a == 1) return "right";
  throw std::out_of_range("CartPole-v1: action " + std::to_string(a) + " is not in [0, 2)");
}

// A side view, 81 columns wide: the track spans [−x_threshold, +x_threshold], the pole (full
// length 2l) is drawn to the same horizontal scale, vertical cells counting twice as tall.
std::string CartPole::render(bool ascii) const {
  constexpr int kCols = 81;
  constexpr int kPoleRows = 6;
  const int rows = kPoleRows + 4;  // status, pole rows, cart, track, labels
  const int cart_row = kPoleRows + 1;
  detail::TextCanvas canvas(rows, kCols);

  const double half_track = options_.x_threshold;
  const double cols_per_metre = (kCols - 1) / (2.0 * half_track);
  const double centre = (kCols - 1) / 2.0;
  const double x = state_[0];
  const double theta = state_[2];
  const double cart_col = centre + x * cols_per_metre;

  // The pole from the top of the cart: 2l metres; a row is ~2 columns tall.
  const double pole_cols = 2.0 * options_.length * cols_per_metre;
  const double scale = std::min(1.0, 2.0 * kPoleRows / pole_cols);  // fit the pole in the rows
  const double tip_c = cart_col + pole_cols * scale * std::sin(theta);
  const double tip_r = cart_row - 0.5 * pole_cols * scale * std::cos(theta);
  const double lean = std::abs(std::remainder(theta, 2.0 * 3.14159265358979323846));
  std::string_view pole;
  if (lean < 0.2 || lean > 2.94) {
    pole = ascii ? "|" : "│";
  } else if (lean > 1.2 && lean < 1.94) {
    pole = ascii ? "-" : "─";
  } else if ((std::sin(theta) > 0) == (std::cos(theta) > 0)) {
    pole = ascii ? "/" : "╱";
  } else {
    pole = ascii ? "\\" : "╲";
  }
  canvas.line(cart_row - 1, cart_col, tip_r, tip_c, pole);
  canvas.put(static_cast<int>(std::lround(tip_r)), static_cast<int>(std::lround(tip_c)),
             ascii ? "o" : "●");

  // The cart, 7 columns wide, centred on x.
  const int cc = static_cast<int>(std::lround(cart_col));
  for (int c = cc - 3; c <= cc + 3; ++c) canvas.put(cart_row, c, ascii ? "#" : "█");
  canvas.put(cart_row, cc - 3, ascii ? "[" : "▐");
  canvas.put(cart_row, cc + 3, ascii ? "]" : "▌");
  canvas.put(cart_row, cc, ascii ? "+" : "┼");

  // The track with its limits and centre.
  for (int c = 0; c < kCols; ++c) canvas.put(cart_row + 1, c, ascii ? "=" : "═");
  canvas.put(cart_row + 1, 0, ascii ? "|" : "╟");
  canvas.put(cart_row + 1, kCols - 1, ascii ? "|" : "╢");
  canvas.put(cart_row + 1, static_cast<int>(centre), ascii ? "+" : "╪");
  const std::string left_label = detail::signed_fixed(-half_track, 1);
  canvas.text(cart_row + 2, 0, left_label);
  canvas.text(cart_row + 2, static_cast<int>(centre), "0");
  const std::string right_label = detail::signed_fixed(half_track, 1);
  canvas.text(cart_row + 2, kCols - static_cast<int>(right_label.size()), right_label);

  // Status line: step, state, and how the episode stands.
  std::string status = "step " + std::to_string(elapsed_) + "/" +
                       std::to_string(options_.time_limit) + "  x " + detail::signed_fixed(x, 3) +
                       "  x' " + detail::signed_fixed(state_[1], 3) + "  theta " +
                       detail::signed_fixed(theta * 180.0 / 3.14159265358979323846, 1) +
                       " deg  theta' " + detail::signed_fixed(state_[3], 3);
  canvas.text(0, 0, status);
  return canvas.str();
}

// In the list of control environments (control_environments.hpp).
namespace {
const ControlEnvironmentRegistrar registrar{
    {.name = "CartPole-v1",
     .make = [] { return std::unique_ptr<ControlEnvironment>(std::make_unique<CartPole>()); },
     .order = 10}};
}  // namespace

}  // namespace rl::deep
