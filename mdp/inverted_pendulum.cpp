// A discretized Pendulum-v1 as a FiniteMdp.
#include "mdp/inverted_pendulum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "mdp/catalogue.hpp"

namespace rl::mdp {

namespace {

constexpr double kPi = std::numbers::pi;

// Gymnasium's angle_normalize: ((x + π) mod 2π) − π, in [−π, π).
double angle_normalize(double x) {
  double y = std::fmod(x + kPi, 2.0 * kPi);
  if (y < 0.0) y += 2.0 * kPi;
  return y - kPi;
}

void check_positive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InvalidOption(
        fmt::format("inverted_pendulum: {} {} is out of range (0, inf)", name, value));
  }
}

void validate(const InvertedPendulumOptions& o) {
  if (o.angle_bins < 2 || o.angle_bins > 2000) {
    throw InvalidOption(
        fmt::format("inverted_pendulum: angle_bins {} is out of range [2, 2000]", o.angle_bins));
  }
  if (o.velocity_bins < 2 || o.velocity_bins > 2000) {
    throw InvalidOption(fmt::format("inverted_pendulum: velocity_bins {} is out of range [2, 2000]",
                                    o.velocity_bins));
  }
  if (static_cast<long long>(o.angle_bins) * o.velocity_bins > 1000000) {
    throw InvalidOption(
        fmt::format("inverted_pendulum: angle_bins·velocity_bins = {}·{} exceeds 10^6 states",
                    o.angle_bins, o.velocity_bins));
  }
  if (!(o.gamma >= 0.0 && o.gamma < 1.0)) {
    throw InvalidOption(fmt::format(
        "inverted_pendulum: gamma {} is out of range [0, 1) (the task is continuing)", o.gamma));
  }
  if (o.samples_per_bin < 1 || o.samples_per_bin > 10000) {
    throw InvalidOption(fmt::format(
        "inverted_pendulum: samples_per_bin {} is out of range [1, 10000]", o.samples_per_bin));
  }
  check_positive("gravity", o.gravity);
  check_positive("mass", o.mass);
  check_positive("length", o.length);
  check_positive("dt", o.dt);
  check_positive("max_speed", o.max_speed);
  check_positive("max_torque", o.max_torque);
}

double angle_width(const InvertedPendulumOptions& o) {
  return 2.0 * kPi / o.angle_bins;
}
double velocity_width(const InvertedPendulumOptions& o) {
  return 2.0 * o.max_speed / o.velocity_bins;
}

// The bin of x in `bins` equal bins starting at `low`; values on the outer edges are clamped.
int bin_of(double x, double low, double width, int bins) {
  const int b = static_cast<int>(std::floor((x - low) / width));
  return std::clamp(b, 0, bins - 1);
}

State state_of(double theta, double theta_dot, const InvertedPendulumOptions& o) {
  const int i = bin_of(angle_normalize(theta), -kPi, angle_width(o), o.angle_bins);
  const int j = bin_of(theta_dot, -o.max_speed, velocity_width(o), o.velocity_bins);
  return j * o.angle_bins + i;
}

PendulumStep step_of(double theta, double theta_dot, double u, const InvertedPendulumOptions& o) {
  u = std::clamp(u, -o.max_torque, o.max_torque);
  const double theta_n = angle_normalize(theta);
  const double reward = -(theta_n * theta_n + 0.1 * theta_dot * theta_dot + 0.001 * u * u);
  double new_dot = theta_dot + (3.0 * o.gravity / (2.0 * o.length) * std::sin(theta) +
                                3.0 / (o.mass * o.length * o.length) * u) *
                                   o.dt;
  new_dot = std::clamp(new_dot, -o.max_speed, o.max_speed);
  const double new_theta = theta + new_dot * o.dt;
  return PendulumStep{angle_normalize(new_theta), new_dot, reward};
}

}  // namespace

PendulumStep pendulum_step(double theta, double theta_dot, double torque,
                           const InvertedPendulumOptions& options) {
  validate(options);
  return step_of(theta, theta_dot, torque, options);
}

PendulumBin pendulum_bin(State s, const InvertedPendulumOptions& options) {
  validate(options);
  const int n = options.angle_bins * options.velocity_bins;
  if (s < 0 || s >= n) {
    throw InvalidOption(fmt::format("pendulum_bin: state {} is out of range [0, {})", s, n));
  }
  const int i = s % options.angle_bins;
  const int j = s / options.angle_bins;
  return PendulumBin{i, j, -kPi + (i + 0.5) * angle_width(options),
                     -options.max_speed + (j + 0.5) * velocity_width(options)};
}

State pendulum_state(double theta, double theta_dot, const InvertedPendulumOptions& options) {
  validate(options);
  if (!std::isfinite(theta) || !std::isfinite(theta_dot)) {
    throw InvalidOption(
        fmt::format("pendulum_state: ({}, {}) is not a finite point", theta, theta_dot));
  }
  return state_of(theta, theta_dot, options);
}

FiniteMdp inverted_pendulum(InvertedPendulumOptions options) {
  validate(options);
  const InvertedPendulumOptions& o = options;
  const int na = o.angle_bins;
  const int nv = o.velocity_bins;
  const int num_states = na * nv;
  const double wa = angle_width(o);
  const double wv = velocity_width(o);
  const std::array<double, 2> torque = {-o.max_torque, o.max_torque};

  MdpBuilder b(num_states, 2);
  b.set_name(fmt::format("inverted pendulum ({}x{} bins, {})", na, nv,
                         o.sampled ? "sampled" : "deterministic"));
  b.set_action_name(0, fmt::format("{:+g}", torque[0]));
  b.set_action_name(1, fmt::format("{:+g}", torque[1]));

  Rng rng = make_rng(o.seed);
  struct Hit {
    State next;
    int count;
    double reward_sum;
  };
  std::vector<Hit> hits;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < na; ++i) {
      const State s = j * na + i;
      const double theta_low = -kPi + i * wa;
      const double dot_low = -o.max_speed + j * wv;
      b.set_state_name(
          s, fmt::format("theta {:+.3f}, omega {:+.3f}", theta_low + 0.5 * wa, dot_low + 0.5 * wv));
      for (Action a = 0; a < 2; ++a) {
        if (!o.sampled) {
          // One step from the centre of the bin.
          const PendulumStep r = step_of(theta_low + 0.5 * wa, dot_low + 0.5 * wv,
                                         torque[static_cast<std::size_t>(a)], o);
          b.add_transition(s, a, 1.0, state_of(r.theta, r.theta_dot, o), r.reward);
          continue;
        }
        // Uniform points in the bin; p(s'|s,a) = the fraction of points landing in s'.
        hits.clear();
        for (int k = 0; k < o.samples_per_bin; ++k) {
          const double theta = theta_low + uniform01(rng) * wa;
          const double dot = dot_low + uniform01(rng) * wv;
          const PendulumStep r = step_of(theta, dot, torque[static_cast<std::size_t>(a)], o);
          const State next = state_of(r.theta, r.theta_dot, o);
          auto it = std::find_if(hits.begin(), hits.end(),
                                 [next](const Hit& h) { return h.next == next; });
          if (it == hits.end()) {
            hits.push_back(Hit{next, 1, r.reward});
          } else {
            ++it->count;
            it->reward_sum += r.reward;
          }
        }
        for (const Hit& h : hits) {
          b.add_transition(s, a, static_cast<double>(h.count) / o.samples_per_bin, h.next,
                           h.reward_sum / h.count);
        }
      }
    }
  }

  // Pendulum-v1's reset: θ ~ U[−π, π] (every angle bin alike), θ̇ ~ U[−1, 1] (by overlap).
  std::vector<double> velocity_weight(static_cast<std::size_t>(nv), 0.0);
  double total = 0.0;
  for (int j = 0; j < nv; ++j) {
    const double low = -o.max_speed + j * wv;
    const double overlap = std::max(0.0, std::min(low + wv, 1.0) - std::max(low, -1.0));
    velocity_weight[static_cast<std::size_t>(j)] = overlap;
    total += overlap;
  }
  std::vector<double> d0(static_cast<std::size_t>(num_states), 0.0);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < na; ++i) {
      d0[static_cast<std::size_t>(j * na + i)] =
          velocity_weight[static_cast<std::size_t>(j)] / total / na;
    }
  }
  b.set_start_distribution(std::move(d0));

  GridLayout grid(nv, na);
  for (State s = 0; s < num_states; ++s) {
    const int i = s % na;
    const int j = s / na;
    grid.cell_state[static_cast<std::size_t>(grid.cell(nv - 1 - j, i))] = s;
  }
  const State upright = state_of(0.0, 0.0, o);
  const int upright_cell = grid.cell(nv - 1 - upright / na, upright % na);
  // assign() rather than = "G": GCC 12 reports a false -Wrestrict for the literal here.
  grid.cell_label[static_cast<std::size_t>(upright_cell)].assign(1, 'G');
  b.set_grid(std::move(grid));
  b.set_gamma(o.gamma);
  return b.build();
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar{{.name = "pendulum",
                                  .description = "Pendulum-v1 in 51x51 bins, u = +-2",
                                  .build = [] { return inverted_pendulum(); },
                                  .large = true,
                                  .order = 180}};
}  // namespace

}  // namespace rl::mdp
