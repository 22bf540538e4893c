// lesson-pomdp: planning when the state is hidden (Kaelbling, Littman & Cassandra 1998).
//
// Sections: the tiger problem's belief after each listen (the Bayes filter); its value function
// as α-vectors over b(tiger-left), horizon by horizon, with the policy's regions; where QMDP goes
// wrong, on tiger and on heaven and hell, where only asking the priest tells which exit is
// heaven; a maze whose walls repeat, the belief over its cells step by step; and exact value
// iteration, PBVI, QMDP, the most-likely-state heuristic and belief-space MCTS compared on the
// three problems.
//
// Each section is a function that computes (declared in lesson_pomdp.hpp, tested in
// tests/lessons/lesson_pomdp_test.cpp) and one that prints.
#include "lessons/lesson_pomdp.hpp"

#include <algorithm>
#include <chrono>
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
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"
#include "mdp/gridworld_map.hpp"
#include "pomdp/belief.hpp"
#include "pomdp/belief_mcts.hpp"
#include "pomdp/evaluation.hpp"
#include "pomdp/exact_value_iteration.hpp"
#include "pomdp/gridworld_pomdp.hpp"
#include "pomdp/heaven_hell.hpp"
#include "pomdp/memory_corridor.hpp"
#include "pomdp/most_likely_state.hpp"
#include "pomdp/pbvi.hpp"
#include "pomdp/pomdp_format.hpp"
#include "pomdp/problems.hpp"
#include "pomdp/qmdp.hpp"
#include "pomdp/window_q_learning.hpp"

namespace rl::lessons {

namespace {

using pomdp::Belief;
using pomdp::FinitePomdp;
using pomdp::ValueFunction;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Belief two_state_belief(double first) {
  Belief b(2);
  b << first, 1.0 - first;
  return b;
}

// The regions of a two-state value function along b(s₀) from 0 to 1.
std::vector<pomdp::EnvelopePiece> regions_of(const ValueFunction& v) {
  return pomdp::envelope_on_segment(v, two_state_belief(0.0), two_state_belief(1.0));
}

// Tiger's thresholds: where the first region ends if it opens the left door, where the last
// begins if it opens the right one (0 and 1 when it never does).
std::pair<double, double> tiger_thresholds(const std::vector<pomdp::EnvelopePiece>& regions,
                                           Action open_left, Action open_right) {
  double below = 0.0;
  double above = 1.0;
  if (!regions.empty() && regions.front().action == open_left) below = regions.front().end;
  if (!regions.empty() && regions.back().action == open_right) above = regions.back().begin;
  return {below, above};
}

// A paragraph of commentary: the words of `text` (any spacing) wrapped at 100 columns, indented
// by two spaces.
void say(cli::Output& out, const std::string& text) {
  std::string line = " ";
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ') ++j;
    if (j == i) break;
    const std::string word = text.substr(i, j - i);
    if (line.size() + 1 + word.size() > 98 && line.size() > 1) {
      out.line(line);
      line = " ";
    }
    line += " " + word;
    i = j;
  }
  if (line.size() > 1) out.line(line);
}

text::Table make_table(std::string title, std::vector<std::string> columns,
                       std::string row_label_header, std::vector<int> precision) {
  text::Table table;
  table.title = std::move(title);
  table.columns = std::move(columns);
  table.row_label_header = std::move(row_label_header);
  table.precision = std::move(precision);
  return table;
}

pomdp::BeliefPolicy value_function_policy(const ValueFunction& v) {
  return [&v](const Belief& b, Rng&) { return v.action(b); };
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TigerListening tiger_listening(const FinitePomdp& tiger, const std::vector<std::string>& heard) {
  const Action listen = *tiger.find_action("listen");
  TigerListening result;
  Belief b = tiger.initial_belief();
  result.initial_left = b(0);
  for (const std::string& name : heard) {
    const std::optional<pomdp::Observation> o = tiger.find_observation(name);
    if (!o) throw std::invalid_argument("tiger has no observation named " + name);
    const pomdp::BeliefUpdate u = pomdp::update_belief(tiger, b, listen, *o);
    result.steps.push_back({name, u.probability, u.belief(0)});
    b = u.belief;
  }
  return result;
}

void print_tiger_listening(cli::Output& out, const TigerListening& listening) {
  out.heading(
      "The tiger problem: the belief after each listen",
      "Kaelbling, Littman & Cassandra 1998: listening costs 1 and is right with probability 0.85");
  out.formula("b'(s') = Z(o|s',a) sum_s T(s'|s,a) b(s) / P(o|b,a)     (the Bayes filter)");
  std::vector<std::string> labels = {"b0"};
  std::vector<double> values = {listening.initial_left};
  text::Table table =
      make_table("Listening from b0 = (1/2, 1/2)",
                 {"heard", "P(o | b, listen)", "b(tiger-left) after"}, "listen", {0, 4, 4});
  for (std::size_t i = 0; i < listening.steps.size(); ++i) {
    const ListenStep& s = listening.steps[i];
    labels.push_back(fmt::format("{} {}", i + 1, s.observation));
    values.push_back(s.tiger_left);
    table.add_row(fmt::format("{}", i + 1), {s.observation, s.probability, s.tiger_left});
  }
  out.table(table);
  out.line(text::render_bar_chart(
      labels, values, {.title = "b(tiger-left)", .width = 50, .precision = 4}, out.style()));
  out.line();
  say(out,
      "Two consistent listens give 0.85^2 / (0.85^2 + 0.15^2) = 0.9698; a contradicting one "
      "undoes one.");
  out.line();
}

// ---------------------------------------------------------------------------------------------

TigerValueFunctions tiger_value_functions(const FinitePomdp& tiger,
                                          const TigerValueSettings& settings) {
  const pomdp::ExactValueIterationResult r =
      pomdp::exact_value_iteration(tiger, {.epsilon = settings.epsilon, .keep_history = true});
  TigerValueFunctions result;
  result.difference = r.difference;
  for (int i = 0; i < settings.points; ++i) {
    result.tiger_left.push_back(static_cast<double>(i) / (settings.points - 1));
  }
  auto add = [&](int horizon, bool converged) {
    HorizonValue h;
    h.horizon = horizon;
    h.converged = converged;
    h.value = r.history[static_cast<std::size_t>(horizon)];
    h.regions = regions_of(h.value);
    h.value_at_half = h.value.value(two_state_belief(0.5));
    for (double x : result.tiger_left) h.curve.push_back(h.value.value(two_state_belief(x)));
    result.horizons.push_back(std::move(h));
  };
  for (int horizon : settings.horizons) {
    if (horizon >= 1 && horizon <= r.horizon) add(horizon, false);
  }
  add(r.horizon, r.converged);
  return result;
}

void print_tiger_value_functions(cli::Output& out, const TigerValueFunctions& values,
                                 const FinitePomdp& tiger) {
  out.heading("Tiger's value function: alpha-vectors over the belief",
              "exact value iteration with incremental pruning (Cassandra, Littman & Zhang 1997)");
  out.formula("V_t(b) = max_alpha alpha . b      (one alpha per conditional plan)");
  out.formula("alpha(s) = R(s,a) + gamma sum_s' T(s'|s,a) sum_o Z(o|s',a) alpha_o(s')");
  std::vector<text::Series> series;
  for (const HorizonValue& h : values.horizons) {
    series.push_back({h.converged ? fmt::format("t = {} (converged)", h.horizon)
                                  : fmt::format("t = {}", h.horizon),
                      h.curve, values.tiger_left});
  }
  out.chart(series, {.title = "V_t(b) against b(tiger-left), gamma = 0.95",
                     .x_label = "b(tiger-left)",
                     .y_label = "V",
                     .width = 96,
                     .height = 14});
  text::Table table = make_table(
      "The policy's regions of b(tiger-left)",
      {"vectors", "V_t(1/2)", "open-left below", "open-right above", "regions from b = 0 to 1"},
      "horizon", {0, 3, 4, 4, 0});
  const Action open_left = *tiger.find_action("open-left");
  const Action open_right = *tiger.find_action("open-right");
  for (const HorizonValue& h : values.horizons) {
    std::string regions;
    for (const pomdp::EnvelopePiece& p : h.regions) {
      if (!regions.empty()) regions += " | ";
      regions += tiger.action_name(p.action);
    }
    const auto [below, above] = tiger_thresholds(h.regions, open_left, open_right);
    table.add_row(h.converged ? fmt::format("{} (conv.)", h.horizon) : fmt::format("{}", h.horizon),
                  {static_cast<double>(h.value.size()), h.value_at_half, below, above, regions});
  }
  out.table(table);
  say(out, fmt::format("Converged: sup_b |V_t(b) - V_t-1(b)| = {:.1e} after {} backups.",
                       values.difference, values.horizons.back().horizon) +
               " Each vector is the value of one conditional plan (an action, then a plan for "
               "each observation); V is their upper envelope, convex in b: knowing more can only "
               "help. With a longer horizon the agent listens until it is surer (the thresholds "
               "move out), and the converged policy opens a door only after two more hearings on "
               "one side than on the other (b > 0.9603 > 0.85).");
  out.line();
}

// ---------------------------------------------------------------------------------------------

QmdpFailure qmdp_failure(const QmdpSettings& settings) {
  QmdpFailure result;
  {
    const FinitePomdp tiger = pomdp::tiger();
    const Action open_left = *tiger.find_action("open-left");
    const Action open_right = *tiger.find_action("open-right");
    const pomdp::QmdpSolution q = pomdp::qmdp(tiger);
    const ValueFunction exact =
        pomdp::exact_value_iteration(tiger, {.epsilon = settings.epsilon}).value;
    result.tiger.qmdp_value_at_half = q.value.value(two_state_belief(0.5));
    result.tiger.exact_value_at_half = exact.value(two_state_belief(0.5));
    std::tie(result.tiger.qmdp_open_left_below, result.tiger.qmdp_open_right_above) =
        tiger_thresholds(regions_of(q.value), open_left, open_right);
    std::tie(result.tiger.exact_open_left_below, result.tiger.exact_open_right_above) =
        tiger_thresholds(regions_of(exact), open_left, open_right);
  }
  const pomdp::HeavenHell hh = pomdp::heaven_hell();
  const FinitePomdp& p = hh.pomdp;
  const ValueFunction exact =
      pomdp::exact_value_iteration(p, {.horizon = settings.exact_horizon, .epsilon = 0.0}).value;
  const ValueFunction pbvi =
      pomdp::pbvi(p, {.expansions = settings.pbvi_expansions, .seed = settings.seed}).value;
  const pomdp::QmdpSolution q = pomdp::qmdp(p);
  const pomdp::MostLikelyState mls(q.q);
  const std::vector<std::pair<std::string, pomdp::BeliefPolicy>> methods = {
      {fmt::format("exact, horizon {}", settings.exact_horizon), value_function_policy(exact)},
      {"PBVI", value_function_policy(pbvi)},
      {"MCTS, random rollouts",
       pomdp::belief_mcts_policy(p, {.iterations = settings.mcts_iterations})},
      {"MCTS, QMDP rollouts",
       pomdp::belief_mcts_policy(
           p, {.iterations = settings.mcts_iterations, .rollout = pomdp::BeliefRollout::qmdp})},
      {"QMDP", value_function_policy(q.value)},
      {"most likely state", [&mls](const Belief& b, Rng&) { return mls.act(b); }},
  };
  const pomdp::EvaluationOptions evaluation{
      .episodes = settings.episodes, .horizon = settings.horizon, .seed = settings.seed};
  for (const auto& [name, policy] : methods) {
    const std::vector<pomdp::EpisodeTrace> traces = cli::for_each_run<pomdp::EpisodeTrace>(
        settings.episodes, settings.threads, [&, &policy = policy](int i) {
          return pomdp::trace_episode(p, policy, evaluation, static_cast<std::uint64_t>(i));
        });
    HeavenHellRun run;
    run.method = name;
    run.episodes = settings.episodes;
    for (const pomdp::TraceStep& s : traces.front().steps) {
      run.actions.push_back(p.action_name(s.action));
    }
    run.discounted_return = traces.front().summary.discounted_return;
    double sum = 0.0;
    double sum_sq = 0.0;
    for (const pomdp::EpisodeTrace& t : traces) {
      const bool asked = std::any_of(t.steps.begin(), t.steps.end(), [](const auto& s) {
        return s.observation == pomdp::kHeavenHellSaysLeft ||
               s.observation == pomdp::kHeavenHellSaysRight;
      });
      run.asked += asked ? 1 : 0;
      sum += t.summary.discounted_return;
      sum_sq += t.summary.discounted_return * t.summary.discounted_return;
    }
    const double n = settings.episodes;
    run.mean = sum / n;
    run.standard_error =
        n > 1 ? std::sqrt(std::max(0.0, (sum_sq - n * run.mean * run.mean) / (n - 1)) / n) : 0.0;
    result.heaven_hell.push_back(std::move(run));
  }
  return result;
}

void print_qmdp_failure(cli::Output& out, const QmdpFailure& failure,
                        const QmdpSettings& settings) {
  out.heading(
      "Where QMDP goes wrong",
      "Littman, Cassandra & Kaelbling 1995: plan as if the state will be known after one step");
  out.formula(
      "a(b) = argmax_a sum_s b(s) Q_MDP(s,a),   Q_MDP from value iteration on the fully observed "
      "MDP");
  const QmdpOnTiger& t = failure.tiger;
  text::Table table =
      make_table("Tiger: QMDP against the exact policy",
                 {"V(1/2)", "open-left below b =", "open-right above b ="}, "policy", {3, 4, 4});
  table.add_row("exact (converged)",
                {t.exact_value_at_half, t.exact_open_left_below, t.exact_open_right_above});
  table.add_row("QMDP", {t.qmdp_value_at_half, t.qmdp_open_left_below, t.qmdp_open_right_above});
  out.table(table);
  say(out, fmt::format("On tiger QMDP still listens, but it values b = 1/2 at {:.1f} instead of "
                       "{:.2f}: it expects to know the",
                       t.qmdp_value_at_half, t.exact_value_at_half) +
               fmt::format("tiger's side after one more step, for free, and its thresholds "
                           "differ ({:.2f} against {:.4f}). Yet no",
                           t.qmdp_open_right_above, t.exact_open_right_above) +
               " belief that listening reaches lies between them (0.85, then 0.9698), so on tiger "
               "it acts as the exact policy does. Its real failure needs a problem where only a "
               "costly question tells.");
  out.line();
  say(out,
      "Heaven and hell (Bonet & Geffner 1998): two exits, one pays +1 and the other -1, and only "
      "the priest P below the start knows which; asking him costs 0.1. The best plan walks down, "
      "asks, walks to heaven: -0.1 gamma + gamma^6 = 0.640.");
  out.line();
  out.line("      ?  .  .  .  ?");
  out.line("      #  #  .  #  #");
  out.line("      #  #  S  #  #");
  out.line("      #  #  P  #  #");
  out.line();
  text::Table runs = make_table(
      fmt::format("Heaven and hell: {} episodes of {} steps", settings.episodes, settings.horizon),
      {"return", "+- s.e.", "asked", "episode 0"}, "method", {3, 3, 0, 0});
  for (const HeavenHellRun& r : failure.heaven_hell) {
    std::string actions;
    const std::size_t shown = std::min<std::size_t>(r.actions.size(), 8);
    for (std::size_t i = 0; i < shown; ++i) {
      if (!actions.empty()) actions += " ";
      actions += r.actions[i];
    }
    if (r.actions.size() > shown) actions += fmt::format(" ... ({} steps)", r.actions.size());
    runs.add_row(r.method,
                 {r.mean, r.standard_error, fmt::format("{}/{}", r.asked, r.episodes), actions});
  }
  out.table(runs);
  say(out,
      "QMDP never asks: to it the priest's answer is worth nothing, since it believes it will "
      "know the exits next step anyway, and asking costs 0.1. Without the answer either exit is a "
      "coin flip worth 0, so it never leaves. The most-likely-state heuristic picks the first of "
      "two equally likely worlds and walks to its heaven: right half the time. Exact value "
      "iteration and PBVI plan over beliefs, and ask. So does belief MCTS, but only with rollouts "
      "that use the belief: with random ones the answer's worth lies 5 steps past the question, "
      "deeper than its tree grows, and it never finds out.");
  out.line();
}

// ---------------------------------------------------------------------------------------------

MazeWalk maze_walk(const MazeSettings& settings) {
  return maze_walk(pomdp::wall_sensing_maze({.sensor_noise = settings.sensor_noise}), settings);
}

MazeWalk maze_walk(const pomdp::GridworldPomdp& maze, const MazeSettings& settings) {
  const FinitePomdp& p = maze.pomdp;
  const pomdp::QmdpSolution q = pomdp::qmdp(p);
  const pomdp::EpisodeTrace trace = pomdp::trace_episode(
      p, value_function_policy(q.value), {.horizon = settings.max_steps, .seed = settings.seed}, 0);
  MazeWalk walk;
  walk.name = p.name().substr(0, p.name().find(" (walls sensed"));  // the map's own name
  walk.rows = maze.layout.rows;
  walk.cols = maze.layout.cols;
  std::vector<int> pattern_count(pomdp::kNumWallPatterns, 0);
  std::vector<int> patterns;
  for (int c = 0; c < walk.rows * walk.cols; ++c) {
    const State s = maze.layout.cell_state[static_cast<std::size_t>(c)];
    if (s < 0 || maze.layout.cell_label[static_cast<std::size_t>(c)] == "G") continue;
    const int pattern =
        pomdp::wall_pattern(maze.layout, maze.layout.row_of(c), maze.layout.col_of(c));
    ++pattern_count[static_cast<std::size_t>(pattern)];
    patterns.push_back(pattern);
  }
  walk.patterns_repeat = std::all_of(patterns.begin(), patterns.end(), [&](int pattern) {
    return pattern_count[static_cast<std::size_t>(pattern)] >= 2;
  });
  for (int c = 0; c < walk.rows * walk.cols; ++c) {
    if (maze.layout.wall[static_cast<std::size_t>(c)]) walk.walls.push_back(c);
    if (maze.layout.cell_label[static_cast<std::size_t>(c)] == "G") walk.goal_cell = c;
  }
  const auto picture = [&](int t, const Belief& b, State s) {
    MazeStep step;
    step.t = t;
    const Eigen::VectorXd cells = pomdp::belief_over_cells(maze.layout, b);
    step.cell_belief.assign(cells.data(), cells.data() + cells.size());
    step.true_cell = s >= 0 ? maze.layout.state_cell[static_cast<std::size_t>(s)] : -1;
    for (int i = 0; i < b.size(); ++i) {
      if (b(i) > 0.0) step.entropy_bits -= b(i) * std::log2(b(i));
    }
    step.top_belief = cells.maxCoeff();
    return step;
  };
  for (const pomdp::TraceStep& s : trace.steps) {
    MazeStep step = picture(s.t, s.belief, s.state);
    step.action = p.action_name(s.action);
    step.observation = pomdp::wall_pattern_name(s.observation);
    step.probability = s.observation_probability;
    walk.steps.push_back(std::move(step));
  }
  if (!trace.steps.empty()) {
    const pomdp::TraceStep& last = trace.steps.back();
    walk.steps.push_back(picture(last.t + 1, last.next_belief, last.next_state));
    walk.reached_goal = trace.summary.absorbed;
  } else {
    walk.steps.push_back(picture(0, p.initial_belief(), -1));
  }
  return walk;
}

void print_maze_walk(cli::Output& out, const MazeWalk& walk, const MazeSettings& settings) {
  out.heading(
      fmt::format("Seen only through its walls: the belief over the cells of {}", walk.name),
      fmt::format("each step reads the walls N, E, S, W around the agent, each bit wrong "
                  "with probability {}",
                  cli::number(settings.sensor_noise)));
  out.formula("b(cell) = sum of b(s) over the states of the cell; the agent acts by QMDP");
  // Compact pictures, two to a row: each cell is the belief in percent (a dot below 0.5 %),
  // @ the true cell, ### a wall, G the goal; drawn until the belief is sure of one cell.
  const std::string wall = out.glyph("███", "###");
  std::vector<std::string> blocks;
  for (const MazeStep& step : walk.steps) {
    std::string block = step.action.empty()
                            ? fmt::format("b_{} in %\n", step.t)
                            : fmt::format("b_{} in %, then {}\n", step.t, step.action);
    std::string csv = "row,col,belief\n";
    for (int r = 0; r < walk.rows; ++r) {
      for (int c = 0; c < walk.cols; ++c) {
        const int cell = r * walk.cols + c;
        const double b = step.cell_belief[static_cast<std::size_t>(cell)];
        std::string text;
        if (std::find(walk.walls.begin(), walk.walls.end(), cell) != walk.walls.end()) {
          text = "  " + wall;
        } else if (cell == walk.goal_cell) {
          text = "    G";
        } else {
          const std::string number = b < 0.005 ? "." : fmt::format("{:.0f}", 100.0 * b);
          text = fmt::format("{:>5}", (cell == step.true_cell ? "@" : "") + number);
          if (b >= 0.005) text = text::paint(text, text::heat_sgr(b, 0.0, 1.0), out.style());
          csv += fmt::format("{},{},{}\n", r, c, b);
        }
        block += text;
      }
      block += "\n";
    }
    out.csv(fmt::format("maze belief b_{}", step.t), csv);
    blocks.push_back(std::move(block));
    if (step.top_belief >= 0.99) break;  // localised: the table has the rest of the walk
  }
  for (std::size_t i = 0; i < blocks.size(); i += 2) {
    std::vector<std::string> row(
        blocks.begin() + static_cast<std::ptrdiff_t>(i),
        blocks.begin() + static_cast<std::ptrdiff_t>(std::min(blocks.size(), i + 2)));
    cli::print_blocks(out, row, {.gap = 8, .blank_after = true});
    out.pause(fmt::format("belief b_{}", walk.steps[i].t));
  }
  text::Table table =
      make_table("The walk", {"action", "reads", "P(o | b, a)", "H(b) bits", "max b(cell)"}, "t",
                 {0, 0, 3, 2, 2});
  for (const MazeStep& step : walk.steps) {
    table.add_row(fmt::format("{}", step.t),
                  {step.action.empty() ? std::string("-") : step.action,
                   step.observation.empty() ? std::string("-") : step.observation,
                   step.action.empty() ? text::Cell{} : text::Cell{step.probability},
                   step.entropy_bits, step.top_belief});
  }
  out.table(table);
  say(out, fmt::format(
               "@ marks the true cell, which the agent never sees; {}. {}",
               walk.reached_goal ? "it reached the goal" : "it has not reached the goal yet",
               walk.patterns_repeat ? "Every wall pattern of this maze occurs at least twice, so a "
                                      "single reading fits several cells:"
                                    : "A single reading can fit several cells:") +
               " it localises by moving and reading again, and a misread wall (P(o | b, a) small) "
               "only slows it down.");
  out.line();
}

// ---------------------------------------------------------------------------------------------

MemoryStudy memory_study(const MemorySettings& settings) {
  const FinitePomdp p = pomdp::memory_corridor({.length = settings.length});
  MemoryStudy study;
  study.length = settings.length;
  study.optimum = 4.0 * std::pow(p.gamma(), settings.length + 2);
  study.blind_bound = 0.5 * study.optimum;
  const int horizon = settings.length + 4;  // every greedy episode ends by then or never does
  for (int k : settings.windows) {
    const std::uint64_t stream = derive_seed(settings.seed, static_cast<std::uint64_t>(k));
    const std::vector<double> values =
        cli::for_each_run<double>(settings.runs, settings.threads, [&](int r) {
          pomdp::WindowQLearning agent(p.num_observations(), p.num_actions(),
                                       {.memory = k, .gamma = p.gamma()});
          Rng rng = make_rng(stream, static_cast<std::uint64_t>(r));
          pomdp::train_window_q_learning(p, agent, {.episodes = settings.episodes}, rng);
          return pomdp::window_policy_value(p, agent, horizon, p.gamma());
        });
    MemoryRow row{.window = k, .runs = settings.runs};
    for (double v : values) {
      row.mean_value += v / settings.runs;
      row.optimal_runs += std::abs(v - study.optimum) < 1e-9 ? 1 : 0;
    }
    study.rows.push_back(row);
  }
  return study;
}

void print_memory_study(cli::Output& out, const MemoryStudy& study,
                        const MemorySettings& settings) {
  out.heading("Agents need memory",
              fmt::format("Q-learning on the last k observations, on a corridor whose sign is read "
                          "{} steps before the turn (Bakker 2002)",
                          study.length + 1));
  out.formula(
      "w_t = (o_t-k, ..., o_t);   Q(w,a) <- Q(w,a) + alpha [r + gamma max Q(w',.) - Q(w,a)]  "
      "(6.8)");
  text::Table table =
      make_table(fmt::format("The greedy window policy after {} episodes, {} seeds each",
                             settings.episodes, settings.runs),
                 {"mean value", "optimal runs", "remembers the sign at the turn"}, "k", {3, 0, 0});
  for (const MemoryRow& r : study.rows) {
    table.add_row(fmt::format("{}", r.window),
                  {r.mean_value, fmt::format("{} of {}", r.optimal_runs, r.runs),
                   r.window >= study.length + 1 ? std::string("yes") : std::string("no")});
  }
  out.table(table);
  say(out, fmt::format("V* = 4 gamma^{} = {:.3f}. A window shorter than {} has forgotten the "
                       "sign at the turn, so it turns",
                       study.length + 2, study.optimum, study.length + 1) +
               fmt::format("the same way whatever the sign said and earns at most half of that, "
                           "{:.3f}. The belief is a memory",
                           study.blind_bound) +
               " of the whole history that never grows; a window is one that forgets.");
  out.line();
}

// ---------------------------------------------------------------------------------------------

std::vector<ComparisonRow> solver_comparison(const ComparisonSettings& settings) {
  struct Problem {
    std::string name;
    FinitePomdp pomdp;
    int exact_horizon;    // 0: to convergence
    int pbvi_expansions;  // B at most doubles with each
  };
  std::vector<Problem> problems;
  problems.push_back({"tiger", pomdp::tiger(), 0, 10});
  problems.push_back(
      {"heaven and hell", pomdp::heaven_hell().pomdp, settings.heaven_hell_exact_horizon, 10});
  problems.push_back({"maze", pomdp::wall_sensing_maze().pomdp, settings.maze_exact_horizon,
                      settings.maze_expansions});
  for (const FinitePomdp& p : settings.more) problems.push_back({p.name(), p, -1, 8});
  std::vector<ComparisonRow> rows;
  for (const Problem& problem : problems) {
    const FinitePomdp& p = problem.pomdp;
    const auto evaluate = [&](const std::string& method, const pomdp::BeliefPolicy& policy,
                              double solve_seconds, int episodes, std::string note) {
      const auto start = std::chrono::steady_clock::now();
      const pomdp::EvaluationResult e = pomdp::evaluate_policy(p, policy,
                                                               {.episodes = episodes,
                                                                .horizon = settings.horizon,
                                                                .seed = settings.seed,
                                                                .threads = settings.threads,
                                                                .keep_episodes = true});
      long long steps = 0;
      for (const pomdp::EpisodeSummary& s : e.per_episode) steps += s.steps;
      const double ms = 1000.0 * seconds_since(start) * settings.threads /
                        static_cast<double>(std::max(1LL, steps));
      rows.push_back(
          {problem.name, method, e.mean, e.standard_error, solve_seconds, ms, std::move(note)});
    };
    auto start = std::chrono::steady_clock::now();
    pomdp::ExactValueIterationOptions exact_options{.horizon = problem.exact_horizon,
                                                    .epsilon = 0.0};
    if (problem.exact_horizon == 0) {
      exact_options = {.epsilon = settings.tiger_epsilon};
    } else if (problem.exact_horizon < 0) {  // a problem from a file
      exact_options = {.horizon = 30, .epsilon = settings.tiger_epsilon, .max_vectors = 2000};
    }
    const pomdp::ExactValueIterationResult exact = pomdp::exact_value_iteration(p, exact_options);
    const double exact_seconds = seconds_since(start);
    std::string exact_note = fmt::format("{} vectors", exact.value.size());
    if (exact.converged) exact_note += ", converged";
    if (exact.exploded) exact_note += ", more would not fit";
    evaluate(exact.converged ? "exact" : fmt::format("exact, horizon {}", exact.horizon),
             value_function_policy(exact.value), exact_seconds, settings.episodes, exact_note);
    start = std::chrono::steady_clock::now();
    const pomdp::PbviResult pb =
        pomdp::pbvi(p, {.expansions = problem.pbvi_expansions, .seed = settings.seed});
    evaluate("PBVI", value_function_policy(pb.value), seconds_since(start), settings.episodes,
             fmt::format("{} beliefs, {} vectors", pb.beliefs.size(), pb.value.size()));
    start = std::chrono::steady_clock::now();
    const pomdp::QmdpSolution q = pomdp::qmdp(p);
    const double qmdp_seconds = seconds_since(start);
    evaluate("QMDP", value_function_policy(q.value), qmdp_seconds, settings.episodes, "");
    const pomdp::MostLikelyState mls(q.q);
    evaluate(
        "most likely state", [&mls](const Belief& b, Rng&) { return mls.act(b); }, qmdp_seconds,
        settings.episodes, "");
    evaluate("belief MCTS",
             pomdp::belief_mcts_policy(p, {.iterations = settings.mcts_iterations,
                                           .rollout = pomdp::BeliefRollout::qmdp}),
             0.0, settings.mcts_episodes,
             fmt::format("{} sims, QMDP rollouts", settings.mcts_iterations));
  }
  return rows;
}

void print_solver_comparison(cli::Output& out, const std::vector<ComparisonRow>& rows,
                             const ComparisonSettings& settings) {
  out.heading("Five ways to act on a belief",
              fmt::format("mean discounted return over {} episodes of {} steps ({} for belief "
                          "MCTS), the same episodes for every method",
                          settings.episodes, settings.horizon, settings.mcts_episodes));
  text::Table table = make_table("Exact, PBVI, QMDP, most likely state and belief MCTS",
                                 {"method", "return", "+- s.e.", "solve s", "ms/step", "notes"},
                                 "problem", {0, 3, 3, 3, 2, 0});
  std::string last;
  for (const ComparisonRow& r : rows) {
    table.add_row(r.problem == last ? "" : r.problem,
                  {r.method, r.mean, r.standard_error, r.solve_seconds, r.act_ms, r.note});
    last = r.problem;
  }
  out.table(table);
  say(out,
      "Exact value iteration is the reference where it fits, but its vectors multiply with the "
      "horizon: heaven and hell needs hundreds by horizon 7, and on the maze its horizon-3 policy "
      "gives up early. PBVI keeps one vector per belief it has reached; belief MCTS plans afresh "
      "at every step. On tiger QMDP acts optimally (above), while the most likely state opens a "
      "door at every step: at b = 1/2 it is sure of a tiger it has not heard.");
  out.line();
}

}  // namespace rl::lessons

namespace {

struct Settings {
  int episodes = 200;
  int mcts_iterations = 2000;
  double sensor_noise = 0.1;
  int maze_steps = 15;
  std::string map_file;    // --map FILE: the maze section on this gridworld
  std::string pomdp_file;  // --pomdp FILE: one more problem in the comparison
  int threads = 2;
};

int run_lesson_pomdp(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-pomdp",
                         "Planning with hidden state: beliefs, alpha-vectors, QMDP, PBVI and "
                         "belief-space MCTS on tiger, heaven and hell, and a maze");
  Settings s;
  app.add_count("--episodes", s.episodes, "Episodes of every evaluation", 1, 1000000);
  app.add_count("--mcts-iterations", s.mcts_iterations, "Belief MCTS simulations per step", 1,
                10000000);
  app.add_real("--sensor-noise", s.sensor_noise,
               "The maze: probability that each wall bit is read wrongly", 0.0, 0.5);
  app.add_count("--maze-steps", s.maze_steps, "The maze: steps of the traced walk", 1, 1000);
  app.add_text("--pomdp", s.pomdp_file,
               "Also compare the solvers on this .POMDP file (docs/pomdp-format.md)");
  app.add_text("--map", s.map_file,
               "The maze section on this gridworld map file, its walls sensed (see README)");
  app.add_count("--threads", s.threads, "Worker threads (the results do not depend on it)", 1, 256);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  double epsilon = 1e-7;
  if (out.quick()) {
    s.episodes = std::min(s.episodes, 10);
    s.mcts_iterations = std::min(s.mcts_iterations, 100);
    s.maze_steps = std::min(s.maze_steps, 4);
    epsilon = 1.0;  // a dozen backups: the smoke test's budget
  }
  const rl::pomdp::FinitePomdp tiger = rl::pomdp::tiger();
  // The maze, loaded and checked before anything is printed. QMDP needs γ < 1: a map without a
  // discount (γ = 1) gets 0.95, as the built-in maze has.
  std::string gamma_note;
  rl::pomdp::GridworldPomdp maze_pomdp =
      rl::pomdp::wall_sensing_maze({.sensor_noise = s.sensor_noise});
  std::vector<rl::pomdp::FinitePomdp> more;
  if (!s.pomdp_file.empty()) {
    more.push_back(rl::pomdp::load_pomdp(s.pomdp_file));
    if (!(more.back().gamma() < 1.0)) {
      rl::throw_invalid_option(fmt::format("--pomdp {}: gamma", s.pomdp_file),
                               fmt::format("{}", more.back().gamma()),
                               "[0, 1) (PBVI and QMDP need a discount)");
    }
  }
  if (!s.map_file.empty()) {
    const rl::mdp::FiniteMdp grid =
        rl::mdp::build_gridworld(rl::mdp::load_gridworld_map(s.map_file));
    std::optional<double> gamma;
    if (grid.gamma() >= 1.0) {
      gamma = 0.95;
      gamma_note = fmt::format(
          "note: {} has gamma = 1; the maze section uses 0.95 (QMDP needs "
          "gamma < 1)",
          s.map_file);
    }
    maze_pomdp =
        rl::pomdp::make_gridworld_pomdp(grid, {.sensor_noise = s.sensor_noise,
                                               .start = rl::pomdp::GridworldPomdpStart::uniform,
                                               .gamma = gamma});
  }

  rl::lessons::print_tiger_listening(
      out, rl::lessons::tiger_listening(
               tiger, {"hear-left", "hear-left", "hear-right", "hear-left", "hear-left"}));
  out.pause("tiger's belief");
  rl::lessons::print_tiger_value_functions(
      out, rl::lessons::tiger_value_functions(tiger, {.epsilon = epsilon}), tiger);
  out.pause("alpha-vectors");
  const rl::lessons::QmdpSettings qmdp_settings{.epsilon = epsilon,
                                                .mcts_iterations = s.mcts_iterations,
                                                .episodes = std::min(s.episodes, 50),
                                                .seed = out.seed(),
                                                .threads = s.threads};
  rl::lessons::print_qmdp_failure(out, rl::lessons::qmdp_failure(qmdp_settings), qmdp_settings);
  out.pause("QMDP");
  const rl::lessons::MazeSettings maze{
      .sensor_noise = s.sensor_noise, .max_steps = s.maze_steps, .seed = out.seed()};
  if (!gamma_note.empty()) out.line(gamma_note);
  rl::lessons::print_maze_walk(out, rl::lessons::maze_walk(maze_pomdp, maze), maze);
  out.pause("the maze");
  rl::lessons::MemorySettings memory{.seed = out.seed(), .threads = s.threads};
  if (out.quick()) {
    memory.runs = 3;
    memory.episodes = 500;
  }
  rl::lessons::print_memory_study(out, rl::lessons::memory_study(memory), memory);
  out.pause("memory");
  const rl::lessons::ComparisonSettings comparison{.episodes = s.episodes,
                                                   .mcts_episodes = std::min(s.episodes, 50),
                                                   .mcts_iterations = s.mcts_iterations,
                                                   .horizon = out.quick() ? 30 : 60,
                                                   .tiger_epsilon = epsilon,
                                                   .more = more,
                                                   .maze_expansions = out.quick() ? 5 : 6,
                                                   .seed = out.seed(),
                                                   .threads = s.threads};
  rl::lessons::print_solver_comparison(out, rl::lessons::solver_comparison(comparison), comparison);
  out.notice(
      "the agent never sees the state, only what its sensors say, so it acts on a belief, a "
      "distribution over states that the Bayes filter updates after every action and observation. "
      "Over beliefs the optimal value is the upper envelope of alpha-vectors, one per conditional "
      "plan: exact value iteration finds them but they multiply with the horizon, PBVI keeps only "
      "those that are best at beliefs it can reach, and MCTS plans from the current belief alone. "
      "QMDP and the most-likely-state heuristic are cheap because they pretend the state is known "
      "(now, or after one step), which is exactly why they never pay to find out.");
  return 0;
}

// The tour's picture: tiger's belief after listens that agree and one that does not.
void preview_pomdp(rl::cli::Output& out) {
  const rl::lessons::TigerListening l = rl::lessons::tiger_listening(
      rl::pomdp::tiger(), {"hear-left", "hear-left", "hear-right", "hear-left"});
  std::string beliefs = fmt::format("{:.2f}", l.initial_left);
  for (const rl::lessons::ListenStep& s : l.steps) {
    beliefs += fmt::format(" {} {:.2f}", s.observation == "hear-left" ? "L" : "R", s.tiger_left);
  }
  out.line("  tiger's b(tiger-left) as it hears L(eft) or R(ight): " + beliefs);
  out.line("  the agent never sees the tiger; it plans on this belief (alpha-vectors, PBVI, MCTS)");
}

const rl::cli::Registrar registrar{
    {.name = "lesson-pomdp",
     .summary = "hidden state: beliefs, alpha-vectors, PBVI, QMDP, belief MCTS; tiger, a maze",
     .figure = "Kaelbling, Littman & Cassandra 1998; Pineau 2003",
     .run = run_lesson_pomdp,
     .order = 62,
     .preview = preview_pomdp}};

}  // namespace
