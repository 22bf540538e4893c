// lesson-dyna: planning with a learned model (Sutton & Barto chapter 8).
//
// Sections: Dyna-Q on the Dyna maze, steps per episode for n = 0, 5 and 50 planning steps
// (Example 8.1, Figure 8.2); the greedy policies of a planning and a non-planning agent after two
// episodes (Figure 8.3) and the learned values; Dyna-Q against Dyna-Q+ on the blocking maze
// (Example 8.2, Figure 8.4) and the shortcut maze (Example 8.3, Figure 8.5); prioritized sweeping
// against Dyna-Q, updates until the greedy path is optimal (Example 8.4). `--map FILE` runs the
// first two sections on any gridworld map.
//
// Each section is a function that computes (declared in lesson_dyna.hpp, tested in
// tests/lessons/lesson_dyna_test.cpp) and one that prints. Averaged experiments run on --threads
// threads. Run r of a curve draws from its own stream derive_seed(derive_seed(seed, curve), r)
// and the runs are summed in run order, so the numbers do not depend on the thread count.
#include "lessons/lesson_dyna.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/grid_csv.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/reachability.hpp"
#include "tabular/changing_environment.hpp"
#include "tabular/dyna_q.hpp"
#include "tabular/dyna_q_plus.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/prioritized_sweeping.hpp"
#include "tabular/update_trace.hpp"

namespace {

using rl::Action;
using rl::Rng;
using rl::State;
using rl::mdp::FiniteMdp;
using rl::mdp::MdpEnvironment;
using rl::tabular::DynaQ;
using rl::tabular::DynaQPlus;
using rl::tabular::PrioritizedSweeping;
using rl::tabular::Update;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Curves, numbered for their random streams.
enum Curve : std::uint64_t {
  kStepsPerEpisode = 100,
  kPolicies = 200,
  kBlocking = 300,
  kShortcut = 400,
  kSweeping = 500,
};

Rng run_rng(std::uint64_t seed, std::uint64_t curve, int run) {
  return Rng(rl::derive_seed(rl::derive_seed(seed, curve), static_cast<std::uint64_t>(run)));
}

// The states with d0(s) > 0.
std::vector<State> start_states(const FiniteMdp& mdp) {
  std::vector<State> starts;
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.start_distribution()(s) > 0.0) starts.push_back(s);
  }
  return starts;
}

// Steps of the greedy path (first maximum on ties) from `start` in a deterministic maze; −1 when
// it loops.
int greedy_path_length(const FiniteMdp& mdp, const rl::mdp::ActionValues& q, State start) {
  State s = start;
  for (int t = 0; t <= mdp.num_states(); ++t) {
    if (mdp.is_terminal(s)) return t;
    Action best = mdp.legal_actions(s).front();
    for (const Action a : mdp.legal_actions(s)) {
      if (q(s, a) > q(s, best)) best = a;
    }
    s = mdp.outcomes(s, best).front().next;
  }
  return -1;
}

// A section's Dyna-Q options, with n planning steps.
template <class Settings>
rl::tabular::DynaQOptions dyna_q_options(const Settings& s, int n) {
  return {.alpha = s.alpha, .gamma = s.gamma, .epsilon = s.epsilon, .planning_steps = n};
}

// The Dyna maze at a finer grid: every cell becomes rows × cols cells (S at the top left of its
// block, G at the top right of its block, the maze's corner).
FiniteMdp scaled_dyna_maze(int rows, int cols) {
  rl::mdp::GridworldMap map = rl::mdp::dyna_maze_map();
  std::vector<std::string> grid;
  for (std::size_t r = 0; r < map.grid.size(); ++r) {
    for (int i = 0; i < rows; ++i) {
      std::string line;
      for (const char c : map.grid[r]) {
        for (int j = 0; j < cols; ++j) {
          char cell = c;
          if (c == 'S' && !(i == 0 && j == 0)) cell = '.';
          if (c == 'G' && !(i == 0 && j == cols - 1)) cell = '.';
          line += cell;
        }
      }
      grid.push_back(std::move(line));
    }
  }
  map.grid = std::move(grid);
  map.name = fmt::format("Dyna maze x{}", rows * cols);
  return rl::mdp::build_gridworld(map);
}

// The median of the runs' counts; a run that never got there (NaN) counts as larger than any.
// NaN when half of the runs or more never got there.
double median_of_runs(std::vector<double> counts) {
  std::sort(counts.begin(), counts.end(), [](double a, double b) {
    return std::isnan(b) ? !std::isnan(a) : (!std::isnan(a) && a < b);
  });
  const std::size_t n = counts.size();
  const double upper = counts[n / 2];
  if (n % 2 == 1) return upper;
  return 0.5 * (counts[n / 2 - 1] + upper);  // NaN if either is
}

}  // namespace

namespace rl::lessons {

// ---------------------------------------------------------------------------------------------
// Example 8.1, Figure 8.2: steps per episode for n = 0, 5, 50

std::vector<DynaStepsCurve> dyna_steps_figure(const FiniteMdp& maze,
                                              const DynaStepsSettings& settings) {
  std::vector<DynaStepsCurve> curves;
  for (const int n : settings.planning_steps) {
    std::vector<int> truncated_per_run(static_cast<std::size_t>(settings.runs), 0);
    DynaStepsCurve c{.planning_steps = n, .mean_steps = {}, .truncated = 0};
    c.mean_steps = cli::mean_of_runs(
        settings.runs, settings.episodes, settings.threads, [&](int r, std::vector<double>& steps) {
          MdpEnvironment env(maze);
          Rng rng = run_rng(settings.seed, kStepsPerEpisode + static_cast<std::uint64_t>(n), r);
          DynaQ agent(env, dyna_q_options(settings, n));
          for (int e = 0; e < settings.episodes; ++e) {
            const tabular::EpisodeStats stats =
                tabular::run_episode(env, agent, rng, {.max_steps = settings.max_steps});
            steps[static_cast<std::size_t>(e)] = stats.steps;
            if (stats.truncated) ++truncated_per_run[static_cast<std::size_t>(r)];
          }
        });
    for (const int t : truncated_per_run) c.truncated += t;
    curves.push_back(std::move(c));
  }
  return curves;
}

// ---------------------------------------------------------------------------------------------
// Figure 8.3: the greedy policies after two episodes; the learned values at the end

DynaPolicies dyna_policies(const FiniteMdp& maze, const DynaPoliciesSettings& settings,
                           const DynaPoliciesObserver& observer) {
  const int n = settings.planning_steps;
  MdpEnvironment env0(maze);
  MdpEnvironment envn(maze);
  Rng rng0 = run_rng(settings.seed, kPolicies, 0);
  Rng rngn = run_rng(settings.seed, kPolicies, 1);
  DynaQ plain(env0, dyna_q_options(settings, 0));
  DynaQ planner(envn, dyna_q_options(settings, n));
  bool tracing = false;
  // The planning updates of a step happen inside update(), before the loop reports the real
  // one: keep them and hand them over after it, in the order of the book's box.
  std::vector<Update> planned;
  planner.set_planning_observer([&](const Update& u) {
    if (tracing) planned.push_back(u);
  });
  auto trace = [&](int episode, int planning_steps) {
    return [&, episode, planning_steps](const tabular::StepInfo& info) {
      if (!tracing) return;
      observer.on_step(episode, planning_steps, info, planned);
      planned.clear();
    };
  };

  DynaPolicies result;
  result.planning_steps = n;
  result.shown_episode = settings.shown_episode;
  for (int e = 1; e <= settings.episodes; ++e) {
    tracing = observer.on_step && e <= observer.trace_episodes;
    const int steps0 = tabular::run_episode_with(env0, plain, rng0, trace(e, 0),
                                                 {.max_steps = settings.max_steps}, e - 1)
                           .steps;
    const int stepsn = tabular::run_episode_with(envn, planner, rngn, trace(e, n),
                                                 {.max_steps = settings.max_steps}, e - 1)
                           .steps;
    if (e == settings.shown_episode) {
      result.plain_q = plain.q();
      result.planner_q = planner.q();
      result.plain_steps = steps0;
      result.planner_steps = stepsn;
    }
    if (observer.on_episode) observer.on_episode(e, plain.q(), steps0, planner.q(), stepsn);
  }
  result.planner_final_q = planner.q();
  result.planner_updates = planner.updates();
  result.planner_real_steps = planner.real_steps();
  result.plain_updates = plain.updates();
  return result;
}

// ---------------------------------------------------------------------------------------------
// Examples 8.2 and 8.3, Figures 8.4 and 8.5: a world that changes

ChangingMaze changing_maze_figure(const ChangingMazeSettings& settings) {
  using mdp::DynaMazeVariant;
  const FiniteMdp before = mdp::dyna_maze(settings.blocking ? DynaMazeVariant::blocking_before
                                                            : DynaMazeVariant::shortcut_before);
  const FiniteMdp after = mdp::dyna_maze(settings.blocking ? DynaMazeVariant::blocking_after
                                                           : DynaMazeVariant::shortcut_after);
  const State start = start_states(after).front();
  const tabular::ChangingEnvironmentOptions change{.total_steps = settings.total_steps,
                                                   .switch_step = settings.switch_step};
  const std::uint64_t curve = settings.blocking ? kBlocking : kShortcut;
  // Every action is legal in every state for the agents: a wall cell of one maze is a free cell
  // of the other (the mazes share their state numbers), and the agents keep their tables.
  const int states = before.num_states();
  const int actions = before.num_actions();
  struct Run {
    std::vector<double> cumulative;
    int greedy_steps = -1;
  };
  // `make_agent()` builds a fresh agent; run r draws from run r of `stream`.
  auto runs_of = [&](const std::string& name, std::uint64_t stream, const auto& make_agent) {
    const std::vector<Run> runs =
        cli::for_each_run<Run>(settings.runs, settings.threads, [&](int r) {
          MdpEnvironment env_before(before);
          MdpEnvironment env_after(after);
          Rng rng = run_rng(settings.seed, stream, r);
          auto agent = make_agent();
          Run run;
          run.cumulative =
              tabular::cumulative_reward_with_change(env_before, env_after, agent, rng, change);
          run.greedy_steps = greedy_path_length(after, agent.q(), start);
          return run;
        });
    ChangingMazeAgent agent{
        .name = name, .mean_cumulative = {}, .reward_after_switch = {}, .greedy_steps = {}};
    std::vector<std::vector<double>> cumulative;
    for (const Run& run : runs) {
      cumulative.push_back(run.cumulative);
      agent.greedy_steps.push_back(run.greedy_steps);
      agent.reward_after_switch.push_back(
          run.cumulative.back() -
          (settings.switch_step > 0
               ? run.cumulative[static_cast<std::size_t>(settings.switch_step - 1)]
               : 0.0));
    }
    agent.mean_cumulative = cli::mean_of(cumulative);
    return agent;
  };
  ChangingMaze result;
  result.dyna_q = runs_of("Dyna-Q", curve, [&] {
    return DynaQ(states, actions, dyna_q_options(settings, settings.planning_steps));
  });
  result.dyna_q_plus = runs_of("Dyna-Q+", curve + 1, [&] {
    return DynaQPlus(states, actions,
                     {.alpha = settings.alpha,
                      .gamma = settings.gamma,
                      .epsilon = settings.epsilon,
                      .planning_steps = settings.planning_steps,
                      .kappa = settings.kappa});
  });
  return result;
}

// ---------------------------------------------------------------------------------------------
// Example 8.4: prioritized sweeping against Dyna-Q

std::vector<SweepingMaze> sweeping_figure(const SweepingSettings& settings) {
  std::vector<SweepingMaze> result;
  for (std::size_t k = 0; k < settings.scales.size(); ++k) {
    const FiniteMdp maze = scaled_dyna_maze(settings.scales[k].first, settings.scales[k].second);
    const State start = start_states(maze).front();
    SweepingMaze m;
    m.name = fmt::format("{}x{}", maze.grid()->rows, maze.grid()->cols);
    m.states = maze.num_states();
    m.shortest_path = mdp::steps_to_terminal(maze)[static_cast<std::size_t>(start)];
    // The backups an agent has made when its greedy path from S is first as short as it can be,
    // checked before each episode (NaN: not within max_episodes).
    auto until_optimal = [&](auto& agent, MdpEnvironment& env, Rng& rng) {
      for (int e = 0; e < settings.max_episodes; ++e) {
        if (greedy_path_length(maze, agent.q(), start) == m.shortest_path) {
          return static_cast<double>(agent.updates());
        }
        tabular::run_episode(env, agent, rng, {.max_steps = 1'000'000});
      }
      return kNaN;
    };
    const std::vector<std::vector<double>> counts = cli::fill_each_run(
        settings.runs, 2, settings.threads, [&](int r, std::vector<double>& backups) {
          MdpEnvironment env(maze);
          Rng rng = run_rng(settings.seed, kSweeping + 10 * k, r);
          DynaQ dyna(env, dyna_q_options(settings, settings.planning_steps));
          backups[0] = until_optimal(dyna, env, rng);
          Rng rng_ps = run_rng(settings.seed, kSweeping + 10 * k + 1, r);
          PrioritizedSweeping sweeping(env, {.alpha = settings.alpha,
                                             .gamma = settings.gamma,
                                             .epsilon = settings.epsilon,
                                             .planning_steps = settings.planning_steps,
                                             .theta = settings.theta});
          backups[1] = until_optimal(sweeping, env, rng_ps);
        });
    for (const std::vector<double>& c : counts) {
      m.dyna_q_backups.push_back(c[0]);
      m.sweeping_backups.push_back(c[1]);
    }
    m.dyna_q_median = median_of_runs(m.dyna_q_backups);
    m.sweeping_median = median_of_runs(m.sweeping_backups);
    result.push_back(std::move(m));
  }
  return result;
}

}  // namespace rl::lessons

// ---------------------------------------------------------------------------------------------
// The lesson: settings from the command line, and the printing

namespace {

using rl::cli::block_width;
using rl::cli::learned_arrows;
using rl::cli::number;
using rl::cli::print_blocks;
using rl::cli::state_values;

struct Settings {
  int episodes = 50;        // Figure 8.2: episodes per run
  int runs = 30;            // runs of every averaged curve (Figure 8.2: 30)
  double alpha = kNaN;      // NaN: 0.1 on the Dyna maze (the book's), 1 on the other mazes
  double epsilon = 0.1;     // ε of every agent's ε-greedy behaviour
  double gamma = kNaN;      // NaN: the problem's own (0.95 for every maze here)
  std::string map_file;     // --map FILE: Figures 8.2 and 8.3 on this map
  int planning_steps = -1;  // −1: each figure's own n (0, 5, 50 / 10 / 50 / 5)
  double kappa = kNaN;      // NaN: κ = 1e-4 (blocking maze), 1e-3 (shortcut maze)
  int threads = 2;
};

// The problem of the first two sections: the Dyna maze, or a map.
struct Problem {
  FiniteMdp mdp;
  double gamma = 0.95;
  int max_steps = 100000;  // per episode, a guard against episodes that never end
  bool stochastic = false;
  std::vector<std::string> warnings;
  bool is_dyna_maze = true;  // not a --map
};

// ---------------------------------------------------------------------------------------------
// Helpers

// Text with Greek letters and symbols, spelled in ASCII with --ascii.
std::string styled(const rl::cli::Output& out, std::string s) {
  if (out.style().unicode) return s;
  for (std::size_t at = s.find("κ√τ"); at != std::string::npos; at = s.find("κ√τ", at)) {
    s.replace(at, std::string("κ√τ").size(), "kappa sqrt(tau)");
  }
  for (std::size_t at = s.find("κ"); at != std::string::npos; at = s.find("κ", at)) {
    s.replace(at, std::string("κ").size(), "kappa");
  }
  return rl::text::to_ascii(s);
}

// The map alone: labels, walls and terminals, no arrows.
std::string layout(const FiniteMdp& mdp, const std::string& title, const rl::text::Style& style) {
  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  const std::vector<std::uint16_t> none(static_cast<std::size_t>(shape.rows * shape.cols), 0);
  return rl::text::render_policy_grid(shape, none, title, style);
}

// A trace line's labels: state names and arrows for the move actions.
rl::tabular::TraceLabels trace_labels(const rl::cli::Output& out, const FiniteMdp& mdp) {
  return {.state = [&mdp](State s) { return mdp.state_name(s); },
          .action =
              [&mdp, &out](Action a) {
                const std::string name = mdp.action_name(a);
                if (name == "up") return std::string(out.glyph("↑", "^"));
                if (name == "down") return std::string(out.glyph("↓", "v"));
                if (name == "left") return std::string(out.glyph("←", "<"));
                if (name == "right") return std::string(out.glyph("→", ">"));
                return name;
              },
          .unicode = out.style().unicode,
          .precision = 4};
}

// ---------------------------------------------------------------------------------------------
// Example 8.1, Figure 8.2: steps per episode for n = 0, 5, 50

std::vector<int> figure_8_2_planning(const Settings& s) {
  if (s.planning_steps < 0) return {0, 5, 50};
  if (s.planning_steps == 0) return {0};
  return {0, s.planning_steps};
}

// A steps-per-episode curve from episode 2 on, as the book draws Figure 8.2.
rl::text::Series from_episode_2(const std::string& name, const std::vector<double>& curve) {
  rl::text::Series line{.name = name, .y = {}, .x = {}};
  for (std::size_t e = 1; e < curve.size(); ++e) {
    line.x.push_back(static_cast<double>(e + 1));
    line.y.push_back(curve[e]);
  }
  return line;
}

}  // namespace

// Figure 8.2: the curves from episode 2 on as a chart, and a table of a few episodes.
void rl::lessons::print_steps_chart(rl::cli::Output& out, const std::vector<DynaStepsCurve>& curves,
                                    int episodes, int runs) {
  std::vector<rl::text::Series> series;
  for (const rl::lessons::DynaStepsCurve& c : curves) {
    series.push_back(
        from_episode_2(fmt::format("{} planning steps", c.planning_steps), c.mean_steps));
  }
  if (episodes >= 2) {
    out.chart(series, {.title = fmt::format("Steps per episode (episodes 2-{}, mean of {} runs)",
                                            episodes, runs),
                       .x_label = "episode",
                       .y_label = "steps per episode",
                       .height = 14});
  }

  rl::text::Table table;
  table.title = "Mean steps per episode (Figure 8.2)";
  table.row_label_header = "episode";
  for (const rl::lessons::DynaStepsCurve& c : curves) {
    table.columns.push_back(fmt::format("n = {}", c.planning_steps));
  }
  table.default_precision = 1;
  auto add_row = [&](int episode) {
    std::vector<rl::text::Cell> row;
    for (const rl::lessons::DynaStepsCurve& c : curves) {
      row.emplace_back(c.mean_steps[static_cast<std::size_t>(episode - 1)]);
    }
    table.add_row(std::to_string(episode), std::move(row));
  };
  for (const int e : {1, 2, 3, 4, 5, 10, 20, 30, 40, 50, 100, 200, 500, 1000}) {
    if (e > episodes) break;
    add_row(e);
  }
  if (episodes > 50 && episodes != 100 && episodes != 200 && episodes != 500 && episodes != 1000) {
    add_row(episodes);
  }
  out.table(table);
}

namespace {

void print_steps_per_episode(rl::cli::Output& out, const Problem& p, const Settings& s,
                             double alpha) {
  const std::vector<int> ns = figure_8_2_planning(s);
  std::string n_list;
  for (const int n : ns) n_list += (n_list.empty() ? "" : ", ") + std::to_string(n);
  out.heading("Dyna-Q: steps per episode (S&B Example 8.1, Figure 8.2)");
  if (p.is_dyna_maze) {
    out.line(fmt::format("  {}: from S to G, +1 on reaching G and 0 otherwise.", p.mdp.name()));
  } else {
    out.line(fmt::format("  {}:", p.mdp.name()));
    out.line("  from the start to a terminal cell, with the map's rewards.");
  }
  out.line("  Q starts at 0 and ties are broken at random.");
  out.line(styled(out, fmt::format("  γ = {}, α = {}, ε = {}; {} episodes, mean of {} runs; "
                                   "n = {} planning steps.",
                                   number(p.gamma), number(alpha), number(s.epsilon), s.episodes,
                                   s.runs, n_list)));
  out.line();
  out.formula(styled(out,
                     "direct RL:  Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − Q(S,A) ]     (6.8)\n"
                     "    model:      Model(S,A) ← R, S′           (the world is deterministic)\n"
                     "    planning:   n times: S ← a random observed state, A ← an action taken "
                     "in S,\n"
                     "                R, S′ ← Model(S,A),  and the same Q-learning update"));

  const std::vector<rl::lessons::DynaStepsCurve> curves =
      rl::lessons::dyna_steps_figure(p.mdp, {.planning_steps = ns,
                                             .alpha = alpha,
                                             .gamma = p.gamma,
                                             .epsilon = s.epsilon,
                                             .runs = s.runs,
                                             .episodes = s.episodes,
                                             .max_steps = p.max_steps,
                                             .seed = out.seed(),
                                             .threads = s.threads});
  rl::lessons::print_steps_chart(out, curves, s.episodes, s.runs);
  int truncated = 0;
  for (const rl::lessons::DynaStepsCurve& c : curves) truncated += c.truncated;
  if (truncated > 0) {
    out.line(fmt::format("  {} episodes were cut at the {}-step limit.", truncated, p.max_steps));
  }
  out.pause("Figure 8.2");
}

// ---------------------------------------------------------------------------------------------
// Figure 8.3: the greedy policies after two episodes; the learned values at the end

// The two agents' greedy arrows side by side (none where a state's values are all still equal).
void print_policy_pair(rl::cli::Output& out, const FiniteMdp& mdp, int n, int episode,
                       const rl::mdp::ActionValues& plain_q, int plain_steps,
                       const rl::mdp::ActionValues& planner_q, int planner_steps) {
  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  auto block = [&](const rl::mdp::ActionValues& q, const std::string& title) {
    const std::vector<std::uint16_t> arrows = learned_arrows(mdp, q, 0.0);
    return out.policy_grid_block(shape, arrows, title, rl::cli::policy_cells(mdp, arrows));
  };
  print_blocks(
      out,
      {block(plain_q, fmt::format("n = 0 after episode {} ({} steps)", episode, plain_steps)),
       block(planner_q,
             fmt::format("n = {} after episode {} ({} steps)", n, episode, planner_steps))},
      {.gap = 4});
}

void print_policies(rl::cli::Output& out, const Problem& p, const Settings& s, double alpha) {
  const int n = s.planning_steps > 0 ? s.planning_steps : 50;
  const int shown = std::min(2, s.episodes);
  const bool step = out.options().step;
  out.heading("Policies of a non-planning and a planning agent (S&B Figure 8.3)");
  out.line(
      fmt::format("  One run each, n = 0 and n = {}, the settings above. Arrows show the "
                  "greedy actions, none where",
                  n));
  out.line(
      fmt::format("  all of a state's action values are still equal. Both then learn on "
                  "to episode {}{}.",
                  s.episodes, step ? " (--step: a picture per episode)" : ""));
  if (out.trace()) {
    out.line(
        fmt::format("  --trace: every update of the first {} episodes, real and planned.", shown));
  }
  out.line();

  // --trace prints every update of the first episodes as it happens, --step each episode's
  // policies.
  const rl::tabular::TraceLabels labels = trace_labels(out, p.mdp);
  rl::lessons::DynaPoliciesObserver observer;
  if (out.trace()) {
    observer.trace_episodes = shown;
    observer.on_step = [&](int episode, int planning_steps, const rl::tabular::StepInfo& info,
                           const std::vector<Update>& planned) {
      if (info.step == 0) out.line(fmt::format("episode {}, n = {}:", episode, planning_steps));
      out.line(fmt::format("  n={} real  {}", planning_steps,
                           rl::tabular::format_update(info.update, labels)));
      for (const Update& u : planned) {
        out.line("      plan  " + rl::tabular::format_update(u, labels));
      }
    };
  }
  if (step) {
    observer.on_episode = [&](int episode, const rl::mdp::ActionValues& plain_q, int plain_steps,
                              const rl::mdp::ActionValues& planner_q, int planner_steps) {
      print_policy_pair(out, p.mdp, n, episode, plain_q, plain_steps, planner_q, planner_steps);
      out.pause(fmt::format("episode {}", episode));
    };
  }
  const rl::lessons::DynaPolicies result = rl::lessons::dyna_policies(p.mdp,
                                                                      {.planning_steps = n,
                                                                       .alpha = alpha,
                                                                       .gamma = p.gamma,
                                                                       .epsilon = s.epsilon,
                                                                       .episodes = s.episodes,
                                                                       .shown_episode = shown,
                                                                       .max_steps = p.max_steps,
                                                                       .seed = out.seed()},
                                                                      observer);
  if (!step) {  // Figure 8.3
    print_policy_pair(out, p.mdp, n, shown, result.plain_q, result.plain_steps, result.planner_q,
                      result.planner_steps);
  }

  // The learned values and policy of the planning agent, with fewer digits if the grid is wide.
  const std::string title = styled(
      out, fmt::format("n = {} after {} episodes: max_a Q(s,a) and greedy actions", n, s.episodes));
  const rl::mdp::Values v = state_values(p.mdp, result.planner_final_q);
  const std::vector<double> values = rl::cli::values_on_grid(p.mdp, v);
  const std::vector<std::uint16_t> arrows = learned_arrows(p.mdp, result.planner_final_q, 0.0);
  out.grid_csv(
      fmt::format("n = {} after {} episodes: max_a Q(s,a) and greedy actions", n, s.episodes),
      rl::cli::value_policy_cells(p.mdp, v, arrows));
  const rl::text::GridShape shape = rl::cli::grid_shape(p.mdp);
  std::string picture;
  for (int precision = 3; precision >= 0; --precision) {
    picture = rl::text::render_value_policy_grid(
        shape, values, arrows, {.title = title, .precision = precision, .heat = true}, out.style());
    if (block_width(picture) <= 100) break;
  }
  if (block_width(picture) <= 100) {
    out.print(picture);
  } else {
    out.line(
        fmt::format("  ({} columns are too many to draw the values in 100 columns.)", shape.cols));
  }
  out.line();
  out.line(styled(out, fmt::format("  {} Q backups for n = {} ({} real steps), {} for n = 0.",
                                   result.planner_updates, n, result.planner_real_steps,
                                   result.plain_updates)));
  out.line();
  out.pause("Figure 8.3");
}

// ---------------------------------------------------------------------------------------------
// Examples 8.2 and 8.3, Figures 8.4 and 8.5: a world that changes

void print_changing_maze(rl::cli::Output& out, const rl::lessons::ChangingMazeSettings& m) {
  using rl::mdp::DynaMazeVariant;
  const FiniteMdp before = rl::mdp::dyna_maze(m.blocking ? DynaMazeVariant::blocking_before
                                                         : DynaMazeVariant::shortcut_before);
  const FiniteMdp after = rl::mdp::dyna_maze(m.blocking ? DynaMazeVariant::blocking_after
                                                        : DynaMazeVariant::shortcut_after);
  const std::string what = m.blocking ? "blocking maze (S&B Example 8.2, Figure 8.4)"
                                      : "shortcut maze (S&B Example 8.3, Figure 8.5)";
  out.heading("Dyna-Q and Dyna-Q+ on the " + what);
  out.line(
      fmt::format("  From S to G, +1 at G, {} time steps, episode after episode. After "
                  "step {} the wall moves:",
                  m.total_steps, m.switch_step));
  out.line(m.blocking ? "  the short way round on the right is blocked, a longer one opens on "
                        "the left."
                      : "  a shortcut opens on the right, and the long way on the left stays "
                        "open.");
  out.line(styled(out, fmt::format("  n = {}, α = {} (the maze is deterministic), ε = {}, γ = {}, "
                                   "κ = {};",
                                   m.planning_steps, number(m.alpha), number(m.epsilon),
                                   number(m.gamma), number(m.kappa))));
  out.line(
      fmt::format("  mean of {} runs. (The switch waits for the episode under way to end: "
                  "the agent may stand",
                  m.runs));
  out.line("  where the new wall goes.)");
  out.line();
  out.formula(styled(out,
                     "Dyna-Q+:  Q(S,A) ← Q(S,A) + α [ R + κ√τ + γ max_a Q(S′,a) − Q(S,A) ]"
                     "\n"
                     "    τ = time steps since (S,A) was last tried for real. Actions never "
                     "tried in an observed\n"
                     "    state are planned too, as leading back to it with reward 0 (the "
                     "book's footnote)."));
  print_blocks(
      out,
      {layout(before, fmt::format("steps 1-{}", m.switch_step), out.style()),
       layout(after, fmt::format("steps {}-{}", m.switch_step + 1, m.total_steps), out.style())},
      {.gap = 4});

  const rl::lessons::ChangingMaze result = rl::lessons::changing_maze_figure(m);
  // Every 10th step (and the last) is plenty for a chart 90 columns wide.
  auto thin = [&](const rl::lessons::ChangingMazeAgent& agent) {
    rl::text::Series line{.name = agent.name, .y = {}, .x = {}};
    for (int t = 0; t < m.total_steps; ++t) {
      if ((t + 1) % 10 != 0 && t + 1 != m.total_steps) continue;
      line.x.push_back(t + 1);
      line.y.push_back(agent.mean_cumulative[static_cast<std::size_t>(t)]);
    }
    return line;
  };
  out.chart({thin(result.dyna_q), thin(result.dyna_q_plus)},
            {.title = fmt::format("Cumulative reward on the {} maze (mean of {} runs)",
                                  m.blocking ? "blocking" : "shortcut", m.runs),
             .x_label = "time steps",
             .y_label = "cumulative reward",
             .height = 14});

  rl::text::Table table;
  table.title =
      fmt::format("Cumulative reward on the {} maze", m.blocking ? "blocking" : "shortcut");
  table.row_label_header = "agent";
  table.columns = {fmt::format("at step {}", m.switch_step),
                   fmt::format("at step {}", m.total_steps),
                   fmt::format("last {} steps", std::min(1000, m.total_steps))};
  table.default_precision = 1;
  const std::size_t last = static_cast<std::size_t>(m.total_steps - 1);
  const std::size_t window_start = static_cast<std::size_t>(m.total_steps - 1000);
  for (const rl::lessons::ChangingMazeAgent* agent : {&result.dyna_q, &result.dyna_q_plus}) {
    const std::vector<double>& y = agent->mean_cumulative;
    const double at_switch =
        m.switch_step > 0 ? y[static_cast<std::size_t>(m.switch_step - 1)] : 0.0;
    const double before_window = m.total_steps > 1000 ? y[window_start - 1] : 0.0;
    table.add_row(agent->name, {at_switch, y[last], y[last] - before_window});
  }
  out.table(table);
  out.pause(m.blocking ? "Figure 8.4" : "Figure 8.5");
}

// ---------------------------------------------------------------------------------------------
// Example 8.4: prioritized sweeping against Dyna-Q

// Prioritized sweeping's threshold, as the heading writes it.
constexpr double kTheta = 1e-4;
constexpr const char* kThetaText = "1e-4";

void print_prioritized_sweeping(rl::cli::Output& out, const rl::lessons::SweepingSettings& s) {
  out.heading("Prioritized sweeping against Dyna-Q (S&B Example 8.4)");
  out.line(
      "  The Dyna maze at finer grids (each cell split in two, then in four). Count the Q "
      "backups until");
  out.line(
      "  the greedy path from S is as short as breadth-first search says: the median over "
      "the runs.");
  out.line(styled(out, fmt::format("  Both make at most n = {} updates per real step; α = {} (the "
                                   "maze is deterministic),",
                                   s.planning_steps, number(s.alpha))));
  out.line(styled(
      out, fmt::format("  ε = {}, θ = {}; {} runs, each at most {} episodes.", number(s.epsilon),
                       s.theta == kTheta ? std::string(kThetaText) : number(s.theta), s.runs,
                       s.max_episodes)));
  out.line();
  out.formula(styled(out,
                     "real step:  Model(S,A) ← R, S′;  P ← | R + γ max_a Q(S′,a) − Q(S,A) |\n"
                     "                if P > θ, queue (S,A) (a queued pair keeps the higher "
                     "priority)\n"
                     "    n times:    back up the first pair (S,A) of the queue by (6.8), then "
                     "queue each\n"
                     "                (s,a) the model says leads to S, if | r + γ max_a Q(S,a) − "
                     "Q(s,a) | > θ"));

  const std::vector<rl::lessons::SweepingMaze> mazes = rl::lessons::sweeping_figure(s);
  rl::text::Table table;
  table.title = "Q backups until the greedy path is optimal (Example 8.4, median of the runs)";
  table.row_label_header = "maze";
  table.columns = {"states", "shortest path", "Dyna-Q", "prioritized", "ratio"};
  table.precision = {0, 0, 0, 0, 1};
  std::vector<std::string> bar_labels;
  std::vector<double> bars;
  int missed = 0;
  for (const rl::lessons::SweepingMaze& m : mazes) {
    for (const double c : m.dyna_q_backups) missed += std::isnan(c) ? 1 : 0;
    for (const double c : m.sweeping_backups) missed += std::isnan(c) ? 1 : 0;
    table.add_row(m.name,
                  {static_cast<double>(m.states), static_cast<double>(m.shortest_path),
                   m.dyna_q_median, m.sweeping_median, m.dyna_q_median / m.sweeping_median});
    bar_labels.push_back(m.name + " Dyna-Q");
    bars.push_back(m.dyna_q_median);
    bar_labels.push_back(m.name + " prioritized");
    bars.push_back(m.sweeping_median);
  }
  out.table(table);
  if (missed > 0) {
    out.line(
        fmt::format("  {} runs did not find the optimal path within {} episodes (counted "
                    "as more than any other).",
                    missed, s.max_episodes));
  }
  out.print(rl::text::render_bar_chart(
      bar_labels, bars, {.title = "Q backups until optimal (median)", .width = 60, .precision = 0},
      out.style()));
  out.line();
  out.pause("Example 8.4");
}

// ---------------------------------------------------------------------------------------------

Problem make_problem(const Settings& s) {
  const rl::mdp::GridworldMap map =
      s.map_file.empty() ? rl::mdp::dyna_maze_map() : rl::mdp::load_gridworld_map(s.map_file);
  Problem p{.mdp = rl::mdp::build_gridworld(map),
            .gamma = 0.95,
            .max_steps = 100000,
            .stochastic = false,
            .warnings = {},
            .is_dyna_maze = s.map_file.empty()};
  if (!s.map_file.empty()) p.warnings = rl::mdp::validate_gridworld(map);
  if (map.time_limit > 0) p.max_steps = map.time_limit;
  p.gamma = std::isnan(s.gamma) ? p.mdp.gamma() : s.gamma;
  // Episodes must be able to end: every start state needs a way to a terminal state.
  const std::vector<int> dist = rl::mdp::steps_to_terminal(p.mdp);
  for (const State start : start_states(p.mdp)) {
    if (dist[static_cast<std::size_t>(start)] < 0) {
      throw rl::InvalidOption(fmt::format(
          "--map {}: no terminal state can be reached from the start state {}; Dyna-Q's "
          "episodes would never end (allowed: a map with a reachable G or H)",
          s.map_file, p.mdp.state_name(start)));
    }
  }
  for (State x = 0; x < p.mdp.num_states(); ++x) {
    for (const Action a : p.mdp.legal_actions(x)) {
      if (p.mdp.outcomes(x, a).size() > 1) p.stochastic = true;
    }
  }
  return p;
}

int run_lesson_dyna(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-dyna",
                         "Planning with a learned model: Dyna-Q on the Dyna maze, Dyna-Q+ on the "
                         "blocking and shortcut mazes, prioritized sweeping");
  Settings s;
  app.add_count("--episodes", s.episodes, "Episodes of Figures 8.2 and 8.3", 1, 100000);
  app.add_count("--runs", s.runs, "Runs averaged in every curve and table", 1, 100000);
  app.add_real("--alpha", s.alpha,
               "Step size (default: 0.1 on the Dyna maze, 1 on the changing and finer mazes)", 1e-6,
               1.0);
  app.add_probability("--epsilon", s.epsilon, "Exploration of every agent's epsilon-greedy policy");
  app.add_probability("--gamma", s.gamma, "Discount (default: each maze's own, 0.95)");
  app.add_text("--map", s.map_file, "Figures 8.2 and 8.3 on this gridworld map file (see README)");
  app.add_count("--planning-steps", s.planning_steps,
                "n for every agent (default: 0/5/50, 50, 10, 50 and 5 in the five sections)", 0,
                100000);
  app.add_real("--kappa", s.kappa, "Dyna-Q+ bonus weight (default: 1e-4 blocking, 1e-3 shortcut)",
               0.0, 1000.0);
  app.add_count("--threads", s.threads, "Worker threads (the results do not depend on it)", 1, 256);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick()) {
    s.runs = std::min(s.runs, 5);
    s.episodes = std::min(s.episodes, 20);
  }

  // Load and check everything before printing anything.
  const Problem problem = make_problem(s);
  const double maze_alpha = std::isnan(s.alpha) ? 0.1 : s.alpha;
  const double other_alpha = std::isnan(s.alpha) ? 1.0 : s.alpha;

  out.heading(
      "Planning and learning with tabular methods (Sutton & Barto, chapter 8)",
      "Dyna: learn a model from real experience and replay it to improve Q between real steps");
  for (const std::string& warning : problem.warnings) out.line("warning: " + warning);
  if (problem.stochastic) {
    out.line(styled(out,
                    "note: this map is stochastic, and the tabular model keeps only the last "
                    "outcome seen"));
    out.line("  of each (s,a): Dyna-Q as in §8.2 assumes a deterministic world.");
  }
  print_steps_per_episode(out, problem, s, maze_alpha);
  print_policies(out, problem, s, maze_alpha);
  if (!s.map_file.empty()) {
    out.notice(
        "with n = 0 each real step updates only its own pair, so what the agent learns creeps "
        "back one cell per episode; with planning, every remembered step is replayed n times "
        "per real step and the values spread over the whole map within an episode or two. The "
        "other sections (changing mazes, prioritized sweeping) run without --map.");
    return 0;
  }
  // Every maze of the other sections has the Dyna maze's γ (0.95).
  const double maze_gamma = std::isnan(s.gamma) ? rl::mdp::dyna_maze().gamma() : s.gamma;
  auto changing = [&](bool blocking, int total, int switch_step, int n, double kappa) {
    return rl::lessons::ChangingMazeSettings{
        .blocking = blocking,
        .total_steps = total,
        .switch_step = switch_step,
        .planning_steps = s.planning_steps >= 0 ? s.planning_steps : n,
        .kappa = std::isnan(s.kappa) ? kappa : s.kappa,
        .alpha = other_alpha,
        .gamma = maze_gamma,
        .epsilon = s.epsilon,
        .runs = s.runs,
        .seed = out.seed(),
        .threads = s.threads};
  };
  print_changing_maze(out, changing(true, 3000, 1000, 10, 1e-4));
  print_changing_maze(out, changing(false, 6000, 3000, 50, 1e-3));
  if (s.planning_steps == 0) {
    out.line(
        "  (Example 8.4 is skipped: prioritized sweeping changes Q only in planning, so it "
        "needs n >= 1.)");
  } else {
    rl::lessons::SweepingSettings sweeping{
        .planning_steps = s.planning_steps > 0 ? s.planning_steps : 5,
        .alpha = other_alpha,
        .gamma = maze_gamma,
        .epsilon = s.epsilon,
        .theta = kTheta,
        .runs = s.runs,
        .max_episodes = 5000,
        .seed = out.seed(),
        .threads = s.threads};
    if (out.quick()) sweeping.scales.resize(2);
    print_prioritized_sweeping(out, sweeping);
  }
  out.notice(
      "episode 1 takes hundreds of steps for every n: until G is first reached every reward is "
      "0 and nothing can be learned. In episode 2 the non-planning agent has moved the reward "
      "one step back, while the planning agent has replayed its model enough to know the way "
      "from almost everywhere (the arrows). When the world changes, Dyna-Q trusts its model: on "
      "the blocking maze it keeps bumping into the new wall before its model learns otherwise, "
      "and on the shortcut maze it never finds the shortcut. Dyna-Q+ plans with a bonus for "
      "pairs not tried for long (kappa sqrt(tau)), which sends it to check on them; here that "
      "systematic exploration even finds the first goal sooner, and after the change it finds "
      "the new way round and the shortcut. "
      "Prioritized sweeping backs up only pairs whose values would change, working backwards "
      "from the goal, so it needs far fewer backups than Dyna-Q's random replay, which keeps "
      "backing up pairs that are already right.");
  return 0;
}

// The tour's picture: Fig 8.2's steps per episode on the Dyna maze for n = 0, 5 and 50 planning
// steps (20 runs instead of 30).
void preview_dyna(rl::cli::Output& out) {
  std::vector<rl::text::Series> series;
  for (const rl::lessons::DynaStepsCurve& c :
       rl::lessons::dyna_steps_figure(rl::mdp::dyna_maze(), {.runs = 20, .seed = out.seed()})) {
    series.push_back(from_episode_2(fmt::format("n = {}", c.planning_steps), c.mean_steps));
  }
  out.line(rl::text::render_line_chart(
      series,
      {.title = "Dyna-Q on the maze (Fig 8.2, 20 runs): steps per episode, n planning steps",
       .x_label = "episode",
       .y_label = "",
       .width = 90,
       .height = 5},
      out.style()));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-dyna",
     .summary = "planning with a model: Dyna-Q, Dyna-Q+ on changing mazes, prioritized sweeping",
     .figure = "S&B Ex. 8.1-8.4, Fig 8.2-8.5",
     .run = run_lesson_dyna,
     .order = 45,
     .preview = preview_dyna}};

}  // namespace
