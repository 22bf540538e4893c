// What lesson-dp computes before it prints, for its tests.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/jacks_car_rental.hpp"
#include "tabular/dp_types.hpp"

namespace rl::cli {
class Output;
}  // namespace rl::cli

namespace rl::lessons {

// One sweep of an iterative method as a trace sees it: v_{k−1} before, v_k after.
struct SweepStep {
  int sweep = 0;  // k
  double delta = 0.0;
  const mdp::Values& before;
  const mdp::Values& after;
};
using SweepTrace = std::function<void(const SweepStep&)>;

// Progress of a long run: given its label and the most sweeps it may take, an observer to call
// after each sweep (or none). The lesson draws a progress bar with it on large models.
using SweepProgress =
    std::function<tabular::SweepObserver(const std::string& label, int max_sweeps)>;

// --- Section 1: iterative policy evaluation (S&B Example 4.1, Figure 4.1) ---

struct EvaluationSnapshot {
  std::string k;               // "0", "1", "2", "3", "10", "∞" (the last sweep if not converged)
  std::string title;           // "k = 2", "k = ∞ (173 sweeps)"
  mdp::Values values;          // v_k
  tabular::ActionSets greedy;  // the greedy actions w.r.t. v_k (ties within 1e-9)
};

struct EvaluationSettings {
  double gamma = 1.0;
  double theta = 1e-4;  // stop when max |Δ| < θ
  int max_sweeps = 100'000;
  bool find_first_optimal = true;  // compare each greedy policy with π* (by value iteration)
};

struct EvaluationFigure {
  std::vector<EvaluationSnapshot> snapshots;  // k = 0, 1, 2, 3, 10 (those reached) and the last
  int sweeps = 0;                             // synchronous sweeps until max |Δ| < θ
  bool converged = false;
  int in_place_sweeps = 0;  // the same evaluation with in-place sweeps (S&B §4.1)
  bool in_place_converged = false;
  std::optional<double> exact_error;  // max |v_last − v_π| against the linear solve (eq. 4.4)
  std::string exact_failure;          // why there is no linear solve
  // The k of the first snapshot whose greedy policy takes optimal actions only.
  std::optional<std::string> first_optimal_k;
};

// Iterative policy evaluation (eq. 4.5) of the equiprobable random policy on `mdp`; `trace` sees
// every synchronous sweep.
EvaluationFigure policy_evaluation_figure(const mdp::FiniteMdp& mdp,
                                          const EvaluationSettings& settings,
                                          const SweepTrace& trace = {});

// The lesson's pictures of v and of a set of actions per state on the grid, as blocks of text to
// print side by side (rl::cli::print_blocks). v: a heat grid, with fewer decimals when it is too
// wide for 100 columns (then a table, then a summary); the actions: arrows, several for ties.
// With --csv each is also written as <title>.csv.
std::string value_grid(const mdp::FiniteMdp& mdp, const mdp::Values& v, const std::string& title,
                       int precision, cli::Output& out);
std::string arrow_grid(const mdp::FiniteMdp& mdp, const tabular::ActionSets& actions,
                       const std::string& title, cli::Output& out);

// Figure 4.1's two columns, one row per snapshot: v_k and the greedy policy w.r.t. v_k.
void print_evaluation_snapshots(cli::Output& out, const mdp::FiniteMdp& mdp,
                                const std::vector<EvaluationSnapshot>& snapshots);

// --- v* and π* by a method chosen by name -----------------------------------------------------

// The names --method takes: value-iteration, value-iteration-in-place, policy-iteration, ...
const std::vector<std::string>& solve_methods();

struct SolveSettings {
  std::string method = "value-iteration";  // one of solve_methods()
  double theta = 1e-10;                    // the book's "small positive number"
  double budget = 2e8;                     // state-action backups the method may spend
};

struct Solution {
  mdp::Values values;
  tabular::ActionSets optimal_actions;
  std::string how;  // "value iteration: 87 sweeps to max |Δ| < 1e-10"
  bool converged = false;
};

// Throws InvalidOption for an unknown method.
Solution solve_optimal(const mdp::FiniteMdp& mdp, double gamma, const SolveSettings& settings,
                       const SweepProgress& progress = {});

// --- Section 2: the gridworld of S&B Example 3.5 (Figures 3.2 and 3.5) ---

struct GridworldFigure {
  mdp::Values v_pi;  // the random policy's values by the linear solve of eq. 4.4 (Figure 3.2)
  Solution optimal;  // v* and π* (Figure 3.5)
};

GridworldFigure gridworld_figure(const SolveSettings& settings);

// --- Section 3: policy iteration versus value iteration ---

struct MethodRun {
  std::string method;
  std::string short_name;  // for the chart legend
  int iterations = 0;      // sweeps (value iteration) or policies evaluated (policy iteration)
  int improvements = 0;    // policy iteration: times the policy changed
  int sweeps = 0;
  long long backups = 0;
  double ms = 0.0;
  mdp::Values values{};
  tabular::ActionSets actions{};
  std::vector<double> residuals{};
  bool converged = false;
  bool budget_spent = false;  // stopped because it reached the budget
  std::string note{};         // a skipped method: why ("too large")
  double error = 0.0;         // max |v − v*|
  bool optimal = false;       // converged, and every greedy action is optimal
};

struct ComparisonSettings {
  double gamma = 0.9;
  double theta = 1e-4;
  double budget = 2e8;  // state-action backups each method may spend
};

struct Comparison {
  std::vector<MethodRun> runs;
  mdp::Values v_star;  // exact policy iteration's, else modified PI's, else a tight VI's
  bool v_star_known = true;
  std::optional<std::string> pi_error;  // policy iteration could not run (an improper policy)
  int budget_sweeps = 0;                // the budget in sweeps of this model
  bool too_large = false;               // the exact solve was skipped
};

// Value iteration (synchronous, in place, from V₀ = max_a r), Q-value iteration, policy
// iteration (exact, iterative and modified evaluation) and modified PI with k = 5, each to θ;
// `trace` sees the sweeps of synchronous value iteration from zero.
Comparison compare_methods(const mdp::FiniteMdp& mdp, const ComparisonSettings& settings,
                           const SweepTrace& trace = {}, const SweepProgress& progress = {});

// --- Section 4: the gambler's problem (S&B Example 4.3, Figure 4.3) ---

struct GamblerSettings {
  double p_heads = 0.4;
  double theta = 1e-10;
  std::vector<int> shown_sweeps = {1, 2, 3, 32};  // the upper panel's sweeps
};

struct GamblerSweep {
  int sweep = 0;
  std::vector<double> values;  // v_k(s) for capital s = 1 … 99
};

struct GamblerFigure {
  std::vector<GamblerSweep> sweeps;  // the shown sweeps reached, then the last
  mdp::Values values;                // v* by state = capital 0 … 100
  tabular::ActionSets stakes;        // every optimal stake (ties within 1e-9), by capital
  std::vector<int> smallest_stake;   // by capital 0 … 100 (0 at 0 and 100)
  int several = 0;                   // capitals with more than one optimal stake
};

GamblerFigure gambler_figure(const GamblerSettings& settings = {});

// Figure 4.3 as the lesson prints it: the value estimates of fig.sweeps, the final policy (the
// smallest optimal stake of each capital) as a chart and a table, v* at $50, $25 and $75, and the
// capitals with several optimal stakes. `mdp` is the gambler's problem with goal 100.
void print_gambler_figure(cli::Output& out, const mdp::FiniteMdp& mdp, const GamblerFigure& fig);

// --- Section 5: Jack's car rental (S&B Example 4.2, Figure 4.2) ---

struct JacksFigure {
  mdp::JacksCarRentalOptions options;
  // moves[k][s]: the cars π_k moves from #1 to #2 in state s (negative: from #2 to #1).
  std::vector<std::vector<int>> moves;
  mdp::Values values;  // v of the final policy
  int improvements = 0;
  int evaluations = 0;
  int outcomes = 0;  // of the model
  double build_ms = 0.0;
  double solve_ms = 0.0;

  int move(std::size_t k, int cars_1, int cars_2) const;
  double value(int cars_1, int cars_2) const;
};

// Policy iteration from "move nothing", each policy evaluated exactly.
JacksFigure jacks_figure(const mdp::JacksCarRentalOptions& options = {});

// --- Section 6: FrozenLake 4×4, slippery ---

struct FrozenLakeFigure {
  double gamma = 0.99;
  State start = 0;
  Solution optimal;
};

FrozenLakeFigure frozen_lake_figure(double gamma, const SolveSettings& settings);

}  // namespace rl::lessons
