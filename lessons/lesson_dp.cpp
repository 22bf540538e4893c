// lesson-dp: dynamic programming, Sutton & Barto chapter 4.
//
// The default walk-through follows the book:
//   1. iterative policy evaluation on the 4×4 gridworld (Example 4.1, Figure 4.1);
//   2. v_π, v* and π* on the 5×5 gridworld (Example 3.5, Figures 3.2 and 3.5);
//   3. policy iteration versus value iteration, measured (the course lecture's comparison);
//   4. the gambler's problem (Example 4.3, Figure 4.3);
//   5. Jack's car rental (Example 4.2, Figure 4.2);
//   6. FrozenLake 4×4, slippery: V* and π* at the γ of --gamma.
// With --problem NAME or --map FILE the lesson runs sections 1, 3 and the v*/π* picture on that
// problem instead. --trace prints every backup of the --state, --step pauses between sweeps.
//
// Each section computes its numbers with a function of lessons/lesson_dp.hpp (defined at the end
// of this file, in namespace rl::lessons) and then prints them (section_evaluation, ...).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "lessons/lesson_dp.hpp"

#include "lessons/cli/blocks.hpp"
#include "lessons/cli/grid_csv.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/csv.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/progress.hpp"
#include "lessons/text/table.hpp"
#include "mdp/catalogue.hpp"
#include "mdp/gambler.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/jacks_car_rental.hpp"
#include "tabular/backward_induction.hpp"
#include "tabular/dp_backup.hpp"
#include "tabular/modified_policy_iteration.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/policy_iteration.hpp"
#include "tabular/q_value_iteration.hpp"
#include "tabular/value_iteration.hpp"

namespace {

using rl::Action;
using rl::State;
using rl::mdp::FiniteMdp;
using rl::mdp::TabularPolicy;
using rl::tabular::ActionSets;
using rl::tabular::Values;
using Clock = std::chrono::steady_clock;

struct Settings {
  std::string problem;
  std::string map_file;
  std::string method = "value-iteration";
  std::string state;
  double gamma = std::numeric_limits<double>::quiet_NaN();  // NaN: the problem's own γ
  double theta = 1e-4;
  double budget = 2e8;  // --budget: state-action backups a method may spend
};

// The tight θ of the final v*/π* pictures (the book's "small positive number").
constexpr double kTightTheta = 1e-10;

// The sweeps of --budget on this model: budget / (state-action pairs), at least 1.
int budget_sweeps(double budget, const FiniteMdp& mdp) {
  const double sweeps = std::floor(budget / static_cast<double>(mdp.num_pairs()));
  return static_cast<int>(std::clamp(sweeps, 1.0, 1e9));
}

// Above this many states the lesson skips the exact (sparse LU) solves: their fill-in grows
// faster than the model.
constexpr int kExactSolveLimit = 250'000;

// A progress bar on stderr for the sweeps of one method on a large model (TTY only).
std::unique_ptr<rl::text::ProgressBar> sweep_bar(const rl::cli::Output& out, const FiniteMdp& mdp,
                                                 const std::string& label, int sweeps) {
  if (mdp.num_pairs() < 100'000 || out.quick()) return nullptr;
  return std::make_unique<rl::text::ProgressBar>(label, sweeps, true, out.style().unicode);
}

struct Context {
  rl::cli::Output& out;
  Settings settings;
  std::optional<State> trace_state;  // --trace: the state whose backups are printed

  std::string t(const std::string& text) const { return rl::text::styled_text(text, out.style()); }
  void line(const std::string& text = "") const { out.line(t(text)); }
  void formula(const std::string& text) const { out.formula(t(text)); }
  void notice(const std::string& text) const { out.notice(t(text)); }
  void heading(const std::string& title, const std::string& subtitle) const {
    out.heading(t(title), t(subtitle));
  }
  // --step: a pause with a label.
  void pause(const std::string& what) const { out.pause(t(what)); }
};

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string gamma_text(double gamma) {
  return fmt::format("{:g}", gamma);
}

std::vector<std::vector<Action>> to_lists(const ActionSets& sets) {
  std::vector<std::vector<Action>> lists(static_cast<std::size_t>(sets.num_states()));
  for (State s = 0; s < sets.num_states(); ++s) {
    lists[static_cast<std::size_t>(s)].assign(sets[s].begin(), sets[s].end());
  }
  return lists;
}

std::string action_list(const FiniteMdp& mdp, std::span<const Action> actions) {
  std::string text;
  for (Action a : actions) text += (text.empty() ? "" : " ") + mdp.action_name(a);
  return text.empty() ? "-" : text;
}

// A state given as an index ("12") or a name ("(1,1)", "$25").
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

FiniteMdp frozen_lake_4x4() {
  return rl::mdp::frozen_lake({.size = 4, .slippery = true});
}

State most_likely_start(const FiniteMdp& mdp) {
  Eigen::Index s = 0;
  mdp.start_distribution().maxCoeff(&s);
  return static_cast<State>(s);
}

// --- Grids ---------------------------------------------------------------------------------

using rl::cli::block_width;

// A grid too wide for boxes, as a plain table: one row per grid row, one column per grid column.
std::string grid_as_table(const FiniteMdp& mdp, const std::vector<double>& cells,
                          const std::string& title, int precision, const rl::text::Style& style) {
  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  rl::text::Table table;
  table.title = title + " (rows × columns of the grid)";
  table.default_precision = precision;
  for (int col = 0; col < shape.cols; ++col) table.columns.push_back(std::to_string(col));
  for (int row = 0; row < shape.rows; ++row) {
    std::vector<rl::text::Cell> line;
    for (int col = 0; col < shape.cols; ++col) {
      const double value = cells[static_cast<std::size_t>(row * shape.cols + col)];
      if (std::isfinite(value)) {
        line.emplace_back(value);
      } else {
        line.emplace_back(std::monostate{});
      }
    }
    table.add_row(std::to_string(row), std::move(line));
  }
  return rl::text::render(table, style);
}

}  // namespace

// The pictures of v and of the greedy actions, exported through lesson_dp.hpp.
namespace rl::lessons {

// v on the grid, with fewer decimals on wide grids (cliff walking, the windy gridworld) so that
// it fits 100 columns, as a table when even whole numbers do not fit, and summarised (shape,
// range, a down-sampled heat view) when the table does not fit either.
// With --csv, v is also written as <title>.csv, one row per state drawn, at full precision.
std::string value_grid(const rl::mdp::FiniteMdp& mdp, const rl::mdp::Values& v,
                       const std::string& title, int precision, rl::cli::Output& out) {
  const rl::text::Style& style = out.style();
  out.grid_csv(title, rl::cli::value_cells(mdp, v));
  const std::vector<double> cells = rl::cli::values_on_grid(mdp, v);
  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  // A grid that cannot fit 100 columns even with whole numbers: the renderer's summary.
  const rl::text::GridLimits limits{.max_width = 100, .max_height = 200};
  if (!rl::text::grid_may_fit(shape, limits)) {
    return rl::text::render_value_summary(shape, cells, title, limits, style);
  }
  for (int p = precision; p >= 0; --p) {
    std::string grid = rl::text::render_value_grid(
        shape, cells,
        {.title = title, .precision = p, .heat = true, .cell_width = 0, .limits = {0, 0}}, style);
    if (rl::cli::block_width(grid) <= 100) return grid;
  }
  for (int p = precision; p >= 0; --p) {
    std::string table = grid_as_table(mdp, cells, title, p, style);
    if (rl::cli::block_width(table) <= 100) return table;
  }
  return rl::text::render_value_summary(shape, cells, title, limits, style);
}

// The actions on the grid as arrows (ties: several), or a summary when the grid is too wide.
// With --csv, also written as <title>.csv: π(a|s) uniform over each state's actions.
std::string arrow_grid(const rl::mdp::FiniteMdp& mdp, const rl::tabular::ActionSets& actions,
                       const std::string& title, rl::cli::Output& out) {
  const rl::text::Style& style = out.style();
  const std::vector<std::uint16_t> arrows = rl::cli::arrows_on_grid(mdp, to_lists(actions));
  out.grid_csv(title, rl::cli::policy_cells(mdp, arrows));
  // Too wide for 100 columns: the renderer summarises it.
  return rl::text::render_policy_grid(rl::cli::grid_shape(mdp), arrows, title, style,
                                      {.max_width = 100, .max_height = 200});
}

}  // namespace rl::lessons

namespace {

using rl::lessons::arrow_grid;
using rl::lessons::value_grid;

// Whether every action is a move the arrow grids can draw (up, down_left, stay, ...).
bool arrows_drawable(const FiniteMdp& mdp) {
  for (Action a = 0; a < mdp.num_actions(); ++a) {
    if (rl::cli::direction_of(mdp.action_name(a)) == 0) return false;
  }
  return true;
}

// Prints blocks side by side, as many per line as fit in 100 columns.
void print_blocks(const Context& c, const std::vector<std::string>& blocks, int gap = 3) {
  rl::cli::print_blocks(c.out, blocks, {.gap = gap});
}

// --- Tracing one backup --------------------------------------------------------------------

// "r + γ Σ p v(s')" of pair k = (s,a) under v, spelled out (at most three successors).
std::string spelled_q(const FiniteMdp& mdp, State s, int k, const Values& v, double gamma,
                      const std::string& v_name) {
  std::string sum;
  int shown = 0;
  const auto outcomes = mdp.pair_outcomes(k);
  for (const rl::mdp::Outcome& o : outcomes) {
    const double vn = o.terminal ? 0.0 : v[o.next];
    if (shown < 3) {
      sum += fmt::format("{}{}{}({})={:.2f}", sum.empty() ? "" : " + ",
                         o.prob == 1.0 ? "" : fmt::format("{:.3g}·", o.prob), v_name,
                         mdp.state_name(o.next), vn);
    }
    ++shown;
  }
  if (shown > 3) sum += fmt::format(" + … ({} more)", shown - 3);
  if (outcomes.empty()) sum = "0";
  return fmt::format("{:.2f} + {}·[{}] = {:.2f}", mdp.pair_reward(k), gamma_text(gamma), sum,
                     rl::tabular::expected_update(mdp, v, gamma, s, mdp.pair_action(k)));
}

// The expected update of s (eq. 4.5) from v_k to v_{k+1}.
void trace_expectation(const Context& c, const FiniteMdp& mdp, const TabularPolicy& pi,
                       const Values& before, const Values& after, double gamma, State s, int k) {
  c.line(fmt::format("  trace, sweep {}: v_{}({}) = Σ_a π(a|s) [ r(s,a) + γ Σ p v_{}(s') ]", k, k,
                     mdp.state_name(s), k - 1));
  for (int pair = mdp.pair_begin(s); pair < mdp.pair_end(s); ++pair) {
    const Action a = mdp.pair_action(pair);
    if (pi.prob(s, a) == 0.0) continue;
    c.line(fmt::format("      π({})={:.3g}  {}", mdp.action_name(a), pi.prob(s, a),
                       spelled_q(mdp, s, pair, before, gamma, fmt::format("v_{}", k - 1))));
  }
  c.line(fmt::format("      v_{}({}) = {:.4f}   (was {:.4f})", k, mdp.state_name(s), after[s],
                     before[s]));
}

// The optimality backup of s (eq. 4.10) from v_k to v_{k+1}.
void trace_optimality(const Context& c, const FiniteMdp& mdp, const Values& before,
                      const Values& after, double gamma, State s, int k) {
  c.line(fmt::format("  trace, sweep {}: v_{}({}) = max_a [ r(s,a) + γ Σ p v_{}(s') ]", k, k,
                     mdp.state_name(s), k - 1));
  for (int pair = mdp.pair_begin(s); pair < mdp.pair_end(s); ++pair) {
    c.line(fmt::format("      {:<8} {}", mdp.action_name(mdp.pair_action(pair)),
                       spelled_q(mdp, s, pair, before, gamma, fmt::format("v_{}", k - 1))));
  }
  c.line(fmt::format("      v_{}({}) = {:.4f}   (was {:.4f})", k, mdp.state_name(s), after[s],
                     before[s]));
}

// --- v*, π* by the method of --method --------------------------------------------------------

using rl::lessons::Solution;

rl::lessons::SolveSettings solve_settings(const Context& c) {
  return {.method = c.settings.method, .theta = kTightTheta, .budget = c.settings.budget};
}

// A progress bar on stderr for each long run on a large model (TTY only).
rl::lessons::SweepProgress progress_bars(const Context& c, const FiniteMdp& mdp) {
  return [&c, &mdp](const std::string& label, int sweeps) -> rl::tabular::SweepObserver {
    std::shared_ptr<rl::text::ProgressBar> bar = sweep_bar(c.out, mdp, label, sweeps);
    if (!bar) return {};
    return [bar](const rl::tabular::SweepInfo&) { bar->advance(); };
  };
}

Solution solve(const Context& c, const FiniteMdp& mdp, double gamma) {
  return rl::lessons::solve_optimal(mdp, gamma, solve_settings(c), progress_bars(c, mdp));
}

// v* and π*: on the grid when the MDP has one, otherwise as a table.
void print_optimal(const Context& c, const FiniteMdp& mdp, const Solution& sol, int precision) {
  c.line("  " + sol.how);
  if (mdp.grid() && arrows_drawable(mdp)) {
    print_blocks(c, {value_grid(mdp, sol.values, "v*", precision, c.out),
                     arrow_grid(mdp, sol.optimal_actions, "π* (all optimal actions)", c.out)});
    return;
  }
  if (mdp.grid()) print_blocks(c, {value_grid(mdp, sol.values, "v*", precision, c.out)});
  rl::text::Table table;
  table.title = c.t(fmt::format("v* and the optimal actions of {}", mdp.name()));
  table.row_label_header = "state";
  table.columns = {"v*", "optimal actions"};
  table.precision = {precision + 2};
  const int limit = c.out.quick() ? 20 : 200;
  for (State s = 0; s < mdp.num_states() && s < limit; ++s) {
    table.add_row(mdp.state_name(s),
                  {sol.values[s], c.t(action_list(mdp, sol.optimal_actions[s]))});
  }
  c.out.table(table);
  if (mdp.num_states() > limit) c.line(fmt::format("  ({} more states)", mdp.num_states() - limit));
}

// --- Section 1: iterative policy evaluation (Figure 4.1) --------------------------------------

void section_evaluation(const Context& c, const FiniteMdp& mdp, double gamma, bool book) {
  const double theta = c.settings.theta;
  if (book) {
    c.heading("Iterative policy evaluation — Sutton & Barto, Example 4.1 / Figure 4.1",
              "4×4 gridworld · terminals at both corners (G) · reward −1 per move · γ = 1 · "
              "random policy π");
  } else {
    c.heading(fmt::format("Iterative policy evaluation on {}", mdp.name()),
              fmt::format("{} states · equiprobable random policy π · γ = {}", mdp.num_states(),
                          gamma_text(gamma)));
  }
  c.formula("v_{k+1}(s) = Σ_a π(a|s) Σ_s' p(s'|s,a) [ r + γ v_k(s') ]                 (eq. 4.5)");
  // --trace prints each backup of the traced state, --step pauses after each of sweeps 1 … 10.
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  auto watch = [&](const rl::lessons::SweepStep& step) {
    if (c.trace_state) {
      trace_expectation(c, mdp, pi, step.before, step.after, gamma, *c.trace_state, step.sweep);
    }
    if (step.sweep <= 10 && c.out.options().step) {
      c.line(fmt::format("  sweep {}: max |Δ| = {:.4g}", step.sweep, step.delta));
      c.pause(fmt::format("sweep {}", step.sweep));
    }
  };
  const rl::lessons::EvaluationFigure fig = rl::lessons::policy_evaluation_figure(
      mdp, {.gamma = gamma, .theta = theta, .find_first_optimal = book}, watch);

  if (mdp.grid() && arrows_drawable(mdp) && mdp.num_states() <= 64) {
    rl::lessons::print_evaluation_snapshots(c.out, mdp, fig.snapshots);
  } else if (mdp.grid()) {
    const rl::lessons::EvaluationSnapshot& last = fig.snapshots.back();
    print_blocks(c, {value_grid(mdp, last.values, last.title, 1, c.out)});
  }

  // The exact solve and the sweep counts of both sweep modes.
  c.line(fmt::format("  sweeps until max |Δ| < {:g}: synchronous {}{}, in place {}{}", theta,
                     fig.sweeps, fig.converged ? "" : " (not converged)", fig.in_place_sweeps,
                     fig.in_place_converged ? "" : " (not converged)"));
  c.line("  " + (fig.exact_error
                     ? fmt::format("exact solve of (I − γP^π) v = r^π: max |v_k − v_π| = {:.1e}",
                                   *fig.exact_error)
                     : fmt::format("exact solve: {}", fig.exact_failure)));
  c.line();
  if (book) {
    c.notice(fmt::format(
        "the greedy policy is optimal {}, long before the values converge; in-place sweeps "
        "use new values at once and need {} sweeps instead of {}.",
        fig.first_optimal_k ? "already at k = " + *fig.first_optimal_k : "not in these pictures",
        fig.in_place_sweeps, fig.sweeps));
  }
}

// --- Section 2: Example 3.5 --------------------------------------------------------------------

void section_gridworld_35(const Context& c) {
  const FiniteMdp mdp = rl::mdp::sutton_barto_gridworld_3_5();
  c.heading("The gridworld of Sutton & Barto, Example 3.5 / Figures 3.2 and 3.5",
            "5×5 · from A every action: +10 and on to A′, from B: +5 and on to B′ · off the grid "
            "−1 · γ = 0.9");
  c.formula("v_π = r^π + γ P^π v_π   solved exactly: (I − γP^π) v_π = r^π            (eq. 4.4)");
  const rl::lessons::GridworldFigure fig = rl::lessons::gridworld_figure(solve_settings(c));
  print_blocks(c, {value_grid(mdp, fig.v_pi, "v_π of the random policy (Fig 3.2)", 1, c.out)});
  c.formula(
      "v*(s) = max_a Σ_s' p(s'|s,a) [ r + γ v*(s') ]                              (eq. 3.19)");
  print_optimal(c, mdp, fig.optimal, 1);
  c.line(fmt::format("  v*(A) = {:.4f} = 10 / (1 − 0.9⁵): +10, then four steps back to A",
                     fig.optimal.values[1]));
  c.line();
  c.notice(
      "the random policy loses value near the edges, where it bumps off the grid, while v* is "
      "positive everywhere. In A and B every action is optimal (the jump ignores the action), so "
      "π* shows all four arrows there; elsewhere ties show two arrows, as in Figure 3.5.");
}

// --- Section 3: policy iteration versus value iteration ----------------------------------------

void section_comparison(const Context& c, const FiniteMdp& mdp, double gamma, bool book) {
  const double theta = c.settings.theta;
  c.heading(book ? "Policy iteration versus value iteration — the course lecture's comparison"
                 : std::string("Policy iteration versus value iteration"),
            fmt::format("{}: {} states, {} state-action pairs · γ = {} · θ = {:g}", mdp.name(),
                        mdp.num_states(), mdp.num_pairs(), gamma_text(gamma), theta));
  c.formula("PI: evaluate π exactly (or to θ), then π ← greedy(v_π); stop when π is stable");
  c.formula("VI: v ← max_a [ r + γ P v ] once per sweep (eq. 4.10); stop when max |Δ| < θ");
  rl::lessons::SweepTrace trace;
  if (c.trace_state) {
    trace = [&](const rl::lessons::SweepStep& step) {
      trace_optimality(c, mdp, step.before, step.after, gamma, *c.trace_state, step.sweep);
    };
  }
  const rl::lessons::Comparison cmp = rl::lessons::compare_methods(
      mdp, {.gamma = gamma, .theta = theta, .budget = c.settings.budget}, trace,
      progress_bars(c, mdp));

  rl::text::Table table;
  table.title = c.t("Policy iteration versus value iteration");
  table.row_label_header = "method";
  table.columns = {"iterations", "sweeps", "backups", "time ms", "max |v − v*|", "optimal π"};
  table.precision = {0, 0, 0, 3, 1};
  bool any_budget_spent = false;
  for (const rl::lessons::MethodRun& run : cmp.runs) {
    if (!run.note.empty()) {
      table.add_row(c.t(run.method), {std::monostate{}, std::monostate{}, std::monostate{},
                                      std::monostate{}, std::monostate{}, run.note});
      continue;
    }
    any_budget_spent = any_budget_spent || run.budget_spent;
    const std::string verdict = run.converged      ? (run.optimal ? "yes" : "no")
                                : run.budget_spent ? "out of budget"
                                                   : "not converged";
    table.add_row(
        c.t(run.method),
        {static_cast<double>(run.iterations), static_cast<double>(run.sweeps),
         static_cast<double>(run.backups), run.ms, fmt::format("{:.1e}", run.error), verdict});
  }
  c.out.table(table);
  if (cmp.pi_error) c.line("  policy iteration: " + *cmp.pi_error);
  if (cmp.too_large) {
    c.line(
        fmt::format("  too large: the exact solve is skipped above {} states", kExactSolveLimit));
  }
  if (any_budget_spent) {
    c.line(fmt::format(
        "  out of budget: stopped at the budget of {} sweeps (--budget {:g} backups / {} pairs)",
        cmp.budget_sweeps, c.settings.budget, mdp.num_pairs()));
  }
  if (!cmp.v_star_known) {
    c.line("  no reference converged within the budget: max |v − v*| compares with value");
    c.line(fmt::format("  iteration after {} sweeps, not with v*", cmp.budget_sweeps));
  }

  // Residual curves: log10 max |Δ| per sweep.
  std::vector<rl::text::Series> series;
  for (const rl::lessons::MethodRun& run : cmp.runs) {
    if (run.residuals.empty() || run.method.find("V₀") != std::string::npos) continue;
    if (run.method.find("exact") != std::string::npos) continue;
    std::vector<double> y;
    for (double r : run.residuals) y.push_back(r > 0 ? std::log10(r) : std::log10(1e-17));
    series.push_back({.name = c.t(run.short_name), .y = std::move(y), .x = {}});
  }
  c.out.chart(series, {.title = c.t("log10 max |Δ| per sweep"),
                       .x_label = "sweep",
                       .y_label = "",
                       .width = 96,
                       .height = 12});
  c.notice(
      "policy iteration needs only a few improvements, but each evaluates a policy fully (a "
      "linear solve, or many sweeps); value iteration spends one sweep per iteration and stops at "
      "an ε-optimal v. All of them end with the same greedy policy. The residual of value "
      "iteration falls at least as fast as γ^k (the backup is a γ-contraction).");
}

// --- Section 4: the gambler's problem (Figure 4.3) ----------------------------------------------

void section_gambler(const Context& c) {
  const rl::lessons::GamblerSettings settings;
  const FiniteMdp mdp = rl::mdp::gamblers_problem({.p_heads = settings.p_heads, .goal = 100});
  c.heading("The gambler's problem — Sutton & Barto, Example 4.3 / Figure 4.3",
            "capital 1..99 · stake 1..min(s, 100 − s) · heads (p_h = 0.4) wins the stake · "
            "+1 at 100 · γ = 1");
  c.formula(
      "v_{k+1}(s) = max_stake [ p_h v_k(s + stake) + (1 − p_h) v_k(s − stake) ]      (eq. 4.10)");
  const rl::lessons::GamblerFigure fig = rl::lessons::gambler_figure(settings);
  rl::lessons::print_gambler_figure(c.out, mdp, fig);
  c.line();
  c.notice(
      "the optimal stakes are not unique: where several stakes give the same v* (to 1e-9) every "
      "one of them is optimal, and the chart and table show only the smallest. Figure 4.3 shows "
      "one of "
      "these policies; which one a program prints depends on how it breaks ties.");
}

// --- Section 5: Jack's car rental (Figure 4.2) ---------------------------------------------------

void section_jacks(const Context& c) {
  const bool quick = c.out.quick();
  c.heading("Jack's car rental — Sutton & Barto, Example 4.2 / Figure 4.2",
            quick ? "--quick: a smaller model, 8 cars a location and moves up to 3"
                  : "two locations of 20 cars · move ≤ 5 overnight at $2 · $10 a rental · γ = 0.9");
  c.line("requests Poisson(3) and (4) · returns Poisson(3) and (2), rentable the next day");
  c.line();
  const rl::lessons::JacksFigure fig = rl::lessons::jacks_figure(
      quick ? rl::mdp::JacksCarRentalOptions{.max_cars = 8, .max_move = 3, .parking_limit = 8}
            : rl::mdp::JacksCarRentalOptions{});
  const int cars = fig.options.max_cars;
  const std::size_t last = fig.moves.size() - 1;

  auto grid_table = [&](const std::string& title, auto&& cell) {
    rl::text::Table table;
    table.title = c.t(title);
    table.row_label_header = "#1 \\ #2";
    for (int n2 = 0; n2 <= cars; ++n2) table.columns.push_back(std::to_string(n2));
    for (int n1 = cars; n1 >= 0; --n1) {
      std::vector<rl::text::Cell> row;
      for (int n2 = 0; n2 <= cars; ++n2) row.push_back(cell(n1, n2));
      table.add_row(std::to_string(n1), std::move(row));
    }
    return table;
  };
  for (std::size_t k = 0; k <= last; ++k) {
    c.out.table(grid_table(
        fmt::format(
            "Policy {} (π{}): cars moved from #1 to #2 (rows: cars at #1, columns: at #2){}", k, k,
            k == last ? " — stable, optimal" : ""),
        [&](int n1, int n2) -> rl::text::Cell {
          const int move = fig.move(k, n1, n2);
          return move == 0 ? std::string(" .") : fmt::format("{:>2}", move);
        }));
    c.pause(fmt::format("π{}", k));
  }
  // v of the final policy, as a compact matrix (the table renderer's spacing would not fit 21
  // three-digit columns into 100); the full-precision numbers go to --csv.
  const rl::text::Table values =
      grid_table(fmt::format("Value of policy {} (v of π{}, Figure 4.2)", last, last),
                 [&](int n1, int n2) -> rl::text::Cell { return fig.value(n1, n2); });
  c.out.csv(values.title, rl::text::to_csv(values));
  c.line(c.t(values.title + " (rows: cars at #1, columns: at #2)"));
  std::string header = "      ";
  for (int n2 = 0; n2 <= cars; ++n2) header += fmt::format("{:>4}", n2);
  c.line(header);
  for (int n1 = cars; n1 >= 0; --n1) {
    std::string row = fmt::format("  {:>2}  ", n1);
    for (int n2 = 0; n2 <= cars; ++n2) row += fmt::format("{:>4.0f}", fig.value(n1, n2));
    c.line(row);
  }
  c.line();
  c.line(
      fmt::format("  policy iteration from \"move nothing\": {} improvements, {} exact "
                  "evaluations, {:.0f} ms",
                  fig.improvements, fig.evaluations, fig.solve_ms));
  c.line(fmt::format("  (building the model, {} outcomes: {:.0f} ms)", fig.outcomes, fig.build_ms));
  c.line();
  c.notice(fmt::format(
      "{} improvements and π{} is stable{}. Jack moves cars towards the second location, "
      "which rents more (Poisson 4) and gets fewer back (Poisson 2); the value ranges from {:.0f} "
      "to {:.0f}.",
      fig.improvements, fig.improvements, quick ? "" : ", as in the book (π₀ … π₄)",
      fig.values.minCoeff(), fig.values.maxCoeff()));
}

// --- Section 6: FrozenLake -----------------------------------------------------------------------

void section_frozen_lake(const Context& c) {
  const FiniteMdp mdp = frozen_lake_4x4();
  // Gymnasium defines no discount; with γ = 1 waiting is free and most of the map ties, so the
  // lesson's default is 0.99.
  const double gamma = std::isnan(c.settings.gamma) ? 0.99 : c.settings.gamma;
  c.heading("FrozenLake 4×4, slippery (Gymnasium FrozenLake-v1)",
            "SFFF FHFH FFFH HFFG · holes (H) and the goal (G) end the episode · +1 on reaching G");
  c.line(
      fmt::format("each move slips to either side with 1/3 · γ = {} (--gamma)", gamma_text(gamma)));
  c.line();
  const rl::lessons::FrozenLakeFigure fig =
      rl::lessons::frozen_lake_figure(gamma, solve_settings(c));
  print_optimal(c, mdp, fig.optimal, 3);
  c.line(fmt::format("  v*(start) = {:.4f}{}", fig.optimal.values[fig.start],
                     gamma == 1.0 ? ": the best chance of ever reaching the goal"
                                  : ": the discounted chance of reaching the goal"));
  c.line();
  c.notice(fmt::format(
      "on slippery ice the best move often points away from the goal or into a wall: from the "
      "start π* goes {}, so that no slip can lead into a hole. Compare --gamma 1 (waiting is "
      "free: many states tie and v* is the plain probability of success) with --gamma 0.9.",
      action_list(mdp, fig.optimal.optimal_actions[fig.start])));
}

// --- A problem of the user's choice
// ---------------------------------------------------------------

void custom_problem(const Context& c, const FiniteMdp& mdp) {
  const double gamma = std::isnan(c.settings.gamma) ? mdp.gamma() : c.settings.gamma;
  c.heading(fmt::format("Dynamic programming on {}", mdp.name()),
            fmt::format("{} states · {} actions · {} state-action pairs · {} outcomes · γ = {}",
                        mdp.num_states(), mdp.num_actions(), mdp.num_pairs(), mdp.num_outcomes(),
                        gamma_text(gamma)));
  if (mdp.num_states() <= 5000) {
    section_evaluation(c, mdp, gamma, false);
    c.pause("policy evaluation");
  }
  section_comparison(c, mdp, gamma, false);
  c.pause("comparison");
  // Without cycles the lecture's backward induction solves each state once, successors first.
  try {
    const rl::tabular::AcyclicSolution acyclic = rl::tabular::solve_acyclic(mdp, gamma);
    c.heading("Backward induction — the course lecture's road map procedure",
              "no cycles: start at the terminal states, then solve each state whose successors "
              "are solved");
    c.formula("V(s) = max_a Σ_s' p(s'|s,a) [ r + γ V(s') ]   once per state, successors first");
    // The first states in the order they were solved, one per line (at most 12).
    c.line("  solved in this order:");
    const std::size_t shown = std::min<std::size_t>(acyclic.order.size(), 12);
    for (std::size_t i = 0; i < shown; ++i) {
      const State s = acyclic.order[i];
      c.line(fmt::format("    {:>3}. V({}) = {:.4g}", i + 1, mdp.state_name(s), acyclic.values[s]));
    }
    if (shown < acyclic.order.size()) {
      c.line(fmt::format("    … and {} more states", acyclic.order.size() - shown));
    }
    c.line();
  } catch (const rl::InvalidModel&) {
    // A model with cycles: value iteration it is.
  }
  c.heading(fmt::format("v* and π* of {}", mdp.name()), "");
  print_optimal(c, mdp, solve(c, mdp, gamma), 2);
}

int run_lesson_dp(int argc, char** argv) {
  rl::cli::LessonApp app(
      "lesson-dp",
      "Dynamic programming (Sutton & Barto ch. 4): policy evaluation, policy and value iteration, "
      "the gambler's problem, Jack's car rental, FrozenLake");
  Settings settings;
  app.add_choice("--problem", settings.problem,
                 "Run the lesson on this catalogue problem instead of the book's walk-through",
                 rl::mdp::problem_names());
  app.add_text("--map", settings.map_file, "Run it on a gridworld map file instead (see README)");
  app.add_real("--gamma", settings.gamma,
               "Discount for FrozenLake (default 0.99) and for --problem/--map (default: the "
               "problem's own)",
               0.0, 1.0);
  app.add_real("--theta", settings.theta,
               "Stop sweeping when max |Δ| < θ (evaluation and the comparison); the v* pictures "
               "use 1e-10",
               1e-15, 1.0);
  app.add_real("--budget", settings.budget,
               "State-action backups each method may spend (sweeps = budget / pairs); a method "
               "that reaches it stops and the comparison says so",
               1e3, 1e12);
  app.add_choice("--method", settings.method, "How v* and π* are computed for the pictures",
                 rl::lessons::solve_methods());
  app.add_text("--state", settings.state,
               "With --trace: the state whose backups are printed (index or name; default (1,1) "
               "of Example 4.1, or the start state of --problem/--map)");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (!settings.problem.empty() && !settings.map_file.empty()) {
    throw rl::InvalidOption("--problem and --map name two problems; give one of them");
  }

  // Load and check everything the flags name before printing anything.
  std::optional<FiniteMdp> custom;
  if (!settings.problem.empty()) custom = rl::mdp::build_problem(settings.problem);
  if (!settings.map_file.empty()) {
    custom = rl::mdp::build_gridworld(rl::mdp::load_gridworld_map(settings.map_file));
  }
  Context c{.out = out, .settings = settings, .trace_state = std::nullopt};
  const FiniteMdp example_4_1 = rl::mdp::small_gridworld_4_1();
  const FiniteMdp& traced = custom ? *custom : example_4_1;  // no copy of a large model
  if (!settings.state.empty()) {
    const State s = parse_state(traced, settings.state);  // checked even without --trace
    if (out.trace()) c.trace_state = s;
  } else if (out.trace()) {
    c.trace_state = custom ? most_likely_start(*custom) : parse_state(traced, "(1,1)");
  }

  if (custom) {
    custom_problem(c, *custom);
    return 0;
  }
  section_evaluation(c, traced, 1.0, true);
  c.pause("Figure 4.1");
  c.trace_state.reset();  // --state names a state of Example 4.1
  section_gridworld_35(c);
  c.pause("Figures 3.2 and 3.5");
  section_comparison(c, rl::mdp::sutton_barto_gridworld_3_5(), 0.9, true);
  c.pause("comparison");
  section_gambler(c);
  c.pause("Figure 4.3");
  section_jacks(c);
  c.pause("Figure 4.2");
  section_frozen_lake(c);
  return 0;
}

// The tour's picture: Fig 4.1's last row, v_π of the random policy (an exact linear solve) and
// the greedy policy with respect to it.
void preview_dp(rl::cli::Output& out) {
  const FiniteMdp mdp = rl::mdp::small_gridworld_4_1();
  const Values v = rl::tabular::evaluate_policy_exact(mdp, TabularPolicy::uniform(mdp), 1.0);
  const rl::tabular::GreedyPolicy greedy = rl::tabular::improve_policy(mdp, v, 1.0);
  out.line(rl::text::side_by_side(
      {value_grid(mdp, v, "v_π of the random policy (Fig 4.1)", 0, out),
       arrow_grid(mdp, greedy.actions, "greedy w.r.t. v_π: already optimal", out)},
      4));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-dp",
     .summary = "dynamic programming: policy evaluation, policy and value iteration",
     .figure = "S&B Fig 3.2, 3.5, 4.1, 4.2, 4.3",
     .run = run_lesson_dp,
     .order = 20,
     .preview = preview_dp}};

}  // namespace

namespace rl::lessons {

namespace {

namespace tab = rl::tabular;

// Both observers, first then second (either may be empty).
tab::SweepObserver chain(tab::SweepObserver first, tab::SweepObserver second) {
  if (!first) return second;
  if (!second) return first;
  return [first = std::move(first), second = std::move(second)](const tab::SweepInfo& info) {
    first(info);
    second(info);
  };
}

tab::SweepObserver progress_of(const SweepProgress& progress, const std::string& label,
                               int max_sweeps) {
  return progress ? progress(label, max_sweeps) : tab::SweepObserver{};
}

// The values, greedy actions, residuals and convergence of any DP result.
template <typename Result>
void take(MethodRun& run, Result& r) {
  run.values = std::move(r.values);
  run.actions = std::move(r.optimal_actions);
  run.residuals = std::move(r.residuals);
  run.converged = r.converged;
}

// Every action of `actions` is one of `optimal`'s.
bool takes_only(const tab::ActionSets& actions, const tab::ActionSets& optimal) {
  for (State s = 0; s < actions.num_states(); ++s) {
    for (Action a : actions[s]) {
      if (!optimal.contains(s, a)) return false;
    }
  }
  return true;
}

// The move of π in s: the action with the largest probability (ties: the smallest move).
int move_of(const FiniteMdp& mdp, const TabularPolicy& pi, State s, int max_move) {
  Action best = mdp.legal_actions(s).front();
  for (Action a : mdp.legal_actions(s)) {
    if (pi.prob(s, a) > pi.prob(s, best) + 1e-12 ||
        (std::abs(pi.prob(s, a) - pi.prob(s, best)) <= 1e-12 &&
         std::abs(a - max_move) < std::abs(best - max_move))) {
      best = a;
    }
  }
  return best - max_move;
}

}  // namespace

// --- Printing ---------------------------------------------------------------------------------

// Figure 4.1's two columns: v_k on the left, the greedy policy w.r.t. v_k on its right.
void print_evaluation_snapshots(cli::Output& out, const mdp::FiniteMdp& mdp,
                                const std::vector<EvaluationSnapshot>& snapshots) {
  for (const EvaluationSnapshot& snap : snapshots) {
    const int precision = snap.k.size() == 1 && snap.k != "∞" ? 2 : 1;
    rl::cli::print_blocks(out,
                          {value_grid(mdp, snap.values, "v_k for " + snap.title, precision, out),
                           arrow_grid(mdp, snap.greedy, "greedy policy w.r.t. v_" + snap.k, out)},
                          {.gap = 4});
    out.line(rl::text::styled_text("", out.style()));
  }
}

// Figure 4.3: the value estimates of the sweeps, the final policy (its smallest optimal stakes) as
// a chart and a table, v* at $25, $50 and $75, and the capitals with several optimal stakes.
void print_gambler_figure(cli::Output& out, const mdp::FiniteMdp& mdp, const GamblerFigure& fig) {
  auto line = [&out](const std::string& text) {
    out.line(rl::text::styled_text(text, out.style()));
  };
  std::vector<double> capital;
  for (int s = 1; s < 100; ++s) capital.push_back(s);
  std::vector<rl::text::Series> series;
  for (std::size_t i = 0; i < fig.sweeps.size(); ++i) {
    const int k = fig.sweeps[i].sweep;
    series.push_back({.name = i + 1 == fig.sweeps.size() ? fmt::format("final (sweep {})", k)
                                                         : fmt::format("sweep {}", k),
                      .y = fig.sweeps[i].values,
                      .x = capital});
  }
  out.chart(series, {.title = "Value estimates v_k(s) after sweeps 1, 2, 3, 32 and the last",
                     .x_label = "capital",
                     .y_label = "",
                     .width = 96,
                     .height = 14});

  std::vector<double> smallest;
  std::string examples;
  int shown = 0;
  for (rl::State s = 1; s < 100; ++s) {
    if (fig.stakes[s].size() > 1 && ++shown <= 3) {
      examples += fmt::format("{}${}: {{{}}}", examples.empty() ? "" : ", ", s,
                              action_list(mdp, fig.stakes[s]));
    }
    smallest.push_back(fig.smallest_stake[static_cast<std::size_t>(s)]);
  }
  // The lower panel of Figure 4.3: the stake against the capital, as a chart (the shape) and as
  // a 10 × 10 table (the numbers; row r, column c is capital 10r + c).
  out.chart({{.name = "smallest optimal stake", .y = smallest, .x = capital}},
            {.title = "Final policy: the smallest optimal stake for each capital",
             .x_label = "capital",
             .y_label = "stake",
             .width = 96,
             .height = 12,
             .y_min = 0.0,
             .y_max = 50.0});
  rl::text::Table table;
  table.title = "The same policy as numbers: capital = row + column";
  table.row_label_header = "capital";
  for (int column = 0; column < 10; ++column) table.columns.push_back(fmt::format("+{}", column));
  table.default_precision = 0;
  for (int row = 0; row < 100; row += 10) {
    std::vector<rl::text::Cell> cells;
    for (int column = 0; column < 10; ++column) {
      const int s = row + column;
      if (s >= 1 && s <= 99) {
        cells.emplace_back(smallest[static_cast<std::size_t>(s - 1)]);
      } else {
        cells.emplace_back(std::monostate{});
      }
    }
    table.add_row(std::to_string(row), std::move(cells));
  }
  out.table(table);
  line(fmt::format("  v*(50) = {:.6f} = p_h     v*(25) = {:.6f} = p_h²     v*(75) = {:.6f}",
                   fig.values[50], fig.values[25], fig.values[75]));
  line(fmt::format("  {} of 99 capitals have more than one optimal stake, e.g. {}", fig.several,
                   examples));
}

// --- Section 1 ---------------------------------------------------------------------------------

EvaluationFigure policy_evaluation_figure(const FiniteMdp& mdp, const EvaluationSettings& settings,
                                          const SweepTrace& trace) {
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  const double gamma = settings.gamma;
  auto snapshot = [&](std::string k, std::string title, const Values& v) {
    return EvaluationSnapshot{std::move(k), std::move(title), v,
                              tab::improve_policy(mdp, v, gamma, 1e-9).actions};
  };
  EvaluationFigure fig;
  // Sweep, keeping v_k for the pictures at k = 0, 1, 2, 3, 10 and at convergence.
  tab::IterativePolicyEvaluation evaluation(mdp, pi, {.gamma = gamma, .theta = settings.theta});
  fig.snapshots.push_back(snapshot("0", "k = 0", evaluation.values()));
  while (evaluation.sweeps() < settings.max_sweeps) {
    const Values before = evaluation.values();
    const double delta = evaluation.sweep();
    const int k = evaluation.sweeps();
    if (trace) trace({.sweep = k, .delta = delta, .before = before, .after = evaluation.values()});
    if (k == 1 || k == 2 || k == 3 || k == 10) {
      fig.snapshots.push_back(
          snapshot(std::to_string(k), fmt::format("k = {}", k), evaluation.values()));
    }
    if (!std::isfinite(delta)) break;
    if (delta < settings.theta) {
      fig.converged = true;
      break;
    }
  }
  fig.sweeps = evaluation.sweeps();
  fig.snapshots.push_back(snapshot(fig.converged ? "∞" : std::to_string(fig.sweeps),
                                   fig.converged
                                       ? fmt::format("k = ∞ ({} sweeps)", fig.sweeps)
                                       : fmt::format("k = {} (not converged)", fig.sweeps),
                                   evaluation.values()));

  try {
    const Values exact = tab::evaluate_policy_exact(mdp, pi, gamma);
    fig.exact_error = (evaluation.values() - exact).lpNorm<Eigen::Infinity>();
  } catch (const rl::InvalidModel& e) {
    fig.exact_failure = e.what();
  }
  const tab::EvaluationResult in_place = tab::evaluate_policy(mdp, pi,
                                                              {.gamma = gamma,
                                                               .theta = settings.theta,
                                                               .max_sweeps = settings.max_sweeps,
                                                               .mode = tab::SweepMode::InPlace});
  fig.in_place_sweeps = in_place.sweeps;
  fig.in_place_converged = in_place.converged;
  if (settings.find_first_optimal) {
    // When does the greedy policy become optimal (every action it takes optimal)?
    const tab::ActionSets optimal =
        tab::value_iteration(mdp, {.gamma = gamma, .theta = kTightTheta}).optimal_actions;
    for (const EvaluationSnapshot& snap : fig.snapshots) {
      if (takes_only(snap.greedy, optimal)) {
        fig.first_optimal_k = snap.k;
        break;
      }
    }
  }
  return fig;
}

// --- v* and π* by the method of --method ----------------------------------------------------

const std::vector<std::string>& solve_methods() {
  static const std::vector<std::string> methods = {
      "value-iteration",           "value-iteration-in-place",
      "policy-iteration",          "policy-iteration-iterative",
      "modified-policy-iteration", "q-value-iteration"};
  return methods;
}

Solution solve_optimal(const FiniteMdp& mdp, double gamma, const SolveSettings& settings,
                       const SweepProgress& progress) {
  const std::string& method = settings.method;
  const double theta = settings.theta;
  const int budget = budget_sweeps(settings.budget, mdp);
  bool budget_spent = false;
  Solution sol;
  if (method == "value-iteration" || method == "value-iteration-in-place") {
    const bool in_place = method == "value-iteration-in-place";
    tab::ValueIterationResult r = tab::value_iteration(
        mdp,
        {.gamma = gamma,
         .theta = theta,
         .max_sweeps = budget,
         .mode = in_place ? tab::SweepMode::InPlace : tab::SweepMode::Synchronous},
        progress_of(progress, "v*", budget));
    budget_spent = r.sweeps >= budget;
    sol = {
        std::move(r.values), std::move(r.optimal_actions),
        fmt::format("value iteration{}: {} sweeps{} max |Δ| < {:g}", in_place ? " (in place)" : "",
                    r.sweeps, r.converged ? " to" : ", not yet", theta),
        r.converged};
  } else if (method == "policy-iteration" || method == "policy-iteration-iterative") {
    const bool iterative = method == "policy-iteration-iterative";
    tab::PolicyIterationResult r = tab::policy_iteration(
        mdp,
        {.gamma = gamma,
         .evaluation = iterative ? tab::EvaluationMethod::Iterative : tab::EvaluationMethod::Exact,
         .theta = std::min(theta, 1e-10),
         .max_sweeps = budget,
         .max_total_sweeps = budget});
    int sweeps = 0;
    for (int s : r.sweeps_per_iteration) sweeps += s;
    budget_spent = iterative && sweeps >= budget;
    sol = {std::move(r.values), std::move(r.optimal_actions),
           iterative ? fmt::format("policy iteration: {} improvements, {} evaluation sweeps",
                                   r.improvements, sweeps)
                     : fmt::format("policy iteration: {} improvements, {} exact solves",
                                   r.improvements, r.iterations),
           r.converged};
  } else if (method == "modified-policy-iteration") {
    const int rounds = std::max(1, budget / 5);
    tab::ModifiedPolicyIterationResult r = tab::modified_policy_iteration(
        mdp, {.gamma = gamma, .sweeps = 5, .theta = theta, .max_iterations = rounds});
    budget_spent = r.iterations >= rounds;
    sol = {std::move(r.values), std::move(r.optimal_actions),
           fmt::format("modified policy iteration (k = 5): {} rounds, {} sweeps", r.iterations,
                       r.sweeps),
           r.converged};
  } else if (method == "q-value-iteration") {
    tab::QValueIterationResult r =
        tab::q_value_iteration(mdp, {.gamma = gamma, .theta = theta, .max_sweeps = budget});
    budget_spent = r.sweeps >= budget;
    sol = {std::move(r.values), std::move(r.optimal_actions),
           fmt::format("Q-value iteration: {} sweeps{} max |ΔQ| < {:g}", r.sweeps,
                       r.converged ? " to" : ", not yet", theta),
           r.converged};
  } else {
    throw rl::InvalidOption(fmt::format("--method: unknown method '{}'", method));
  }
  if (!sol.converged) {
    sol.how += budget_spent ? fmt::format(" (stopped at the budget of {} sweeps, --budget)", budget)
                            : std::string(" (did NOT converge)");
  }
  return sol;
}

// --- Section 2 ---------------------------------------------------------------------------------

GridworldFigure gridworld_figure(const SolveSettings& settings) {
  const FiniteMdp mdp = rl::mdp::sutton_barto_gridworld_3_5();
  const double gamma = 0.9;
  return {.v_pi = tab::evaluate_policy_exact(mdp, TabularPolicy::uniform(mdp), gamma),
          .optimal = solve_optimal(mdp, gamma, settings)};
}

// --- Section 3 ---------------------------------------------------------------------------------

Comparison compare_methods(const FiniteMdp& mdp, const ComparisonSettings& settings,
                           const SweepTrace& trace, const SweepProgress& progress) {
  const double gamma = settings.gamma;
  const double theta = settings.theta;
  const long long pairs = mdp.num_pairs();
  Comparison cmp;
  const int budget = cmp.budget_sweeps = budget_sweeps(settings.budget, mdp);  // per method
  std::vector<MethodRun>& runs = cmp.runs;

  auto value_run = [&](const std::string& name, const std::string& short_name, tab::SweepMode mode,
                       tab::InitialValues initial) {
    MethodRun run{.method = name, .short_name = short_name};
    Values previous = Values::Zero(mdp.num_states());
    tab::SweepObserver traced;
    if (trace && mode == tab::SweepMode::Synchronous && initial == tab::InitialValues::Zero) {
      traced = [&](const tab::SweepInfo& info) {
        trace({.sweep = info.sweep, .delta = info.delta, .before = previous, .after = info.values});
        previous = info.values;
      };
    }
    const auto start = Clock::now();
    tab::ValueIterationResult r = tab::value_iteration(
        mdp,
        {.gamma = gamma, .theta = theta, .max_sweeps = budget, .mode = mode, .initial = initial},
        chain(progress_of(progress, short_name, budget), traced));
    run.ms = ms_since(start);
    run.iterations = run.sweeps = r.sweeps;
    run.backups = r.backups_per_sweep * r.sweeps;
    take(run, r);
    run.budget_spent = !r.converged && r.sweeps >= budget;
    runs.push_back(std::move(run));
  };
  value_run("value iteration, synchronous", "VI", tab::SweepMode::Synchronous,
            tab::InitialValues::Zero);
  value_run("value iteration, in place", "VI in place", tab::SweepMode::InPlace,
            tab::InitialValues::Zero);
  value_run("value iteration, V₀ = max_a r", "VI from max r", tab::SweepMode::Synchronous,
            tab::InitialValues::MaxReward);
  {
    MethodRun run{.method = "Q-value iteration", .short_name = "Q-VI"};
    const auto start = Clock::now();
    tab::QValueIterationResult r =
        tab::q_value_iteration(mdp, {.gamma = gamma, .theta = theta, .max_sweeps = budget},
                               progress_of(progress, run.short_name, budget));
    run.ms = ms_since(start);
    run.iterations = run.sweeps = r.sweeps;
    run.backups = pairs * r.sweeps;
    take(run, r);
    run.budget_spent = !r.converged && r.sweeps >= budget;
    runs.push_back(std::move(run));
  }
  cmp.too_large = mdp.num_states() > kExactSolveLimit;
  for (const tab::EvaluationMethod evaluation :
       {tab::EvaluationMethod::Exact, tab::EvaluationMethod::Iterative,
        tab::EvaluationMethod::Modified}) {
    const bool exact = evaluation == tab::EvaluationMethod::Exact;
    const bool modified = evaluation == tab::EvaluationMethod::Modified;
    MethodRun run{.method = exact      ? "policy iteration, exact solve"
                            : modified ? "policy iteration, modified"
                                       : "policy iteration, in place",
                  .short_name = exact      ? "PI exact"
                                : modified ? "PI modified"
                                           : "PI (evaluation sweeps)"};
    if (exact && cmp.too_large) {
      run.note = "too large";  // the lesson says why under the table
      runs.push_back(std::move(run));
      continue;
    }
    try {
      const auto start = Clock::now();
      tab::PolicyIterationResult r = tab::policy_iteration(
          mdp,
          {.gamma = gamma,
           .evaluation = evaluation,
           .theta = std::min(theta, 1e-8),
           .max_sweeps = budget,
           .max_total_sweeps = budget},
          {}, exact ? tab::SweepObserver{} : progress_of(progress, run.short_name, budget));
      run.ms = ms_since(start);
      run.iterations = r.iterations;
      run.improvements = r.improvements;
      for (int s : r.sweeps_per_iteration) run.sweeps += s;
      run.backups = exact ? 0 : pairs * run.sweeps;  // the LU solve does no backups
      take(run, r);
      run.budget_spent = !exact && !r.converged && run.sweeps >= budget;
      runs.push_back(std::move(run));
    } catch (const rl::InvalidModel& e) {
      cmp.pi_error = e.what();
    }
  }
  {
    MethodRun run{.method = "modified PI, k = 5 sweeps", .short_name = "modified PI, k = 5"};
    const auto start = Clock::now();
    const int rounds = std::max(1, budget / 5);  // 5 sweeps a round
    tab::ModifiedPolicyIterationResult r = tab::modified_policy_iteration(
        mdp, {.gamma = gamma, .sweeps = 5, .theta = theta, .max_iterations = rounds},
        progress_of(progress, run.short_name, budget));
    run.ms = ms_since(start);
    run.iterations = r.iterations;
    run.sweeps = r.sweeps;
    run.backups = pairs * r.sweeps;
    take(run, r);
    run.budget_spent = !r.converged && r.iterations >= rounds;
    runs.push_back(std::move(run));
  }

  // v* to compare with: the exact policy-iteration result when there is one, else that of
  // modified policy iteration (v of a stable policy to θ), else a tight VI within the budget.
  auto converged_run = [&](const std::string& method) {
    return std::find_if(runs.begin(), runs.end(), [&](const MethodRun& run) {
      return run.method == method && run.converged;
    });
  };
  if (const auto exact_pi = converged_run("policy iteration, exact solve");
      exact_pi != runs.end()) {
    cmp.v_star = exact_pi->values;
  } else if (const auto modified_pi = converged_run("policy iteration, modified");
             modified_pi != runs.end()) {
    cmp.v_star = modified_pi->values;
  } else {
    tab::ValueIterationResult r =
        tab::value_iteration(mdp, {.gamma = gamma, .theta = kTightTheta, .max_sweeps = budget},
                             progress_of(progress, "v* for the table", budget));
    cmp.v_star = std::move(r.values);
    cmp.v_star_known = r.converged;
  }
  const tab::ActionSets best = tab::improve_policy(mdp, cmp.v_star, gamma, 1e-6).actions;
  for (MethodRun& run : runs) {
    if (!run.note.empty()) continue;
    run.error = (run.values - cmp.v_star).lpNorm<Eigen::Infinity>();
    run.optimal = run.converged && takes_only(run.actions, best);
  }
  return cmp;
}

// --- Section 4 ---------------------------------------------------------------------------------

GamblerFigure gambler_figure(const GamblerSettings& settings) {
  const FiniteMdp mdp = rl::mdp::gamblers_problem({.p_heads = settings.p_heads, .goal = 100});
  GamblerFigure fig;
  tab::ValueIteration vi(mdp, {.gamma = 1.0, .theta = settings.theta});
  auto snapshot = [&] {
    std::vector<double> y;
    for (int s = 1; s < 100; ++s) y.push_back(vi.values()[s]);
    fig.sweeps.push_back({.sweep = vi.sweeps(), .values = std::move(y)});
  };
  const std::vector<int>& shown = settings.shown_sweeps;
  double delta = 1.0;
  while (delta >= settings.theta && vi.sweeps() < 100'000) {
    delta = vi.sweep();
    if (std::find(shown.begin(), shown.end(), vi.sweeps()) != shown.end()) snapshot();
  }
  snapshot();
  fig.values = vi.values();
  fig.stakes = tab::improve_policy(mdp, vi.values(), 1.0, 1e-9).actions;
  fig.smallest_stake.assign(101, 0);
  for (State s = 1; s < 100; ++s) {
    if (fig.stakes[s].size() > 1) ++fig.several;
    fig.smallest_stake[static_cast<std::size_t>(s)] = fig.stakes[s].front();
  }
  return fig;
}

// --- Section 5 ---------------------------------------------------------------------------------

int JacksFigure::move(std::size_t k, int cars_1, int cars_2) const {
  return moves[k][static_cast<std::size_t>(rl::mdp::jacks_state(cars_1, cars_2, options.max_cars))];
}

double JacksFigure::value(int cars_1, int cars_2) const {
  return values[rl::mdp::jacks_state(cars_1, cars_2, options.max_cars)];
}

JacksFigure jacks_figure(const rl::mdp::JacksCarRentalOptions& options) {
  JacksFigure fig;
  fig.options = options;
  const auto build_start = Clock::now();
  const FiniteMdp mdp = rl::mdp::jacks_car_rental(options);
  fig.build_ms = ms_since(build_start);
  fig.outcomes = mdp.num_outcomes();
  const std::vector<Action> nothing(static_cast<std::size_t>(mdp.num_states()),
                                    rl::mdp::jacks_action(0, options.max_move));
  const auto start = Clock::now();
  tab::PolicyIterationResult r =
      tab::policy_iteration(mdp, {.gamma = 0.9}, TabularPolicy::deterministic(mdp, nothing),
                            [&](const tab::PolicyIterationStep& step) {
                              std::vector<int> moves;
                              for (State s = 0; s < mdp.num_states(); ++s) {
                                moves.push_back(move_of(mdp, step.policy, s, options.max_move));
                              }
                              fig.moves.push_back(std::move(moves));
                            });
  fig.solve_ms = ms_since(start);
  fig.values = std::move(r.values);
  fig.improvements = r.improvements;
  fig.evaluations = r.iterations;
  return fig;
}

// --- Section 6 ---------------------------------------------------------------------------------

FrozenLakeFigure frozen_lake_figure(double gamma, const SolveSettings& settings) {
  const FiniteMdp mdp = frozen_lake_4x4();
  return {.gamma = gamma,
          .start = most_likely_start(mdp),
          .optimal = solve_optimal(mdp, gamma, settings)};
}

}  // namespace rl::lessons
