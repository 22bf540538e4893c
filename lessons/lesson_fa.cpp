// lesson-fa: from tables to function approximation (Sutton & Barto chapter 10).
//
// Sections: one step of each control environment (CartPole, Mountain Car, Acrobot, Pendulum)
// from a fixed state, with its equations; episodic semi-gradient SARSA with tile coding on Mountain
// Car (Example 10.1; by default the book's tiling, 8 position tiles over [-1.2, 0.5]): the
// cost-to-go surface -max_a q(s,a,w) after 1, 12, 104, 1000 and 9000 episodes of one run
// (Figure 10.1); steps per episode for alpha = 0.1/8, 0.2/8, 0.5/8, averaged over runs
// (Figure 10.2); and one greedy episode of the learned policy, drawn on the hill.
//
// The averaged curves run on --threads threads. Run r of curve c draws from its own stream
// derive_seed(derive_seed(seed, c), r), so the numbers do not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/acrobot.hpp"
#include "deep/cartpole.hpp"
#include "deep/mountain_car.hpp"
#include "deep/pendulum.hpp"
#include "deep/semi_gradient_sarsa.hpp"
#include "deep/tile_coding.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/lesson_fa.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"

namespace rl::lessons {

namespace {
std::string g6(double x) {
  return fmt::format("{:.6g}", x + 0.0);  // + 0.0: no "-0"
}
}  // namespace

std::vector<ControlStepExample> control_step_examples() {
  std::vector<ControlStepExample> examples;
  Rng rng = rl::make_rng(0);  // none of these steps draws a random number
  {
    rl::deep::CartPole env;
    const rl::deep::CartPoleOptions& o = env.options();
    const rl::deep::CartPole::State s = {0.0, 0.0, 0.1, 0.0};
    const int a = 1;
    env.set_state(s);
    const rl::deep::ControlStep step = env.step(a, rng);
    const double total = o.masscart + o.masspole;
    const double temp =
        (o.force_mag + o.masspole * o.length * s[3] * s[3] * std::sin(s[2])) / total;
    const double theta_acc =
        (o.gravity * std::sin(s[2]) - std::cos(s[2]) * temp) /
        (o.length * (4.0 / 3.0 - o.masspole * std::cos(s[2]) * std::cos(s[2]) / total));
    const double x_acc = temp - o.masspole * o.length * theta_acc * std::cos(s[2]) / total;
    const rl::deep::CartPole::State& n = env.state();
    examples.push_back(
        {.environment = env.name(),
         .variables = {"x", "x_dot", "theta", "theta_dot"},
         .state = {s.begin(), s.end()},
         .action = fmt::format("a = {} ({}, force F = +{})", a, env.action_name(a), o.force_mag),
         .intermediates = {{"temp", temp}, {"theta''", theta_acc}, {"x''", x_acc}},
         .next = {n.begin(), n.end()},
         .reward = step.reward,
         .terminated = step.terminated,
         .equations = {
             fmt::format("temp = (F + m l theta_dot^2 sin theta) / (M + m) = ({} + 0) / {} = {}",
                         o.force_mag, total, g6(temp)),
             fmt::format("theta'' = (g sin theta - cos theta temp) / (l (4/3 - m cos^2 theta / "
                         "(M + m)))"),
             fmt::format("        = ({} sin {} - cos {} * {}) / ({} (4/3 - {} cos^2 {} / {})) = {}",
                         o.gravity, g6(s[2]), g6(s[2]), g6(temp), o.length, o.masspole, g6(s[2]),
                         total, g6(theta_acc)),
             fmt::format("x'' = temp - m l theta'' cos theta / (M + m) = {}", g6(x_acc)),
             fmt::format("x <- x + tau x_dot = {};  x_dot <- x_dot + tau x'' = {} + {} * {} = {}",
                         g6(n[0]), g6(s[1]), o.tau, g6(x_acc), g6(n[1])),
             fmt::format("theta <- theta + tau theta_dot = {};  theta_dot <- theta_dot + tau "
                         "theta'' = {}",
                         g6(n[2]), g6(n[3])),
             "reward +1 on every step; ends when |x| > 2.4 or |theta| > 12 degrees"}});
  }
  {
    rl::deep::MountainCar env;
    const rl::deep::MountainCar::State s = {-0.5, 0.0};
    const int a = 2;
    env.set_state(s);
    const rl::deep::ControlStep step = env.step(a, rng);
    const rl::deep::MountainCar::State& n = env.state();
    examples.push_back(
        {.environment = env.name(),
         .variables = {"x", "v"},
         .state = {s.begin(), s.end()},
         .action = fmt::format("a = {} ({})", a, env.action_name(a)),
         .intermediates = {{"cos(3x)", std::cos(3.0 * s[0])}},
         .next = {n.begin(), n.end()},
         .reward = step.reward,
         .terminated = step.terminated,
         .equations = {
             "v <- clip(v + 0.001 (a - 1) - 0.0025 cos(3x), -0.07, 0.07)",
             fmt::format("   = {} + 0.001 - 0.0025 cos({}) = {} + 0.001 - 0.0025 * {} = {}",
                         g6(s[1]), g6(3.0 * s[0]), g6(s[1]), g6(std::cos(3.0 * s[0])), g6(n[1])),
             fmt::format("x <- clip(x + v, -1.2, 0.6) = {} + {} = {}   (the new v)", g6(s[0]),
                         g6(n[1]), g6(n[0])),
             "reward -1 on every step; ends when x >= 0.5"}});
  }
  {
    rl::deep::Acrobot env;
    const rl::deep::AcrobotOptions& o = env.options();
    const rl::deep::Acrobot::State s = {0.0, 0.0, 0.0, 0.0};
    const int a = 2;
    const double torque = 1.0;
    env.set_state(s);
    const rl::deep::ControlStep step = env.step(a, rng);
    const rl::deep::Acrobot::State rates = rl::deep::Acrobot::derivatives(s, torque, o);
    const double m2 = o.link_mass_2, l1 = o.link_length_1;
    const double lc1 = o.link_com_pos_1, lc2 = o.link_com_pos_2, inertia = o.link_moi;
    const double d1 = o.link_mass_1 * lc1 * lc1 +
                      m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * std::cos(s[1])) + 2.0 * inertia;
    const double d2 = m2 * (lc2 * lc2 + l1 * lc2 * std::cos(s[1])) + inertia;
    const rl::deep::Acrobot::State& n = env.state();
    examples.push_back(
        {.environment = env.name(),
         .variables = {"theta1", "theta2", "theta1_dot", "theta2_dot"},
         .state = {s.begin(), s.end()},
         .action = fmt::format("a = {} (torque {})", a, env.action_name(a)),
         .intermediates = {{"d1", d1}, {"d2", d2}, {"theta1''", rates[2]}, {"theta2''", rates[3]}},
         .next = {n.begin(), n.end()},
         .reward = step.reward,
         .terminated = step.terminated,
         .equations = {
             fmt::format("d1 = m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos theta2) + I1 + I2 = {}",
                         g6(d1)),
             fmt::format("d2 = m2 (lc2^2 + l1 lc2 cos theta2) + I2 = {}", g6(d2)),
             "phi1 = phi2 = 0 here: hanging at rest, every gravity term has cos(-pi/2) = 0",
             "theta2'' = (tau + d2/d1 phi1 - m2 l1 lc2 theta1_dot^2 sin theta2 - phi2)",
             fmt::format("           / (m2 lc2^2 + I2 - d2^2/d1) = {} / ({} - {}^2/{}) = {}",
                         g6(torque), g6(m2 * lc2 * lc2 + inertia), g6(d2), g6(d1), g6(rates[3])),
             fmt::format("theta1'' = -(d2 theta2'' + phi1) / d1 = {}", g6(rates[2])),
             fmt::format("s' is one Runge-Kutta 4 step of dt = {} s through these equations "
                         "(Gymnasium's rk4)",
                         o.dt),
             "reward -1 on every step, 0 on the last; ends when -cos theta1 - cos(theta1 + "
             "theta2) > 1"}});
  }
  {
    rl::deep::Pendulum env;
    const rl::deep::PendulumOptions& o = env.options();
    const rl::deep::Pendulum::State s = {1.0, 0.0};
    const double u = 2.0;
    env.set_state(s);
    const rl::deep::ControlStep step = env.step_torque(u);
    const rl::deep::Pendulum::State& n = env.state();
    const double accel = 3.0 * o.gravity / (2.0 * o.length) * std::sin(s[0]) +
                         3.0 / (o.mass * o.length * o.length) * u;
    examples.push_back(
        {.environment = env.name(),
         .variables = {"theta", "theta_dot"},
         .state = {s.begin(), s.end()},
         .action = fmt::format("torque u = {:+g} (the continuous action)", u),
         .intermediates = {{"theta''", accel}},
         .next = {n.begin(), n.end()},
         .reward = step.reward,
         .terminated = step.terminated,
         .equations = {
             fmt::format("reward = -(theta^2 + 0.1 theta_dot^2 + 0.001 u^2) = -({} + {} + {}) = {}",
                         g6(s[0] * s[0]), g6(0.1 * s[1] * s[1]), g6(0.001 * u * u),
                         g6(step.reward)),
             "theta_dot <- clip(theta_dot + (3g/(2l) sin theta + 3/(m l^2) u) dt, -8, 8)",
             fmt::format("           = {} + ({} sin {} + {} * {}) * {} = {}", g6(s[1]),
                         3.0 * o.gravity / (2.0 * o.length), g6(s[0]),
                         3.0 / (o.mass * o.length * o.length), u, o.dt, g6(n[1])),
             fmt::format("theta <- theta + theta_dot dt = {} + {} * {} = {}   (the new theta_dot)",
                         g6(s[0]), g6(n[1]), o.dt, g6(n[0])),
             "never ends; cut after 200 steps"}});
  }
  return examples;
}

TileRange mountain_car_tile_range(const std::string& name) {
  const rl::deep::MountainCar env;
  TileRange range{.name = name,
                  .position_low = env.observation_low(0),
                  .position_high = env.observation_high(0),
                  .velocity_low = env.observation_low(1),
                  .velocity_high = env.observation_high(1)};
  if (name == "book") {
    // Example 10.1: tiles(iht, 8, [8*x/(0.5+1.2), 8*xdot/(0.07+0.07)], A): 8 tiles span 1.7, the
    // positions from the left wall to the goal.
    range.position_high = env.options().goal_position;
  } else if (name != "full") {
    throw rl::InvalidOption("--tile-range: '" + name + "' is not allowed; allowed: book, full");
  }
  return range;
}

namespace {
// Episodes without a time limit (the book's) still stop here, so a stuck policy cannot hang.
constexpr int kBookLimit = 100000;

deep::MountainCar make_env(const FaSettings& s) {
  return deep::MountainCar({.time_limit = s.time_limit > 0 ? s.time_limit : kBookLimit});
}

deep::SemiGradientSarsa make_agent(const FaSettings& s, double alpha) {
  return deep::SemiGradientSarsa(mountain_car_coder(s), 3, {.alpha = alpha, .epsilon = s.epsilon});
}

// Random streams, one per section.
enum Stream : std::uint64_t { kSurface = 1, kAlphaCurves = 10, kDemo = 40 };
}  // namespace

deep::TileCoder mountain_car_coder(const FaSettings& s) {
  const TileRange range = mountain_car_tile_range(s.tile_range);
  return deep::TileCoder({range.position_low, range.velocity_low},
                         {range.position_high, range.velocity_high},
                         {.num_tilings = s.tilings,
                          .tiles_per_dimension = s.tiles,
                          .offsets = s.offsets == "uniform" ? deep::TileOffsets::Uniform
                                                            : deep::TileOffsets::Asymmetric});
}

CostSurface cost_to_go(const deep::SemiGradientSarsa& agent, int rows, int cols) {
  const deep::MountainCar env;
  CostSurface out{rows, cols, {}};
  const double x_lo = env.observation_low(0), x_hi = env.observation_high(0);
  const double v_lo = env.observation_low(1), v_hi = env.observation_high(1);
  for (int r = 0; r < rows; ++r) {
    const double v = v_hi - (r + 0.5) * (v_hi - v_lo) / rows;
    for (int c = 0; c < cols; ++c) {
      const double x = x_lo + (c + 0.5) * (x_hi - x_lo) / cols;
      const double state[2] = {x, v};
      out.cost.push_back(-agent.max_value(state));
    }
  }
  return out;
}

// Figure 10.1: episodes of semi-gradient SARSA (eq. 10.1) in one run.
SurfaceFigure figure_10_1(const FaSettings& s, double alpha, const std::vector<int>& counts,
                          int traced_updates) {
  deep::MountainCar env = make_env(s);
  deep::SemiGradientSarsa agent = make_agent(s, alpha);
  Rng rng = make_rng(derive_seed(s.seed, kSurface));
  std::vector<CostSurface> surfaces, overviews;
  std::vector<int> lengths;
  std::vector<deep::SemiGradientUpdate> traced;
  int first_episode_steps = 0;
  std::size_t next = 0;
  for (int e = 1; !counts.empty() && e <= counts.back(); ++e) {
    const deep::SarsaEpisode episode =
        e == 1 && traced_updates > 0
            ? deep::run_sarsa_episode(env, agent, rng,
                                      [&](const deep::SemiGradientUpdate& u) {
                                        if (static_cast<int>(traced.size()) < traced_updates) {
                                          traced.push_back(u);
                                        }
                                      })
            : deep::run_sarsa_episode(env, agent, rng);
    if (e == 1) first_episode_steps = episode.steps;
    if (e == counts[next]) {
      surfaces.push_back(cost_to_go(agent, 14, 20));
      overviews.push_back(cost_to_go(agent, 10, 16));
      lengths.push_back(episode.steps);
      ++next;
    }
  }
  return {.counts = counts,
          .surfaces = std::move(surfaces),
          .overviews = std::move(overviews),
          .lengths = std::move(lengths),
          .traced = std::move(traced),
          .first_episode_steps = first_episode_steps,
          .agent = std::move(agent)};
}

std::vector<double> steps_per_episode(const FaSettings& s, double alpha, int episodes,
                                      std::uint64_t stream, int run) {
  deep::MountainCar env = make_env(s);
  deep::SemiGradientSarsa agent = make_agent(s, alpha);
  Rng rng = make_rng(derive_seed(stream, static_cast<std::uint64_t>(run)));
  std::vector<double> steps;
  steps.reserve(static_cast<std::size_t>(episodes));
  for (int e = 0; e < episodes; ++e)
    steps.push_back(deep::run_sarsa_episode(env, agent, rng).steps);
  return steps;
}

// Figure 10.2: curve k draws from derive_seed(seed, 10 + k), its run r from derive_seed(that, r).
std::vector<AlphaCurve> figure_10_2(const FaSettings& s, const std::vector<double>& alphas,
                                    int episodes, int runs) {
  std::vector<AlphaCurve> curves;
  for (std::size_t k = 0; k < alphas.size(); ++k) {
    const std::uint64_t stream = derive_seed(s.seed, kAlphaCurves + k);
    AlphaCurve c;
    c.alpha = alphas[k];
    c.mean = cli::mean_of_runs(runs, episodes, s.threads, [&](int r, std::vector<double>& steps) {
      steps = steps_per_episode(s, alphas[k], episodes, stream, r);
    });
    const std::size_t head = std::min<std::size_t>(50, c.mean.size());
    const std::size_t tail = std::min<std::size_t>(100, c.mean.size());
    for (std::size_t i = 0; i < head; ++i) c.first50 += c.mean[i] / static_cast<double>(head);
    for (std::size_t i = c.mean.size() - tail; i < c.mean.size(); ++i) {
      c.last += c.mean[i] / static_cast<double>(tail);
    }
    curves.push_back(std::move(c));
  }
  return curves;
}

GreedyEpisode greedy_episode(const FaSettings& s, const deep::SemiGradientSarsa& agent,
                             bool ascii_frames) {
  deep::MountainCar env({.time_limit = s.time_limit > 0 ? s.time_limit : 1000});
  Rng rng = make_rng(derive_seed(s.seed, kDemo));
  GreedyEpisode g;
  const std::span<const double> start = env.reset(rng);
  g.positions.push_back(start[0]);
  g.velocities.push_back(start[1]);
  g.frames.push_back(env.render(ascii_frames));
  deep::ControlStep step;
  do {
    const int a = agent.greedy_action(env.observation(), rng);
    step = env.step(a, rng);
    g.actions.push_back(a);
    g.positions.push_back(step.observation[0]);
    g.velocities.push_back(step.observation[1]);
    // A turning point: the velocity changes sign (the first one ends the first swing).
    const std::size_t n = g.velocities.size();
    if (n >= 3 && g.velocities[n - 2] * g.velocities[n - 1] < 0.0) {
      if (g.turns.empty()) g.frames.push_back(env.render(ascii_frames));
      g.turns.push_back({.step = static_cast<int>(n - 1),
                         .position = g.positions[n - 1],
                         .velocity = g.velocities[n - 1],
                         .action = a});
    }
  } while (!step.terminated && !step.truncated);
  g.reached_goal = step.terminated;
  g.frames.push_back(env.render(ascii_frames));
  return g;
}

}  // namespace rl::lessons

namespace {

using rl::Rng;
using rl::deep::MountainCar;
using rl::deep::SemiGradientSarsa;
using rl::deep::TileCoder;

struct Settings {
  rl::lessons::FaSettings fa;
  int episodes = 0;    // Figure 10.2 episodes; 0: 500 (100 with --quick)
  int runs = 0;        // Figure 10.2 runs; 0: 10 (2 with --quick)
  double alpha = 0.5;  // Figure 10.1 and the demo, per update (0.5/8 a weight with 8 tilings)
  std::string snapshots = "1,12,104,1000,9000";
};

constexpr int kTracedUpdates = 20;  // --trace: the first updates of episode 1

using rl::cli::number;

// "position tiles 1.7/8 = 0.2125 wide (the book's scaling, ...)": which tiling is in use.
std::string tile_range_text(const rl::lessons::FaSettings& s) {
  const rl::lessons::TileRange r = rl::lessons::mountain_car_tile_range(s.tile_range);
  const double span = r.position_high - r.position_low;
  return fmt::format("position tiles {}/{} = {:.4g} wide over [{}, {}], {}", number(span), s.tiles,
                     span / s.tiles, number(r.position_low), number(r.position_high),
                     s.tile_range == "book" ? "the book's 8x/(0.5+1.2) (or --tile-range full)"
                                            : "the full range (or --tile-range book)");
}

// "1,12,104" -> {1, 12, 104}: increasing positive counts.
std::vector<int> parse_snapshots(const std::string& text) {
  std::vector<int> counts;
  std::stringstream in(text);
  std::string piece;
  while (std::getline(in, piece, ',')) {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(piece, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != piece.size() || piece.empty() || n < 1 || n > 1000000 ||
        (!counts.empty() && n <= counts.back())) {
      throw rl::InvalidOption("--snapshots " + text +
                              ": need increasing episode counts in [1, 1000000], e.g. 1,12,104");
    }
    counts.push_back(n);
  }
  if (counts.empty()) throw rl::InvalidOption("--snapshots: need at least one episode count");
  return counts;
}

// ---------------------------------------------------------------------------------------------
// The cost-to-go surface -max_a q(x, v, w) on a grid of cell centres.

// A shade map: darker = costlier, scaled between the map's own smallest and largest cost.
std::string shade_map(const rl::lessons::CostSurface& surface, const std::string& title,
                      const rl::text::Style& style) {
  static const char* const kUnicode[] = {" ", "░", "▒", "▓", "█"};
  static const char* const kAscii[] = {" ", ".", ":", "-", "=", "+", "*", "#", "%", "@"};
  const int levels = style.unicode ? 5 : 10;
  const auto [lo_it, hi_it] = std::minmax_element(surface.cost.begin(), surface.cost.end());
  const double lo = *lo_it, hi = *hi_it;
  std::string out = title + "\n";
  const std::string side = style.unicode ? "│" : "|";
  const std::string top = rl::text::repeat(style.unicode ? "─" : "-", surface.cols);
  out += (style.unicode ? "┌" : "+") + top + (style.unicode ? "┐" : "+") + "\n";
  for (int r = 0; r < surface.rows; ++r) {
    out += side;
    for (int c = 0; c < surface.cols; ++c) {
      const double v = surface.cost[static_cast<std::size_t>(r * surface.cols + c)];
      int k = hi > lo ? static_cast<int>((v - lo) / (hi - lo) * levels) : 0;
      k = std::clamp(k, 0, levels - 1);
      out += style.unicode ? kUnicode[k] : kAscii[k];
    }
    out += side + "\n";
  }
  out += (style.unicode ? "└" : "+") + top + (style.unicode ? "┘" : "+") + "\n";
  out += "cost " + rl::text::format_number(lo, 0) + " to " + rl::text::format_number(hi, 0);
  return out;
}

// The numbers: one 4-column cell per grid point, velocity labels on the left, positions below.
std::string value_grid(const rl::lessons::CostSurface& surface, const std::string& title,
                       const rl::text::Style& style) {
  const MountainCar env;
  const double v_lo = env.observation_low(1), v_hi = env.observation_high(1);
  const double x_lo = env.observation_low(0), x_hi = env.observation_high(0);
  const auto [lo_it, hi_it] = std::minmax_element(surface.cost.begin(), surface.cost.end());
  const double lo = *lo_it, hi = *hi_it;
  std::string out = rl::text::styled_text(title, style) + "\n";
  out += "velocity\n";
  for (int r = 0; r < surface.rows; ++r) {
    const double v = v_hi - (r + 0.5) * (v_hi - v_lo) / surface.rows;
    out += fmt::format("{:+.4f} {}", v, style.unicode ? "│" : "|");
    for (int c = 0; c < surface.cols; ++c) {
      const double cost = surface.cost[static_cast<std::size_t>(r * surface.cols + c)];
      std::string cell = rl::text::pad_left(rl::text::format_number(cost, 0), 4);
      if (style.color && hi > lo) {
        // Greyscale heat: dark for cheap (near the goal), bright for costly.
        const int grey = 232 + static_cast<int>((cost - lo) / (hi - lo) * 23.0);
        cell = rl::text::paint(cell, fmt::format("48;5;{};38;5;{}", grey, grey > 245 ? 16 : 255),
                               style);
      }
      out += cell;
    }
    out += "\n";
  }
  out += "        " + std::string(style.unicode ? "└" : "+") +
         rl::text::repeat(style.unicode ? "─" : "-", 4 * surface.cols) + "\n";
  // Position labels at the first, middle and last cell centres.
  const double dx = (x_hi - x_lo) / surface.cols;
  std::string labels(static_cast<std::size_t>(9 + 4 * surface.cols), ' ');
  auto place = [&](int c, const std::string& text) {
    const std::size_t at = static_cast<std::size_t>(9 + 4 * c + 4) - text.size();
    labels.replace(at, text.size(), text);
  };
  place(0, fmt::format("{:.2f}", x_lo + 0.5 * dx));
  place(surface.cols / 2, fmt::format("{:.2f}", x_lo + (surface.cols / 2 + 0.5) * dx));
  place(surface.cols - 1, fmt::format("{:.2f}", x_lo + (surface.cols - 0.5) * dx));
  while (!labels.empty() && labels.back() == ' ') labels.pop_back();
  out += labels + "  position";
  return out;
}

std::string surface_csv(const rl::lessons::CostSurface& surface) {
  const MountainCar env;
  const double v_lo = env.observation_low(1), v_hi = env.observation_high(1);
  const double x_lo = env.observation_low(0), x_hi = env.observation_high(0);
  std::string csv = "velocity,position,cost_to_go\n";
  for (int r = 0; r < surface.rows; ++r) {
    const double v = v_hi - (r + 0.5) * (v_hi - v_lo) / surface.rows;
    for (int c = 0; c < surface.cols; ++c) {
      const double x = x_lo + (c + 0.5) * (x_hi - x_lo) / surface.cols;
      csv +=
          fmt::format("{},{},{}\n", v, x,
                      surface.cost[static_cast<std::size_t>(r * surface.cols + c)] + 0.0);  // no -0
    }
  }
  return csv;
}

// ---------------------------------------------------------------------------------------------
// Figure 10.1: one run, the surface after each snapshot count.

std::string trace_line(int episode, int t, const rl::deep::SemiGradientUpdate& u,
                       const MountainCar& env) {
  std::string target = u.terminal ? fmt::format("{:.0f}", u.reward)
                                  : fmt::format("{:.0f} + {:g}*q(S',{})", u.reward, u.discount,
                                                env.action_name(u.next_action));
  return fmt::format("  ep {} t {:>3}  q(S,{}) {:+.3f} -> {:+.3f}   target = {} = {:+.3f}", episode,
                     t, env.action_name(u.action), u.old_value, u.new_value, target, u.target);
}

rl::lessons::SurfaceFigure print_surfaces(rl::cli::Output& out, const Settings& settings,
                                          const std::vector<int>& counts, double alpha) {
  const rl::lessons::FaSettings& s = settings.fa;
  out.heading(
      "Mountain Car with tile coding - Sutton & Barto, Example 10.1 / Figure 10.1",
      fmt::format("MountainCar-v0 dynamics: x in [-1.2, 0.6], v in [-0.07, 0.07], -1 per step\n"
                  "{}; {} tilings of {}x{} tiles ({} offsets)\n{}\n"
                  "alpha = {}/{} per weight, epsilon = {}, q_0 = 0 (optimistic), one run",
                  s.time_limit > 0 ? fmt::format("episodes cut at {} steps", s.time_limit)
                                   : std::string("no time limit (the book's)"),
                  s.tilings, s.tiles, s.tiles, s.offsets, tile_range_text(s), number(alpha),
                  s.tilings, number(s.epsilon)));
  out.formula("w <- w + alpha [ R + gamma q(S',A',w) - q(S,A,w) ] grad q(S,A,w)      (10.1)");
  out.formula("q(s,a,w) = sum of w[i,a] over the active tile i of each tiling, so grad q = x(s,a)");
  out.line();

  rl::lessons::SurfaceFigure f =
      rl::lessons::figure_10_1(s, alpha, counts, out.trace() ? kTracedUpdates : 0);
  if (out.trace()) {
    const rl::deep::MountainCar env;
    for (std::size_t t = 0; t < f.traced.size(); ++t) {
      out.line(trace_line(1, static_cast<int>(t + 1), f.traced[t], env));
    }
    out.line(
        fmt::format("  ... (the first 20 updates) episode 1 took {} steps", f.first_episode_steps));
  }
  if (out.options().step) {
    for (std::size_t i = 0; i < counts.size(); ++i) {
      out.line(fmt::format("episode {}: {} steps", counts[i], f.lengths[i]));
      out.pause(fmt::format("episode {}", counts[i]));
    }
  }
  const std::vector<rl::lessons::CostSurface>& overviews = f.overviews;
  const std::vector<rl::lessons::CostSurface>& surfaces = f.surfaces;
  const std::vector<int>& lengths = f.lengths;
  // An overview like the book's row of surfaces: small shade maps side by side.
  for (std::size_t i = 0; i < overviews.size(); i += 5) {
    std::vector<std::string> blocks;
    for (std::size_t j = i; j < std::min(overviews.size(), i + 5); ++j) {
      blocks.push_back(shade_map(overviews[j], fmt::format("episode {}", counts[j]), out.style()));
    }
    out.print(rl::text::side_by_side(blocks, 2) + "\n\n");
  }
  out.line("  (position across, velocity down from +0.07 to -0.07; darker = costlier)");
  if (s.tile_range == "book") {
    out.line("  (the book's tiles end at the goal x = 0.5: cells past it show the values at 0.5)");
  }
  out.line();
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const std::string title =
        fmt::format("Cost-to-go -max_a q(x, v) after {} episode{} (episode {} took {} steps)",
                    counts[i], counts[i] == 1 ? "" : "s", counts[i], lengths[i]);
    out.print(value_grid(surfaces[i], title, out.style()) + "\n\n");
    out.csv(fmt::format("Figure 10.1 cost-to-go after {} episodes", counts[i]),
            surface_csv(surfaces[i]));
  }
  out.notice(
      "after one episode the surface is nearly flat except along the path the car took: "
      "q_0 = 0 is optimistic (every true value is negative), so each visited tile becomes "
      "costlier and the greedy policy goes somewhere new; it explores with epsilon = 0. With "
      "more episodes a spiral appears: the cost is highest at the bottom of the valley at rest "
      "and falls towards the goal (high x, v > 0) along the band of states that swing back and "
      "forth with growing energy; corners never visited keep cost 0. Tile coding generalizes: "
      "one update changes the value of every state that shares a tile with S.");
  return f;
}

// ---------------------------------------------------------------------------------------------
// Figure 10.2: steps per episode for three step sizes.

void print_alpha_curves(rl::cli::Output& out, const Settings& settings, double extra_alpha) {
  const rl::lessons::FaSettings& s = settings.fa;
  const int episodes = settings.episodes > 0 ? settings.episodes : (out.quick() ? 100 : 500);
  const int runs = settings.runs > 0 ? settings.runs : (out.quick() ? 2 : 10);
  std::vector<double> alphas = {0.1, 0.2, 0.5};
  if (std::find(alphas.begin(), alphas.end(), extra_alpha) == alphas.end()) {
    alphas.push_back(extra_alpha);
  }
  out.heading("Step sizes - Sutton & Barto, Figure 10.2",
              fmt::format("steps per episode, mean over {} runs of {} episodes (the book: 100 "
                          "runs); {} tilings, epsilon = {}\n{}",
                          runs, episodes, s.tilings, number(s.epsilon), tile_range_text(s)));
  const std::vector<rl::lessons::AlphaCurve> curves =
      rl::lessons::figure_10_2(s, alphas, episodes, runs);
  std::vector<rl::text::Series> series;
  for (const rl::lessons::AlphaCurve& c : curves) {
    series.push_back(
        {.name = fmt::format("alpha={}/{}", number(c.alpha), s.tilings), .y = c.mean, .x = {}});
  }
  out.chart(series, {.title = "Figure 10.2: Mountain Car steps per episode (mean over runs)",
                     .x_label = "episode",
                     .y_label = "steps",
                     .width = 96,
                     .height = 16,
                     .y_min = 100.0,
                     .y_max = 500.0});
  out.line("  (y from 100 to 500 steps; the first episodes are longer, see the table)");
  out.line();
  rl::text::Table table;
  table.title = "Figure 10.2 summary: mean steps per episode";
  table.columns = {"episode 1", "episodes 1-50", fmt::format("last {}", std::min(100, episodes)),
                   "solved (< 200)?"};
  table.row_label_header = "alpha";
  table.precision = {0, 1, 1};
  for (const rl::lessons::AlphaCurve& c : curves) {
    table.add_row(fmt::format("{}/{}", number(c.alpha), s.tilings),
                  {c.mean.front(), c.first50, c.last, std::string(c.last < 200.0 ? "yes" : "no")});
  }
  out.table(table);
  std::string solved;
  for (const rl::lessons::AlphaCurve& c : curves) {
    if (c.last < 200.0) {
      solved += fmt::format("{}{}/{}", solved.empty() ? "" : ", ", number(c.alpha), s.tilings);
    }
  }
  out.notice(fmt::format(
      "the larger step sizes learn faster here: alpha = 0.5/8 ends near {:.0f} steps per "
      "episode, 0.1/8 near {:.0f}. Each update moves q(S,A) by alpha times the TD error, spread "
      "over the {} active tiles; much larger steps (try --alpha 1) make the values jump. Fewer "
      "than 200 steps per episode on average over the last {} episodes: {}.",
      curves[2].last, curves[0].last, s.tilings, std::min(100, episodes),
      solved.empty() ? "none" : solved));
}

// ---------------------------------------------------------------------------------------------
// One step of each control environment, to check by hand.

void print_control_steps(rl::cli::Output& out,
                         const std::vector<rl::lessons::ControlStepExample>& examples) {
  out.heading("The control environments, one step by hand",
              "A fixed state s and action a, the documented equations with this step's numbers, "
              "and the\nenvironment's s' and reward. CartPole, Acrobot and Pendulum are the "
              "environments of lesson-dqn,\nlesson-pg and lesson-actor-critic.");
  for (const rl::lessons::ControlStepExample& e : examples) {
    std::string names;
    std::string values;
    for (std::size_t i = 0; i < e.variables.size(); ++i) {
      names += (i ? ", " : "") + e.variables[i];
      values += (i ? ", " : "") + fmt::format("{:.6g}", e.state[i] + 0.0);
    }
    out.line(rl::text::styled_text(e.environment, out.style()) +
             fmt::format(":  s = ({}) = ({}),  {}", names, values, e.action));
    for (const std::string& equation : e.equations) out.line("    " + equation);
    std::string next;
    for (std::size_t i = 0; i < e.next.size(); ++i) {
      next += (i ? ", " : "") + fmt::format("{:.6g}", e.next[i] + 0.0);
    }
    out.line(fmt::format("  s' = ({}),  reward = {:g},  {}", next, e.reward,
                         e.terminated ? "terminated" : "not terminated"));
    out.line();
  }
}

// ---------------------------------------------------------------------------------------------
// The learned greedy policy on the hill.

void print_greedy_episode(rl::cli::Output& out, const Settings& settings,
                          const SemiGradientSarsa& agent) {
  out.heading("The learned greedy policy",
              "one episode from a usual start, acting greedily on q (epsilon = 0)");
  const rl::lessons::GreedyEpisode g =
      rl::lessons::greedy_episode(settings.fa, agent, !out.style().unicode);
  for (const std::string& frame : g.frames) out.print(frame + "\n");

  // Every turning point: where the car stops and rolls back.
  const MountainCar env;
  rl::text::Table turns;
  turns.title = "Turning points of the greedy episode (the velocity changes sign)";
  turns.columns = {"step", "position", "velocity", "height", "action"};
  turns.precision = {0, 3, 4, 3};
  for (const rl::lessons::TurningPoint& t : g.turns) {
    turns.add_row({static_cast<double>(t.step), t.position, t.velocity,
                   MountainCar::height(t.position), env.action_name(t.action)});
  }
  out.table(turns);
  const std::vector<double>& positions = g.positions;
  // The position over time, at most 80 samples.
  std::vector<double> sampled;
  const std::size_t stride = (positions.size() + 79) / 80;
  for (std::size_t t = 0; t < positions.size(); t += stride) sampled.push_back(positions[t]);
  out.line(fmt::format("position over time: {}", rl::text::sparkline(sampled, out.style())));
  out.line(fmt::format("{} after {} steps, from x = {:.3f}",
                       g.reached_goal ? "reached the goal" : "did not reach the goal",
                       g.actions.size(), positions.front()));
  out.line();
  out.notice(fmt::format(
      "the engine is too weak to climb the right hill directly, so the greedy policy rocks the "
      "car: it turns back {} time(s) here, each swing higher than the last, until gravity and "
      "the engine together carry it over the top. Nothing in the algorithm knows about energy: "
      "the policy is only argmax_a q(s,a,w), learned from -1 per step.",
      turns.rows.size()));
}

int run_lesson_fa(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-fa",
                         "Function approximation: semi-gradient SARSA with tile coding on "
                         "Mountain Car (S&B Fig 10.1, 10.2)");
  Settings s;
  app.add_count("--episodes", s.episodes,
                "Episodes per run of Figure 10.2 (default 500; 100 with --quick)", 1, 1000000);
  app.add_count("--runs", s.runs, "Runs of Figure 10.2 (default 10, 2 with --quick; the book: 100)",
                1, 100000);
  app.add_real("--alpha", s.alpha, "Step size of Fig 10.1 (0.5 = 0.5/8 a weight), also in Fig 10.2",
               1e-6, 1.0);
  app.add_probability("--epsilon", s.fa.epsilon, "Exploration (default 0, as in the book)");
  app.add_count("--tilings", s.fa.tilings, "Number of tilings", 1, TileCoder::kMaxTilings);
  app.add_count("--tiles", s.fa.tiles, "Tiles per dimension of each tiling", 1, 100);
  app.add_choice("--offsets", s.fa.offsets, "Tiling offsets", {"asymmetric", "uniform"});
  app.add_choice("--tile-range", s.fa.tile_range,
                 "Position range the tiles span: book (Example 10.1's 8x/(0.5+1.2): [-1.2, 0.5]) "
                 "or full ([-1.2, 0.6])",
                 {"book", "full"});
  app.add_count("--time-limit", s.fa.time_limit,
                "Cut episodes at N steps (0: never, as the book; 200: MountainCar-v0)", 0, 1000000);
  app.add_text("--snapshots", s.snapshots,
               "Episode counts of the Figure 10.1 surfaces (1,12,104 with --quick)");
  app.add_count("--threads", s.fa.threads, "Worker threads (the results do not depend on it)", 1,
                256);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  // Every flag is checked before anything is printed.
  std::vector<int> counts = parse_snapshots(s.snapshots);
  if (out.quick() && s.snapshots == Settings{}.snapshots) counts = {1, 12, 104};
  const double alpha = s.alpha;
  s.fa.seed = out.seed();
  const int features = rl::lessons::mountain_car_coder(s.fa).num_features();
  (void)SemiGradientSarsa(rl::lessons::mountain_car_coder(s.fa), 3,
                          {.alpha = alpha, .epsilon = s.fa.epsilon});  // the agent's options
  const std::vector<rl::lessons::ControlStepExample> steps = rl::lessons::control_step_examples();

  out.heading("Function approximation (Sutton & Barto, chapter 10)",
              fmt::format("From tables to features: q(s,a) = w^T x(s,a), learned by "
                          "semi-gradient SARSA, with tile coding\nturning the continuous "
                          "Mountain Car state into {} active features out of {} per action",
                          s.fa.tilings, features));
  print_control_steps(out, steps);
  out.pause("one step by hand");
  const rl::lessons::SurfaceFigure surfaces = print_surfaces(out, s, counts, alpha);
  out.pause("Figure 10.1");
  print_alpha_curves(out, s, alpha);
  out.pause("Figure 10.2");
  print_greedy_episode(out, s, surfaces.agent);
  return 0;
}

// The tour's picture: Fig 10.2's steps per episode on Mountain Car for two step sizes, with the
// lesson's default tiling (one run of 100 episodes each).
void preview_fa(rl::cli::Output& out) {
  rl::lessons::FaSettings settings;
  settings.seed = out.seed();
  std::vector<rl::text::Series> series;
  for (const rl::lessons::AlphaCurve& c : rl::lessons::figure_10_2(settings, {0.1, 0.5}, 100, 1)) {
    series.push_back({.name = fmt::format("alpha = {}/8", number(c.alpha)), .y = c.mean, .x = {}});
  }
  out.line(rl::text::render_line_chart(
      series,
      {.title = "Mountain Car, tile-coded semi-gradient SARSA (Fig 10.2, one run): steps per "
                "episode",
       .x_label = "episode",
       .y_label = "",
       .width = 96,
       .height = 5},
      out.style()));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-fa",
     .summary = "Function approximation: tile-coding semi-gradient SARSA on Mountain Car",
     .figure = "S&B Fig 10.1, 10.2",
     .run = run_lesson_fa,
     .order = 50,
     .preview = preview_fa}};

}  // namespace
