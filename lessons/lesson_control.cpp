// lesson-control: TD control (Sutton & Barto §6.4–6.7, 7.2, 12.7, 12.10).
//
// Sections: SARSA on the windy gridworld, episodes against time steps (Figure 6.3) and the learned
// path; SARSA, Q-learning and Expected SARSA on cliff walking, sum of rewards per episode
// (Figure 6.4) and the learned paths; Q-learning against Double Q-learning on the
// maximization-bias MDP, % "left" actions (Figure 6.5). With --map FILE, the learner chosen by
// --method runs on that map instead.
//
// Averaged experiments run on --threads threads. Run r of a curve draws from its own stream
// derive_seed(derive_seed(seed, curve), r), and the per-run results are summed in run order, so
// the numbers do not depend on the thread count.
#include "lessons/lesson_control.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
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
#include "lessons/text/table.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/maximization_bias.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/double_q_learning.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/learner_registry.hpp"
#include "tabular/q_learning.hpp"
#include "tabular/sarsa.hpp"
#include "tabular/update_trace.hpp"

namespace {

using rl::Action;
using rl::Rng;
using rl::State;
using rl::cli::for_each_run;
using rl::cli::learned_arrows;
using rl::cli::mean_of;
using rl::cli::mean_of_range;
using rl::cli::number;
using rl::cli::smooth;
using rl::cli::state_values;
using rl::mdp::ActionValues;
using rl::mdp::FiniteMdp;
using rl::tabular::EpisodeStats;
using rl::tabular::StepInfo;

// Pictures side by side, a blank line between rows and after the last.
// With --trace: one line per update of episode `episode`.
rl::tabular::EpisodeObservers trace_lines(rl::cli::Output& out,
                                          const rl::tabular::TraceLabels& labels, int episode) {
  return {.on_step = [&out, &labels, episode](const StepInfo& i) {
    out.line(fmt::format("  ep {:>3} t {:>4}  {}", episode + 1, i.step,
                         rl::tabular::format_update(i.update, labels)));
  }};
}

void print_pictures(rl::cli::Output& out, const std::vector<std::string>& blocks) {
  rl::cli::print_blocks(out, blocks, {.blank_between = true, .blank_after = true});
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Settings {
  int episodes = 0;       // 0: each figure's own (170, 500, 300; 500 with --map)
  int runs = 0;           // 0: 100 for Figure 6.4, 10 with --map
  int bias_runs = 10000;  // runs of Figure 6.5
  double alpha = kNaN;    // NaN: each figure's own (0.5; 0.1 for Figure 6.5)
  double epsilon = kNaN;  // NaN: 0.1
  double gamma = kNaN;    // NaN: the problem's own (1; the map's gamma)
  std::string map_file;   // --map FILE: run --method on this map
  std::string method = "sarsa";
  std::string compare = "sarsa,q-learning,expected-sarsa";  // Figure 6.4's learners
  int n = 4;                                                // n-step SARSA
  double lambda = 0.9;                                      // SARSA(λ), Q(λ)
  int threads = 2;
};

// Curves, numbered for their random streams.
enum Curve : std::uint64_t { kWindy = 1, kCliff = 10, kBias = 20, kMap = 30 };

double or_default(double value, double fallback) {
  return std::isnan(value) ? fallback : value;
}
int or_default(int value, int fallback) {
  return value > 0 ? value : fallback;
}

// The arrow of a move action ("up" → ↑ / ^), or the action's name.
std::string action_label(const FiniteMdp& mdp, Action a, const rl::cli::Output& out) {
  switch (rl::cli::direction_of(mdp.action_name(a))) {
    case rl::text::kUp:
      return out.glyph("\u2191", "^");
    case rl::text::kDown:
      return out.glyph("\u2193", "v");
    case rl::text::kLeft:
      return out.glyph("\u2190", "<");
    case rl::text::kRight:
      return out.glyph("\u2192", ">");
    case rl::text::kUpLeft:
      return out.glyph("\u2196", "q");
    case rl::text::kUpRight:
      return out.glyph("\u2197", "e");
    case rl::text::kDownLeft:
      return out.glyph("\u2199", "z");
    case rl::text::kDownRight:
      return out.glyph("\u2198", "c");
    case rl::text::kStay:
      return "o";
    default:
      return mdp.action_name(a);
  }
}

rl::tabular::TraceLabels trace_labels(const FiniteMdp& mdp, const rl::cli::Output& out) {
  return {.state = [](State s) { return std::to_string(s); },
          .action = [&mdp, &out](Action a) { return action_label(mdp, a, out); },
          .unicode = out.style().unicode,
          .precision = 2};
}

// One greedy episode (rl::lessons::greedy_path) and its picture (rl::lessons::render_path).
using Path = rl::lessons::GreedyPath;
using rl::lessons::greedy_path;
using rl::lessons::render_path;

std::string path_summary(const Path& path, int max_steps) {
  if (!path.reached_terminal) {
    return fmt::format("does not reach a terminal state within {} steps", max_steps);
  }
  return fmt::format("{} steps, return {}", path.states.size(), number(path.total_reward));
}

// Prints blocks side by side, as many on a line as fit in 100 columns.

// The learned values (max_a Q) and greedy arrows of q, side by side.
void print_q(rl::cli::Output& out, const FiniteMdp& mdp, const ActionValues& q,
             const std::string& what) {
  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  const rl::mdp::Values v = state_values(mdp, q);
  const int precision = v.cwiseAbs().maxCoeff() >= 10.0 ? 0 : 1;
  const std::vector<std::uint16_t> arrows = learned_arrows(mdp, q);
  out.grid_csv("greedy w.r.t. Q, " + what, rl::cli::policy_cells(mdp, arrows));
  print_pictures(out,
                 {out.value_grid_block(shape, rl::cli::values_on_grid(mdp, v),
                                       {.title = "max_a Q(s,a), " + what, .precision = precision},
                                       rl::cli::value_cells(mdp, v)),
                  rl::text::render_policy_grid(shape, arrows, "greedy w.r.t. Q (blank: all tie)",
                                               out.style())});
}

// ---------------------------------------------------------------------------------------------
// Figure 6.3: SARSA on the windy gridworld

// What print_windy shows while the learner learns (--trace, --step); nothing by default.
struct WindyObservers {
  std::function<rl::tabular::EpisodeObservers(int episode)> steps;  // each update of an episode
  // After each episode: its statistics, the total steps so far and Q.
  std::function<void(const EpisodeStats& stats, long long total, const ActionValues& q)> on_episode;
};

constexpr int kWindyPathSteps = 1000;     // a greedy path longer than this loops
constexpr int kWindyMoreEpisodes = 1000;  // episodes run on until the greedy path reaches G

rl::lessons::WindyRun windy_run_observed(const rl::lessons::WindySettings& settings,
                                         const WindyObservers& observers) {
  const FiniteMdp mdp = rl::mdp::windy_gridworld();
  const rl::tabular::LearnerEntry learner = rl::tabular::find_learner(settings.learner);
  rl::mdp::MdpEnvironment env(mdp);
  rl::tabular::AnyLearner agent = learner.make(env, settings.learning);
  Rng rng = rl::make_rng(rl::derive_seed(settings.seed, kWindy));
  rl::lessons::WindyRun run;
  run.name = learner.title;
  run.time_steps = {0.0};  // the curve starts at (0, 0) as in the book
  run.episodes = {0.0};
  long long total = 0;
  const rl::tabular::EpisodeOptions limit{.max_steps = 100000};
  for (int e = 0; e < settings.episodes; ++e) {
    const EpisodeStats stats = agent.run_episode(
        env, rng, observers.steps ? observers.steps(e) : rl::tabular::EpisodeObservers{}, limit, e);
    total += stats.steps;
    run.last_steps = stats.steps;
    run.time_steps.push_back(static_cast<double>(total));
    run.episodes.push_back(e + 1);
    if (observers.on_episode) observers.on_episode(stats, total, agent.q());
  }
  run.q = agent.q();

  const std::uint64_t path_seed = rl::derive_seed(settings.seed, kWindy + 1);
  run.path = greedy_path(mdp, agent.q(), path_seed, kWindyPathSteps);
  // With a constant α the estimates near rarely visited states can still point the greedy
  // policy into a loop; then the learner learns on until the greedy path reaches G.
  while (!run.path.reached_terminal && run.more_episodes < kWindyMoreEpisodes) {
    agent.run_episode(env, rng, {}, limit);
    ++run.more_episodes;
    run.path = greedy_path(mdp, agent.q(), path_seed, kWindyPathSteps);
  }
  run.q_path = agent.q();
  return run;
}

void print_windy(rl::cli::Output& out, const Settings& s) {
  const FiniteMdp mdp = rl::mdp::windy_gridworld();
  const double alpha = or_default(s.alpha, 0.5);
  const double epsilon = or_default(s.epsilon, 0.1);
  const double gamma = or_default(s.gamma, mdp.gamma());
  const int episodes = or_default(s.episodes, 170);
  out.heading("SARSA on the windy gridworld - Sutton & Barto, Example 6.5 / Figure 6.3",
              fmt::format("7x10 grid, start S, goal G, upward wind 0 0 0 1 1 1 2 2 1 0 by column, "
                          "-1 per step\nalpha = {}, epsilon = {}, gamma = {}, Q_0 = 0, one run "
                          "of {} episodes",
                          number(alpha), number(epsilon), number(gamma), episodes));
  out.formula("Q(S,A) <- Q(S,A) + alpha [ R + gamma Q(S',A') - Q(S,A) ]      (6.7)");

  const rl::tabular::TraceLabels labels = trace_labels(mdp, out);
  WindyObservers observers;
  if (out.trace()) {
    observers.steps = [&](int e) { return trace_lines(out, labels, e); };
  }
  if (out.options().step) {
    observers.on_episode = [&](const EpisodeStats& stats, long long total, const ActionValues& q) {
      const int e = stats.episode;
      out.line(fmt::format("episode {}: {} steps (total {})", e + 1, stats.steps, total));
      print_q(out, mdp, q, fmt::format("after episode {}", e + 1));
      out.pause(fmt::format("episode {}", e + 1));
    };
  }
  const rl::lessons::WindyRun run =
      windy_run_observed({.learner = "sarsa",
                          .learning = {.alpha = alpha, .gamma = gamma, .epsilon = epsilon},
                          .episodes = episodes,
                          .seed = out.seed()},
                         observers);
  rl::lessons::print_windy_chart(out, {run});

  print_q(out, mdp, run.q, fmt::format("after {} episodes", episodes));
  const Path& path = run.path;
  const int more = run.more_episodes;
  if (more > 0) {
    out.line(fmt::format("  after {} episodes the greedy policy loops; {}", episodes,
                         path.reached_terminal ? fmt::format("after {} more it reaches G:", more)
                                               : fmt::format("after {} more it still does", more)));
  }
  print_pictures(out, {render_path(mdp, path, "the greedy path", out)});
  out.line(fmt::format("  greedy path: {} (the shortest path takes 15 steps)",
                       path_summary(path, 1000)));
  out.line(fmt::format("  episode {}: {} steps, exploring with epsilon = {}", episodes,
                       run.last_steps, number(epsilon)));
  out.notice(
      "the first episode takes thousands of steps: with Q_0 = 0 every -1 makes the tried "
      "actions look worse than the untried ones, so SARSA sweeps the grid before it reaches G. "
      "After that the slope of the curve steepens to about one episode per 17 steps: the greedy "
      "path comes close to the shortest one (15 steps), which lets the wind carry the agent up "
      "and around, and the epsilon-greedy behaviour adds a few exploratory steps per episode. "
      "Monte Carlo methods "
      "would struggle here: an episode that never ends teaches them nothing, while SARSA learns "
      "during the episode that the policy is bad and switches.");
}

// ---------------------------------------------------------------------------------------------
// Figure 6.4: SARSA, Q-learning and Expected SARSA on cliff walking

using rl::lessons::CliffRun;

constexpr int kMaxCliffPath = 200;

CliffRun cliff_run(const FiniteMdp& mdp, const rl::tabular::LearnerEntry& learner,
                   const rl::tabular::LearnerSettings& settings, int episodes, std::uint64_t stream,
                   int run) {
  rl::mdp::MdpEnvironment env(mdp);
  rl::tabular::AnyLearner agent = learner.make(env, settings);
  Rng rng = rl::make_rng(stream, static_cast<std::uint64_t>(run));
  CliffRun result;
  result.rewards.reserve(static_cast<std::size_t>(episodes));
  for (int e = 0; e < episodes; ++e) {
    result.rewards.push_back(agent.run_episode(env, rng).total_reward);
  }
  result.greedy = greedy_path(mdp, agent.q(), 1, kMaxCliffPath);
  result.q = agent.q();
  return result;
}

// "A, B and C".
std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return out;
}

// The --compare list: registered learner names, separated by commas, at least one.
std::vector<rl::tabular::LearnerEntry> compared_learners(const std::string& list) {
  std::vector<rl::tabular::LearnerEntry> learners;
  std::size_t at = 0;
  while (at <= list.size()) {
    std::size_t comma = list.find(',', at);
    if (comma == std::string::npos) comma = list.size();
    std::string item = list.substr(at, comma - at);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) {
      throw rl::InvalidOption("--compare = " + list +
                              ": allowed: learner names separated by "
                              "commas, e.g. sarsa,q-learning");
    }
    learners.push_back(rl::tabular::find_learner(item, "--compare"));
    at = comma + 1;
  }
  return learners;
}

std::vector<std::string> names_of(const std::vector<rl::tabular::LearnerEntry>& learners) {
  std::vector<std::string> names;
  for (const rl::tabular::LearnerEntry& l : learners) names.push_back(l.name);
  return names;
}

void print_cliff(rl::cli::Output& out, const Settings& s) {
  const FiniteMdp mdp = rl::mdp::cliff_walking();
  const double alpha = or_default(s.alpha, 0.5);
  const double epsilon = or_default(s.epsilon, 0.1);
  const double gamma = or_default(s.gamma, mdp.gamma());
  const int episodes = or_default(s.episodes, 500);
  const int runs = or_default(s.runs, out.quick() ? 10 : 100);
  const std::vector<rl::tabular::LearnerEntry> learners = compared_learners(s.compare);
  std::vector<std::string> titles;
  std::size_t title_width = 0;
  for (const rl::tabular::LearnerEntry& l : learners) {
    titles.push_back(l.title);
    title_width = std::max(title_width, l.title.size());
  }
  out.heading(
      fmt::format("{} on cliff walking - Sutton & Barto, Example 6.6 / Figure 6.4", listed(titles)),
      fmt::format("4x12 grid, -1 per step, -100 for stepping into the cliff C (and back "
                  "to S)\nalpha = {}, epsilon = {}, gamma = {}, Q_0 = 0, {} runs x {} "
                  "episodes",
                  number(alpha), number(epsilon), number(gamma), runs, episodes));
  const rl::tabular::LearnerSettings settings{
      .alpha = alpha, .gamma = gamma, .epsilon = epsilon, .n = s.n, .lambda = s.lambda};
  // One line per learner, the equation numbers in one column.
  std::vector<std::pair<std::string, std::string>> lines;  // (update, "(6.7)")
  std::size_t update_width = 0;
  for (const rl::tabular::LearnerEntry& l : learners) {
    std::string update = l.formula(settings);
    std::string reference;
    if (const std::size_t at = update.rfind("   ("); at != std::string::npos) {
      reference = update.substr(at + 3);
      update.erase(at);
    }
    update_width = std::max(update_width, update.size());
    lines.emplace_back(update, reference);
  }
  std::string formulas;
  for (std::size_t i = 0; i < learners.size(); ++i) {
    std::string line = fmt::format("{:<{}}  {:<{}}   {}", learners[i].title + ":", title_width + 1,
                                   lines[i].first, update_width, lines[i].second);
    line.erase(line.find_last_not_of(' ') + 1);
    formulas += (i == 0 ? "" : "\n    ") + line;
  }
  out.formula(formulas);

  const std::vector<rl::lessons::CliffMethod> methods =
      rl::lessons::cliff_figure({.learners = names_of(learners),
                                 .learning = settings,
                                 .runs = runs,
                                 .episodes = episodes,
                                 .seed = out.seed(),
                                 .threads = s.threads});

  rl::lessons::print_cliff_figure(out, methods, runs);
  out.notice(
      "Q-learning learns the optimal path right along the cliff (13 steps), but it learns the "
      "values of the greedy policy while it behaves epsilon-greedily, so now and then an "
      "exploratory step drops it into the cliff: its sum of rewards per episode stays lower. "
      "SARSA learns the values of the policy it follows, exploration included, and so prefers "
      "the safer path one or two rows up. Expected SARSA removes the variance of sampling A' "
      "and does at least as well as SARSA. With epsilon decayed towards 0 both SARSA and "
      "Q-learning would approach the optimal path.");
}

// ---------------------------------------------------------------------------------------------
// Figure 6.5: maximization bias

namespace mb = rl::mdp::maximization_bias;

// One run of `learner` on the maximization-bias MDP: 1 in each episode that took "left" in A.
std::vector<double> left_per_episode(const rl::tabular::LearnerEntry& learner,
                                     const rl::tabular::LearnerSettings& settings, int episodes,
                                     std::uint64_t stream, int run) {
  rl::mdp::MaximizationBiasEnv env;
  rl::tabular::AnyLearner agent = learner.make(env, settings);
  Rng rng = rl::make_rng(stream, static_cast<std::uint64_t>(run));
  std::vector<double> left(static_cast<std::size_t>(episodes), 0.0);
  for (int e = 0; e < episodes; ++e) {
    agent.run_episode(env, rng, {.on_step = [&](const StepInfo& i) {
                        if (i.transition.state == mb::kA && i.transition.action == mb::kLeft) {
                          left[static_cast<std::size_t>(e)] = 1.0;
                        }
                      }});
  }
  return left;
}

void print_bias(rl::cli::Output& out, const Settings& s) {
  const double alpha = or_default(s.alpha, 0.1);
  const double epsilon = or_default(s.epsilon, 0.1);
  const double gamma = or_default(s.gamma, 1.0);
  const int episodes = or_default(s.episodes, 300);
  const int runs = out.quick() ? std::min(s.bias_runs, 1000) : s.bias_runs;
  out.heading(
      "Maximization bias: Q-learning against Double Q-learning - Sutton & Barto, "
      "Example 6.7 / Figure 6.5",
      fmt::format("From A: right ends with 0, left leads to B with 0; B's 10 actions end "
                  "with N(-0.1, 1)\nalpha = {}, epsilon = {}, gamma = {}, Q_0 = 0, {} runs "
                  "x {} episodes",
                  number(alpha), number(epsilon), number(gamma), runs, episodes));
  out.formula(
      "Q1(S,A) <- Q1(S,A) + alpha [ R + gamma Q2(S', argmax_a Q1(S',a)) - Q1(S,A) ]  (6.10)\n"
      "    (or the same with 1 and 2 swapped, on a fair coin; act epsilon-greedily on Q1 + Q2)");
  const std::vector<rl::lessons::BiasCurve> curves =
      rl::lessons::bias_figure({.learners = {"q-learning", "double-q"},
                                .learning = {.alpha = alpha, .gamma = gamma, .epsilon = epsilon},
                                .runs = runs,
                                .episodes = episodes,
                                .seed = out.seed(),
                                .threads = s.threads});
  rl::lessons::print_bias_figure(out, curves, epsilon);
  out.notice(
      "all of B's actions are worth -0.1, but after a few visits some of their 10 noisy "
      "estimates are positive, and Q-learning's target max_a Q(B,a) takes the largest: left "
      "looks better than right (0), and Q-learning goes left most of the time for dozens of "
      "episodes. Double Q-learning picks the maximizing action with one table and values it "
      "with the other, whose estimate is unbiased, so it soon goes left only when it explores "
      "(epsilon/2 = 5% of the time). The book does not say how many actions B has: with more, "
      "the bias is larger and lasts longer.");
}

// ---------------------------------------------------------------------------------------------
// --map FILE: the chosen method on any map

// `map` and `mdp` were loaded and built before anything was printed.
void print_map(rl::cli::Output& out, const Settings& s, const rl::mdp::GridworldMap& map,
               const FiniteMdp& mdp) {
  const double alpha = or_default(s.alpha, 0.5);
  const double epsilon = or_default(s.epsilon, 0.1);
  const double gamma = or_default(s.gamma, mdp.gamma());
  const int episodes = or_default(s.episodes, out.quick() ? 100 : 500);
  const int runs = or_default(s.runs, out.quick() ? 2 : 10);
  const int max_steps = map.time_limit > 0 ? map.time_limit : 10000;
  const rl::tabular::LearnerEntry learner = rl::tabular::find_learner(s.method);
  const rl::tabular::LearnerSettings settings{
      .alpha = alpha, .gamma = gamma, .epsilon = epsilon, .n = s.n, .lambda = s.lambda};
  out.heading(fmt::format("{} on {}", learner.title, mdp.name()),
              fmt::format("{} states, {} actions; alpha = {}, epsilon = {}, gamma = {}, Q_0 = 0\n"
                          "{} runs x {} episodes of at most {} steps",
                          mdp.num_states(), mdp.num_actions(), number(alpha), number(epsilon),
                          number(gamma), runs, episodes, max_steps));
  for (const std::string& warning : rl::mdp::validate_gridworld(map)) {
    out.line("  warning: " + warning);
  }
  out.formula(learner.formula(settings));

  const rl::tabular::EpisodeOptions limit{.max_steps = max_steps};
  const rl::tabular::TraceLabels labels = trace_labels(mdp, out);
  const std::uint64_t stream = rl::derive_seed(out.seed(), kMap);
  struct MapRun {
    std::vector<double> steps;
    std::vector<double> rewards;
    ActionValues q;
    int truncated = 0;
  };
  // Run 0 traces and steps (on this thread); the others run in parallel without output.
  auto one_run = [&](int r, bool interactive) {
    MapRun result;
    rl::mdp::MdpEnvironment env(mdp);
    Rng rng = rl::make_rng(stream, static_cast<std::uint64_t>(r));
    rl::tabular::AnyLearner agent = learner.make(env, settings);
    for (int e = 0; e < episodes; ++e) {
      const EpisodeStats stats =
          agent.run_episode(env, rng,
                            interactive && out.trace() ? trace_lines(out, labels, e)
                                                       : rl::tabular::EpisodeObservers{},
                            limit, e);
      result.steps.push_back(stats.steps);
      result.rewards.push_back(stats.total_reward);
      result.truncated += stats.truncated ? 1 : 0;
      if (interactive && out.options().step) {
        out.line(fmt::format("episode {}: {} steps, sum of rewards {}", e + 1, stats.steps,
                             number(stats.total_reward)));
        print_q(out, mdp, agent.q(), fmt::format("after episode {}", e + 1));
        out.pause(fmt::format("episode {}", e + 1));
      }
    }
    result.q = agent.q();
    return result;
  };
  const MapRun first = one_run(0, true);
  std::vector<MapRun> others =
      runs > 1
          ? for_each_run<MapRun>(runs - 1, s.threads, [&](int r) { return one_run(r + 1, false); })
          : std::vector<MapRun>{};
  std::vector<std::vector<double>> steps = {first.steps};
  std::vector<std::vector<double>> rewards = {first.rewards};
  int truncated = first.truncated;
  for (const MapRun& r : others) {
    steps.push_back(r.steps);
    rewards.push_back(r.rewards);
    truncated += r.truncated;
  }
  out.chart({{.name = "steps per episode", .y = smooth(mean_of(steps), 10), .x = {}}},
            {.title = "Steps per episode (mean over runs, smoothed over 10 episodes)",
             .x_label = "episodes",
             .y_label = "",
             .width = 96,
             .height = 12},
            {{.name = "steps per episode", .y = mean_of(steps), .x = {}}});
  out.chart({{.name = "sum of rewards", .y = smooth(mean_of(rewards), 10), .x = {}}},
            {.title = "Sum of rewards per episode (mean over runs, smoothed over 10 episodes)",
             .x_label = "episodes",
             .y_label = "",
             .width = 96,
             .height = 12},
            {{.name = "sum of rewards", .y = mean_of(rewards), .x = {}}});
  if (out.writes_csv()) {
    rl::text::Table per_run;  // one row per run, for the CSV
    per_run.title = "Each run";
    per_run.columns = {"run", "mean steps per episode", "mean sum of rewards",
                       "episodes stopped at the step limit"};
    for (std::size_t r = 0; r < steps.size(); ++r) {
      per_run.add_row({static_cast<double>(r + 1), mean_of_range(steps[r], 0, steps[r].size()),
                       mean_of_range(rewards[r], 0, rewards[r].size()),
                       static_cast<double>(r == 0 ? first.truncated : others[r - 1].truncated)});
    }
    out.csv(per_run.title, rl::text::to_csv(per_run));
  }
  print_q(out, mdp, first.q, fmt::format("run 1 after {} episodes", episodes));
  const int max_path = std::max(100, 4 * mdp.num_states());
  const Path path = greedy_path(mdp, first.q, rl::derive_seed(stream, 1u << 20), max_path);
  print_pictures(out, {render_path(mdp, path, "one greedy episode (run 1)", out)});
  out.line("  greedy episode: " + path_summary(path, max_path));
  if (truncated > 0) {
    out.line(fmt::format("  {} of {} episodes were stopped at the {}-step limit", truncated,
                         runs * episodes, max_steps));
  }
  out.notice(
      "the value grid shows max_a Q after learning and the arrows the greedy actions (several "
      "for ties; cells never visited keep Q_0 = 0 and stay blank). Compare methods on the "
      "same map with --method, and the effect of exploration with --epsilon: on-policy methods "
      "(sarsa, expected-sarsa, n-step-sarsa, sarsa-lambda) learn the values of the "
      "epsilon-greedy policy they follow, the off-policy ones (q-learning, double-q, q-lambda) "
      "those of the greedy policy.");
}

int run_lesson_control(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-control",
                         "TD control: SARSA on the windy gridworld, SARSA vs Q-learning vs "
                         "Expected SARSA on cliff walking, Q vs Double Q on maximization bias");
  Settings s;
  app.add_count("--episodes", s.episodes,
                "Episodes per run (default: each figure's own, 170 / 500 / 300; 500 with --map)");
  app.add_count("--runs", s.runs, "Runs averaged in Figure 6.4 (default 100) and with --map (10)",
                1, 100000);
  app.add_count("--bias-runs", s.bias_runs, "Runs averaged in Figure 6.5", 1, 1000000);
  app.add_real("--alpha", s.alpha, "Step size (default: 0.5; 0.1 in Figure 6.5)", 1e-6, 1.0);
  app.add_probability("--epsilon", s.epsilon, "Exploration of the epsilon-greedy policies (0.1)");
  app.add_probability("--gamma", s.gamma, "Discount (default: the problem's own, 1 here)");
  app.add_text("--map", s.map_file, "Run --method on this gridworld map instead (see README)");
  app.add_choice("--method", s.method, "Learner for --map", rl::tabular::learner_names());
  app.add_text("--compare", s.compare,
               "Learners of Figure 6.4, separated by commas (any of --method's choices)");
  app.add_count("--n", s.n, "n of n-step SARSA", 1, 100000);
  app.add_probability("--lambda", s.lambda, "lambda of sarsa-lambda and q-lambda");
  app.add_count("--threads", s.threads, "Worker threads (the results do not depend on it)", 1, 256);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  // A bad map file is a usage error before anything is printed.
  std::optional<rl::mdp::GridworldMap> map;
  std::optional<FiniteMdp> map_mdp;
  compared_learners(s.compare);  // an unknown name is a usage error, before any output
  if (!s.map_file.empty()) {
    map = rl::mdp::load_gridworld_map(s.map_file);
    map_mdp = rl::mdp::build_gridworld(*map);
  }

  out.heading("TD control (Sutton & Barto, sections 6.4-6.7)",
              "Learning q from experience and acting epsilon-greedily on it: on-policy (SARSA, "
              "Expected SARSA)\nand off-policy (Q-learning, Double Q-learning)");
  if (map) {
    print_map(out, s, *map, *map_mdp);
    return 0;
  }
  print_windy(out, s);
  out.pause("Figure 6.3");
  print_cliff(out, s);
  out.pause("Figure 6.4");
  print_bias(out, s);
  return 0;
}

// The tour's picture: Example 6.6's two paths on cliff walking, greedy with respect to the mean Q
// of 10 runs of 500 episodes: SARSA learns the safe path away from the edge, Q-learning the
// optimal one along it.
void preview_control(rl::cli::Output& out) {
  const FiniteMdp mdp = rl::mdp::cliff_walking();
  const std::uint64_t base = rl::derive_seed(out.seed(), kCliff);
  const int runs = 10;
  ActionValues sarsa_q = ActionValues::Zero(mdp.num_states(), mdp.num_actions());
  ActionValues q_q = sarsa_q;
  const rl::tabular::LearnerSettings settings{.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1};
  const rl::tabular::LearnerEntry sarsa = rl::tabular::find_learner("sarsa");
  const rl::tabular::LearnerEntry q_learning = rl::tabular::find_learner("q-learning");
  for (int r = 0; r < runs; ++r) {
    sarsa_q += cliff_run(mdp, sarsa, settings, 500, rl::derive_seed(base, 0), r).q / runs;
    q_q += cliff_run(mdp, q_learning, settings, 500, rl::derive_seed(base, 1), r).q / runs;
  }
  const Path sarsa_path = greedy_path(mdp, sarsa_q, 1, kMaxCliffPath);
  const Path q_path = greedy_path(mdp, q_q, 1, kMaxCliffPath);
  // Compact: one character a cell (the full lesson draws the boxed grids).
  auto picture = [&](const Path& path, const std::string& title) {
    const auto& layout = *mdp.grid();
    std::vector<std::string> cells(static_cast<std::size_t>(layout.rows * layout.cols), ".");
    for (int cell = 0; cell < layout.rows * layout.cols; ++cell) {
      const std::string& label = layout.cell_label[static_cast<std::size_t>(cell)];
      if (!label.empty()) cells[static_cast<std::size_t>(cell)] = label.substr(0, 1);
    }
    for (std::size_t i = 0; i < path.states.size(); ++i) {
      const int cell = layout.state_cell[static_cast<std::size_t>(path.states[i])];
      const std::uint16_t d = rl::cli::direction_of(mdp.action_name(path.actions[i]));
      if (cell >= 0 && i > 0) {
        cells[static_cast<std::size_t>(cell)] = d == rl::text::kUp     ? out.glyph("↑", "^")
                                                : d == rl::text::kDown ? out.glyph("↓", "v")
                                                : d == rl::text::kLeft ? out.glyph("←", "<")
                                                                       : out.glyph("→", ">");
      }
    }
    std::string text = title + "\n";
    for (int r = 0; r < layout.rows; ++r) {
      text += "  ";
      for (int c = 0; c < layout.cols; ++c) {
        text += cells[static_cast<std::size_t>(r * layout.cols + c)] + " ";
      }
      text += "\n";
    }
    return text + "  " + path_summary(path, kMaxCliffPath);
  };
  out.line(
      rl::text::side_by_side({picture(sarsa_path, "SARSA learns the safe path (mean Q of 10 runs)"),
                              picture(q_path, "Q-learning the optimal one, along the cliff")},
                             6));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-control",
     .summary = "TD control: SARSA, Q-learning, Expected SARSA, Double Q, on any map",
     .figure = "S&B Fig 6.3, 6.4, 6.5",
     .run = run_lesson_control,
     .order = 40,
     .preview = preview_control}};

}  // namespace

namespace rl::lessons {

std::vector<CliffMethod> cliff_figure(const CliffSettings& settings) {
  const FiniteMdp mdp = rl::mdp::cliff_walking();
  // Learner i of the list draws from stream i, so the default three keep their numbers.
  const std::uint64_t base = rl::derive_seed(settings.seed, kCliff);
  std::vector<CliffMethod> methods;
  for (std::size_t i = 0; i < settings.learners.size(); ++i) {
    const rl::tabular::LearnerEntry learner =
        rl::tabular::find_learner(settings.learners[i], "--compare");
    CliffMethod m;
    m.name = learner.title;
    m.runs = for_each_run<CliffRun>(settings.runs, settings.threads, [&](int r) {
      return cliff_run(mdp, learner, settings.learning, settings.episodes, rl::derive_seed(base, i),
                       r);
    });
    std::vector<std::vector<double>> rewards;
    for (const CliffRun& r : m.runs) rewards.push_back(r.rewards);
    m.mean_rewards = mean_of(rewards);
    std::map<std::vector<State>, int> count_of_path;
    const GreedyPath* common = nullptr;
    for (const CliffRun& r : m.runs) {
      if (!r.greedy.reached_terminal) continue;
      ++m.reached;
      const int count = ++count_of_path[r.greedy.states];
      if (common == nullptr || count > count_of_path[common->states]) common = &r.greedy;
    }
    m.has_common_path = common != nullptr;
    m.common_path = common != nullptr ? *common : m.runs.front().greedy;
    methods.push_back(std::move(m));
  }
  return methods;
}

GreedyPath greedy_path(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q, std::uint64_t seed,
                       int max_steps) {
  rl::mdp::MdpEnvironment env(mdp);
  Rng rng = rl::make_rng(seed);
  GreedyPath path;
  State s = env.reset(rng);
  for (int t = 0; t < max_steps; ++t) {
    const auto legal = mdp.legal_actions(s);
    Action best = legal.front();
    for (const Action a : legal) {
      if (q(s, a) > q(s, best)) best = a;
    }
    path.states.push_back(s);
    path.actions.push_back(best);
    const rl::mdp::StepResult r = env.step(best, rng);
    path.total_reward += r.reward;
    s = r.next;
    if (r.terminated) {
      path.reached_terminal = true;
      break;
    }
  }
  return path;
}

std::string render_path(const mdp::FiniteMdp& mdp, const GreedyPath& path, const std::string& title,
                        cli::Output& out) {
  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  std::vector<std::uint16_t> arrows(static_cast<std::size_t>(shape.rows * shape.cols), 0);
  const auto& layout = *mdp.grid();
  for (std::size_t i = 0; i < path.states.size(); ++i) {
    const int cell = layout.state_cell[static_cast<std::size_t>(path.states[i])];
    if (cell >= 0) {
      arrows[static_cast<std::size_t>(cell)] |=
          rl::cli::direction_of(mdp.action_name(path.actions[i]));
    }
  }
  return out.policy_grid_block(shape, arrows, title, rl::cli::policy_cells(mdp, arrows));
}

WindyRun windy_run(const WindySettings& settings) {
  return windy_run_observed(settings, {});
}

void print_windy_chart(cli::Output& out, const std::vector<WindyRun>& runs) {
  std::vector<rl::text::Series> series;
  for (const WindyRun& r : runs) {
    series.push_back({.name = r.name, .y = r.episodes, .x = r.time_steps});
  }
  out.chart(series, {.title = "Figure 6.3: episodes completed against time steps",
                     .x_label = "time steps",
                     .y_label = "episodes",
                     .width = 96,
                     .height = 14});
}

void print_cliff_figure(cli::Output& out, const std::vector<CliffMethod>& methods, int runs) {
  const FiniteMdp mdp = rl::mdp::cliff_walking();
  const int episodes = methods.empty() ? 0 : static_cast<int>(methods.front().mean_rewards.size());
  std::vector<rl::text::Series> series;
  std::vector<rl::text::Series> unsmoothed;  // for the CSV
  // One row per run for the CSV: each run's rewards and its final greedy path.
  rl::text::Table per_run;
  per_run.title = "Figure 6.4: each run";
  per_run.columns = {"method",
                     "run",
                     "mean sum of rewards",
                     "mean of the last 100",
                     "greedy path reaches G",
                     "greedy path steps",
                     "greedy path return"};
  rl::text::Table table;
  table.title = "Sum of rewards per episode (mean over runs)";
  table.row_label_header = "method";
  table.columns = {"episodes 1-" + std::to_string(episodes),
                   fmt::format("last {}", std::min(100, episodes)), "greedy path reaches G",
                   "its steps"};
  table.precision = {1, 1};
  // Each run's final greedy path. With a constant α the estimates keep moving, so in a few runs
  // the greedy policy is caught in a loop; the pictures show the most common path among the
  // runs that reach G.
  for (const rl::lessons::CliffMethod& m : methods) {
    const std::vector<double>& mean = m.mean_rewards;
    series.push_back({.name = m.name, .y = smooth(mean, 10), .x = {}});
    unsmoothed.push_back({.name = m.name, .y = mean, .x = {}});
    const std::size_t n = mean.size();
    for (std::size_t r = 0; r < m.runs.size(); ++r) {
      const std::vector<double>& y = m.runs[r].rewards;
      const rl::lessons::GreedyPath& g = m.runs[r].greedy;
      per_run.add_row({m.name, static_cast<double>(r + 1), mean_of_range(y, 0, y.size()),
                       mean_of_range(y, y.size() - std::min<std::size_t>(100, y.size()), y.size()),
                       std::string(g.reached_terminal ? "yes" : "no"),
                       static_cast<double>(g.states.size()), g.total_reward});
    }
    table.add_row(
        m.name,
        {mean_of_range(mean, 0, n), mean_of_range(mean, n - std::min<std::size_t>(100, n), n),
         fmt::format("in {} of {} runs", m.reached, runs),
         m.has_common_path ? fmt::format("{} (most common)", m.common_path.states.size())
                           : std::string("-")});
  }
  out.chart(series,
            {.title = "Figure 6.4: sum of rewards during episode (mean over runs, "
                      "smoothed over 10 episodes)",
             .x_label = "episodes",
             .y_label = "",
             .width = 96,
             .height = 14,
             .y_min = -100.0,
             .y_max = 0.0},
            unsmoothed);
  out.table(table);
  out.csv(per_run.title, rl::text::to_csv(per_run));
  std::vector<std::string> pictures;
  for (const rl::lessons::CliffMethod& m : methods) {
    pictures.push_back(render_path(mdp, m.common_path, m.name + "'s most common greedy path", out));
  }
  print_pictures(out, pictures);
}

std::vector<BiasCurve> bias_figure(const BiasSettings& settings) {
  const std::uint64_t base = rl::derive_seed(settings.seed, kBias);
  std::vector<BiasCurve> curves;
  for (std::size_t i = 0; i < settings.learners.size(); ++i) {
    const rl::tabular::LearnerEntry learner = rl::tabular::find_learner(settings.learners[i]);
    const auto left =
        for_each_run<std::vector<double>>(settings.runs, settings.threads, [&](int r) {
          return left_per_episode(learner, settings.learning, settings.episodes,
                                  rl::derive_seed(base, i), r);
        });
    BiasCurve curve{.name = learner.title, .left_percent = mean_of(left)};
    for (double& x : curve.left_percent) x *= 100.0;
    curves.push_back(std::move(curve));
  }
  return curves;
}

void print_bias_figure(cli::Output& out, const std::vector<BiasCurve>& curves, double epsilon) {
  const std::size_t episodes = curves.empty() ? 0 : curves.front().left_percent.size();
  std::vector<rl::text::Series> series;
  for (const BiasCurve& c : curves)
    series.push_back({.name = c.name, .y = c.left_percent, .x = {}});
  series.push_back(
      {.name = "optimal (epsilon/2)", .y = std::vector<double>(episodes, 50.0 * epsilon), .x = {}});
  out.chart(series, {.title = "Figure 6.5: % left actions from A",
                     .x_label = "episodes",
                     .y_label = "% left",
                     .width = 96,
                     .height = 14,
                     .y_min = 0.0,
                     .y_max = 100.0});
  rl::text::Table table;
  table.title = "% left actions from A (mean over runs)";
  table.row_label_header = "episode";
  for (const BiasCurve& c : curves) {
    table.columns.push_back(c.name);
    table.precision.push_back(1);
  }
  for (const int e : {1, 10, 20, 50, 100, 200, 300}) {
    if (static_cast<std::size_t>(e) > episodes) break;
    const std::size_t i = static_cast<std::size_t>(e - 1);
    std::vector<rl::text::Cell> row;
    for (const BiasCurve& c : curves) row.emplace_back(c.left_percent[i]);
    table.add_row(std::to_string(e), row);
  }
  out.table(table);
}

}  // namespace rl::lessons
