// lesson-mdp: what a finite MDP is, shown on the catalogue's classic problems.
//
// Sections: the catalogue with its sizes; the layouts of the grid problems; the transition table
// p(s', r | s, a) of one state; sampled trajectories under the random policy with their returns
// G_t. `--problem NAME` or `--map FILE` puts every section on one problem.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/rng.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/lesson_mdp.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/table.hpp"
#include "mdp/catalogue.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/policy.hpp"
#include "mdp/trajectory.hpp"

namespace rl::lessons {

std::vector<bool> reachable_states(const rl::mdp::FiniteMdp& mdp) {
  std::vector<bool> reached(static_cast<std::size_t>(mdp.num_states()), false);
  std::deque<State> frontier;
  const Eigen::VectorXd& start = mdp.start_distribution();
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (start[s] > 0.0) {
      reached[static_cast<std::size_t>(s)] = true;
      frontier.push_back(s);
    }
  }
  while (!frontier.empty()) {
    const State s = frontier.front();
    frontier.pop_front();
    if (mdp.is_terminal(s)) continue;
    for (const Action a : mdp.legal_actions(s)) {
      for (const rl::mdp::Outcome& o : mdp.outcomes(s, a)) {
        if (o.prob > 0.0 && !reached[static_cast<std::size_t>(o.next)]) {
          reached[static_cast<std::size_t>(o.next)] = true;
          frontier.push_back(o.next);
        }
      }
    }
  }
  return reached;
}

int count_reachable_states(const rl::mdp::FiniteMdp& mdp) {
  const std::vector<bool> reached = reachable_states(mdp);
  return static_cast<int>(std::count(reached.begin(), reached.end(), true));
}

std::vector<CatalogueRow> catalogue_rows(bool build_large) {
  std::vector<CatalogueRow> rows;
  for (const rl::mdp::ProblemEntry& entry : rl::mdp::catalogue()) {
    CatalogueRow row{.name = entry.name, .description = entry.description};
    if (!entry.large || build_large) {
      const rl::mdp::FiniteMdp mdp = entry.build();
      row.built = true;
      row.states = mdp.num_states();
      row.reachable = count_reachable_states(mdp);
      row.actions = mdp.num_actions();
      row.pairs = mdp.num_pairs();
      row.outcomes = mdp.num_outcomes();
      row.gamma = mdp.gamma();
    }
    rows.push_back(row);
  }
  return rows;
}

TransitionTable transition_table(const mdp::FiniteMdp& mdp, State s) {
  TransitionTable table{.state = s, .terminal = mdp.is_terminal(s), .rows = {}};
  if (table.terminal) return table;
  for (const Action a : mdp.legal_actions(s)) {
    bool first = true;
    for (const mdp::Outcome& o : mdp.outcomes(s, a)) {
      table.rows.push_back({.action = a,
                            .first = first,
                            .prob = o.prob,
                            .next = o.next,
                            .reward = o.reward,
                            .terminal = o.terminal,
                            .expected_reward = mdp.expected_reward(s, a)});
      first = false;
    }
  }
  return table;
}

std::vector<Trajectory> random_trajectories(const mdp::FiniteMdp& mdp, double gamma, int episodes,
                                            int max_steps, std::uint64_t seed) {
  const mdp::TabularPolicy pi = mdp::TabularPolicy::uniform(mdp);
  mdp::MdpEnvironment env(mdp, {.time_limit = max_steps});
  std::vector<Trajectory> all;
  for (int e = 0; e < episodes; ++e) {
    Rng rng = make_rng(seed, static_cast<std::uint64_t>(e));
    Trajectory t;
    t.episode = mdp::run_episode(
        env, [&](State s, Rng& r) { return pi.sample(s, r); }, rng, max_steps);
    t.returns = mdp::discounted_returns(t.episode.rewards, gamma);
    t.first_visit = mdp::first_visit_mask(t.episode.states);
    all.push_back(std::move(t));
  }
  return all;
}

namespace {

// The map of a grid MDP: labels (S, G, A, A', ...), walls and terminals, no values.
std::string layout(const mdp::FiniteMdp& mdp, const rl::text::Style& style) {
  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  const std::vector<std::uint16_t> no_arrows(static_cast<std::size_t>(shape.rows * shape.cols), 0);
  return rl::text::render_policy_grid(shape, no_arrows, mdp.name(), style);
}

}  // namespace

void print_layouts(cli::Output& out, const std::vector<const mdp::FiniteMdp*>& mdps) {
  out.heading("Grid problems", "Every catalogue MDP with a GridLayout can be drawn by any tool");
  std::vector<std::string> blocks;
  int width = 0;
  for (const mdp::FiniteMdp* mdp : mdps) {
    if (!mdp->grid()) continue;
    std::string block = layout(*mdp, out.style());
    const int block_width = rl::cli::block_width(block);
    if (!blocks.empty() && width + 4 + block_width > 100) {
      out.print(rl::text::side_by_side(blocks, 4));
      out.line();
      blocks.clear();
      width = 0;
    }
    width += (blocks.empty() ? 0 : 4) + block_width;
    blocks.push_back(std::move(block));
  }
  if (!blocks.empty()) out.print(rl::text::side_by_side(blocks, 4));
  out.line();
  out.line(
      out.style().unicode
          ? "  S start   G goal (terminal)   H hole (terminal)   C cliff   █ wall   ■ terminal"
          : "  S start   G goal (terminal)   H hole (terminal)   C cliff   # wall   T terminal");
}

void print_transitions(cli::Output& out, const mdp::FiniteMdp& mdp, State s) {
  const rl::lessons::TransitionTable t = rl::lessons::transition_table(mdp, s);
  if (t.terminal) {
    out.line(
        fmt::format("  {} is terminal: it has no actions, and its value is 0.", mdp.state_name(s)));
    return;
  }
  rl::text::Table table;
  table.title =
      fmt::format("p(s', r | s, a) of {}: state {} = {}", mdp.name(), s, mdp.state_name(s));
  table.row_label_header = "action";
  table.columns = {"p", "next s'", "r", "ends", "r(s,a)"};
  table.precision = {4, 0, 3, 0, 3};
  for (const rl::lessons::TransitionRow& row : t.rows) {
    table.add_row(
        row.first ? mdp.action_name(row.action) : "",
        {row.prob, mdp.state_name(row.next), row.reward, std::string(row.terminal ? "yes" : ""),
         row.first ? rl::text::Cell{row.expected_reward} : rl::text::Cell{}});
  }
  out.table(table);
}

}  // namespace rl::lessons

namespace {

using rl::Action;
using rl::State;
using rl::lessons::layout;
using rl::lessons::print_layouts;
using rl::lessons::print_transitions;
using rl::mdp::FiniteMdp;

struct Settings {
  std::string problem;
  std::string map_file;
  std::string state;
  double gamma = std::numeric_limits<double>::quiet_NaN();  // NaN: the problem's own γ
  int episodes = 3;
  int max_steps = 100;
};

void print_catalogue(rl::cli::Output& out, const std::vector<rl::lessons::CatalogueRow>& rows) {
  rl::text::Table table;
  table.title = "The catalogue of finite MDPs (--problem NAME)";
  table.row_label_header = "name";
  // 100 columns: the (s,a) pairs are left to the one-problem summary (--problem NAME).
  table.columns = {"states", "reached", "actions", "outcomes", "gamma", "what"};
  table.precision = {0, 0, 0, 0, 2};
  for (const rl::lessons::CatalogueRow& row : rows) {
    if (!row.built) {
      const std::string skipped = "-";
      table.add_row(row.name, {skipped, skipped, skipped, skipped, skipped, row.description});
      continue;
    }
    table.add_row(row.name, {static_cast<double>(row.states), static_cast<double>(row.reachable),
                             static_cast<double>(row.actions), static_cast<double>(row.outcomes),
                             row.gamma, row.description});
  }
  out.table(table);
  out.line("  reached: the states reachable from the start distribution, breadth first over every");
  out.line(
      "  transition with p > 0 (terminal states are reached but not left). The rest are numbered");
  out.line(
      "  by the model but never visited: the cliff cells, the windy cells the wind never lets the");
  out.line(
      "  agent stop in, Taxi's passenger-at-destination states but the 4 a drop-off ends in, ...");
  if (out.quick()) out.line("  - : large models are not built with --quick");
}

// A state given as an index ("12") or a name ("(0,1)", "A").
State parse_state(const FiniteMdp& mdp, const std::string& text) {
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.state_name(s) == text) return s;
  }
  char* end = nullptr;
  const long index = std::strtol(text.c_str(), &end, 10);
  if (!text.empty() && *end == '\0' && index >= 0 && index < mdp.num_states()) {
    return static_cast<State>(index);
  }
  throw rl::InvalidOption(fmt::format(
      "--state: '{}' is not a state of {}; allowed: an index in [0, {}) or a name such as '{}'",
      text, mdp.name(), mdp.num_states(), mdp.state_name(0)));
}

void print_trajectories(rl::cli::Output& out, const FiniteMdp& mdp, const Settings& settings) {
  const double gamma = std::isnan(settings.gamma) ? mdp.gamma() : settings.gamma;
  out.heading(fmt::format("Trajectories of {} under the equiprobable random policy", mdp.name()),
              fmt::format("{} episodes, at most {} steps each, gamma = {}", settings.episodes,
                          settings.max_steps, gamma));
  out.formula(
      "G_t = R_{t+1} + gamma G_{t+1},   G_T = 0                                    (eq. 3.9)");
  const std::vector<rl::lessons::Trajectory> trajectories = rl::lessons::random_trajectories(
      mdp, gamma, settings.episodes, settings.max_steps, out.seed());
  for (std::size_t e = 0; e < trajectories.size(); ++e) {
    const rl::mdp::Episode& ep = trajectories[e].episode;
    const std::vector<double>& g = trajectories[e].returns;
    const std::vector<bool>& first = trajectories[e].first_visit;
    rl::text::Table table;
    table.title = fmt::format("Episode {}: {} steps, {}, G_0 = {:.3f}", e + 1, ep.length(),
                              ep.terminated ? "terminated" : "truncated by the time limit",
                              g.empty() ? 0.0 : g[0]);
    table.row_label_header = "t";
    table.columns = {"S_t", "A_t", "R_{t+1}", "G_t", "first visit"};
    table.precision = {0, 0, 2, 3, 0};
    const int shown = out.quick() ? std::min(ep.length(), 12) : std::min(ep.length(), 30);
    for (std::size_t t = 0; t < static_cast<std::size_t>(shown); ++t) {
      table.add_row(std::to_string(t),
                    {mdp.state_name(ep.states[t]), mdp.action_name(ep.actions[t]), ep.rewards[t],
                     g[t], std::string(first[t] ? "yes" : "")});
    }
    if (shown < ep.length()) {
      table.add_row("...", {fmt::format("({} more steps)", ep.length() - shown), {}, {}, {}, {}});
    }
    table.add_row(std::to_string(ep.length()), {mdp.state_name(ep.final_state), {}, {}, {}, {}});
    out.table(table);
    out.pause(fmt::format("episode {}", e + 1));
  }
}

int run_lesson_mdp(int argc, char** argv) {
  rl::cli::LessonApp app(
      "lesson-mdp",
      "Finite MDPs: the catalogue of classic problems, their layouts, transition "
      "tables and sampled trajectories with their returns");
  Settings settings;
  app.add_choice("--problem", settings.problem, "Show this catalogue problem in every section",
                 rl::mdp::problem_names());
  app.add_text("--map", settings.map_file, "Load a gridworld map file instead (see README)");
  app.add_text("--state", settings.state, "The state whose transitions are shown (index or name)");
  app.add_probability("--gamma", settings.gamma,
                      "Discount of the returns (default: the problem's)");
  app.add_count("--episodes", settings.episodes, "Trajectories to sample", 1, 1000);
  app.add_count("--max-steps", settings.max_steps, "Time limit of each trajectory", 1, 1000000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (!settings.problem.empty() && !settings.map_file.empty()) {
    throw rl::InvalidOption("--problem and --map name two problems; give one of them");
  }

  // Load and check everything the flags name before printing anything.
  std::optional<FiniteMdp> chosen;
  std::vector<std::string> warnings;
  if (!settings.map_file.empty()) {
    const rl::mdp::GridworldMap map = rl::mdp::load_gridworld_map(settings.map_file);
    warnings = rl::mdp::validate_gridworld(map);
    chosen = rl::mdp::build_gridworld(map);
  } else if (!settings.problem.empty()) {
    chosen = rl::mdp::build_problem(settings.problem);
  }
  const FiniteMdp grid35 = rl::mdp::build_problem("gridworld-3.5");
  const std::string default_state = chosen ? "0" : "(0,1)";
  const State shown_state = parse_state(chosen ? *chosen : grid35,
                                        settings.state.empty() ? default_state : settings.state);

  out.heading(
      "Finite Markov decision processes (Sutton & Barto, chapter 3)",
      "A problem is a set of states, the legal actions of each, and the dynamics p(s', r | s, a)");
  out.formula(
      "p(s', r | s, a) = Pr{ S_t = s', R_t = r | S_{t-1} = s, A_{t-1} = a }          (eq. 3.2)");

  if (chosen) {
    const FiniteMdp& mdp = *chosen;
    for (const std::string& warning : warnings) out.line("warning: " + warning);
    out.line(fmt::format("{}: {} states ({} reachable from the start), {} actions, gamma = {}",
                         mdp.name(), mdp.num_states(), rl::lessons::count_reachable_states(mdp),
                         mdp.num_actions(), mdp.gamma()));
    out.line(fmt::format("  {} (s,a) pairs, {} outcomes", mdp.num_pairs(), mdp.num_outcomes()));
    if (mdp.grid()) print_layouts(out, {&mdp});
    out.heading("Transitions");
    print_transitions(out, mdp, shown_state);
    print_trajectories(out, mdp, settings);
    return 0;
  }

  print_catalogue(out, rl::lessons::catalogue_rows(!out.quick()));
  const FiniteMdp cliff = rl::mdp::build_problem("cliff");
  const FiniteMdp windy = rl::mdp::build_problem("windy");
  const FiniteMdp lake = rl::mdp::build_problem("frozenlake-4x4");
  const FiniteMdp maze = rl::mdp::build_problem("dyna-maze");
  print_layouts(out, {&grid35, &lake, &maze, &windy, &cliff});

  out.heading("Transitions: p(s', r | s, a) as the model stores it",
              "Each (s, a) has a list of outcomes (probability, next state, reward)");
  print_transitions(out, grid35, shown_state);
  print_transitions(out, cliff, parse_state(cliff, "(2,1)"));
  print_transitions(out, lake, parse_state(lake, "(1,0)"));

  // The random walk's returns are 0 or 1 at γ = 1; at γ = 0.9 G_t shows the discounting.
  Settings walk = settings;
  if (std::isnan(walk.gamma)) walk.gamma = 0.9;
  print_trajectories(out, rl::mdp::build_problem("random-walk"), walk);
  out.notice(
      "from A in the 3.5 gridworld every action earns +10 and jumps to A'; stepping down from "
      "(2,1) in cliff walking costs -100 and puts you back on the start without ending the "
      "episode; on the slippery lake each action goes three ways with 1/3 each. G_t is computed "
      "backwards from the end of the episode, so G_0 sums the whole discounted episode.");
  return 0;
}

// The tour's picture: two grid problems of the catalogue as the toolkit draws any GridLayout.
void preview_mdp(rl::cli::Output& out) {
  const FiniteMdp lake = rl::mdp::frozen_lake();
  const FiniteMdp cliff = rl::mdp::cliff_walking();
  out.line(rl::text::side_by_side({layout(lake, out.style()), layout(cliff, out.style())}, 4));
  out.line(fmt::format("  {} problems in the catalogue, from the random walk to Jack's car rental;",
                       rl::mdp::catalogue().size()));
  out.line("  every gridworld is a text map that you can edit (maps/*.txt)");
}

const rl::cli::Registrar registrar{
    {.name = "lesson-mdp",
     .summary = "finite MDPs: the catalogue, layouts, transition tables, trajectories and returns",
     .figure = "S&B ch. 3 (Ex. 3.5, 6.5, 6.6), FrozenLake",
     .run = run_lesson_mdp,
     .order = 5,
     .preview = preview_mdp}};

}  // namespace
