// What lesson-td computes before it prints, for its tests.
//
// Every experiment draws from streams derived from its settings' seed, and the averaged ones sum
// their runs in run order, so their numbers do not depend on the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/td_common.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

// ---------------------------------------------------------------------------------------------
// S&B Example 6.2 (left): TD(0) and constant-α MC on the 5-state random walk, the estimates
// after 0, 1, 10 and 100 episodes.

struct WalkSnapshotSettings {
  double alpha = 0.1;
  double gamma = 1.0;
  int episodes = 100;
  std::uint64_t seed = 1;  // the episodes draw from derive_seed(seed, 1)
};

struct WalkSnapshots {
  mdp::Values truth;            // the exact v_π of the walk (1/6 ... 5/6 with γ = 1)
  std::vector<int> episodes;    // after 0, 1, 10, 100 episodes (those below `episodes`), `episodes`
  std::vector<mdp::Values> td;  // TD(0) (6.2) at each of them, V_0 = 0.5
  std::vector<mdp::Values> mc;  // constant-α every-visit MC (6.1) at each of them, V_0 = 0.5
};

// What --trace and --step show while the estimates are learned (none is needed).
struct WalkSnapshotObservers {
  // After episode `episode` (1, 2, ...): the episode and the updates TD(0) and MC made from it.
  std::function<void(int episode, const mdp::Episode& ep, std::span<const tabular::Update> td,
                     std::span<const tabular::Update> mc)>
      on_episode;
  // At each snapshot, after `episode` episodes (0 first).
  std::function<void(int episode, const mdp::Values& td, const mdp::Values& mc)> on_snapshot;
};

// Both methods learn from the same episodes.
WalkSnapshots walk_snapshots(const WalkSnapshotSettings& settings,
                             const WalkSnapshotObservers& observers = {});
// Prints them as lesson-td does: the TD(0) estimates at each snapshot beside the true values (a
// chart), then a table of both methods' estimates and RMS errors.
void print_walk_estimates(cli::Output& out, const WalkSnapshots& w);

// sqrt of the mean squared error over the non-terminal states (S&B's "RMS error, averaged over
// states").
double rms_error(const mdp::FiniteMdp& mdp, const mdp::Values& v, const mdp::Values& truth);

// ---------------------------------------------------------------------------------------------
// S&B Example 6.2 (right): the RMS error of TD(0) and constant-α MC, episode by episode.

enum class WalkMethod { Td, Mc };  // TD(0) (6.2) or constant-α every-visit MC (6.1)

struct WalkLearner {
  WalkMethod method = WalkMethod::Td;
  double alpha = 0.1;
};

struct RmsCurveSettings {
  // The step sizes of the book's figure.
  std::vector<WalkLearner> learners = {{WalkMethod::Td, 0.05}, {WalkMethod::Td, 0.1},
                                       {WalkMethod::Td, 0.15}, {WalkMethod::Mc, 0.01},
                                       {WalkMethod::Mc, 0.02}, {WalkMethod::Mc, 0.03},
                                       {WalkMethod::Mc, 0.04}};
  int runs = 100;
  int episodes = 100;
  double gamma = 1.0;
  std::uint64_t seed = 1;  // learner i's run r draws from derive_seed(seed, 100 + i), r
  int threads = 2;         // the result does not depend on it
};

struct RmsCurve {
  std::string name;  // "TD alpha=0.05"
  WalkLearner learner;
  std::vector<double> rms;  // after 0, 1, ..., episodes episodes, mean over runs; V_0 = 0.5
};

std::vector<RmsCurve> rms_curves(const RmsCurveSettings& settings);
// Prints them as lesson-td does: a chart of the curves, then a table of their values after a few
// episodes (`runs` and `episodes`: the settings they were computed with).
void print_rms_curve_chart(cli::Output& out, const std::vector<RmsCurve>& curves, int runs,
                           int episodes);

// ---------------------------------------------------------------------------------------------
// S&B Figure 6.2: batch TD(0) and batch MC on the 5-state walk. After each episode, all episodes
// so far are presented again and again until no value changes by theta or more in a sweep.

constexpr int kMaxBatchEpisodes = 250;

struct BatchSettings {
  int runs = 100;
  int episodes = 100;  // at most kMaxBatchEpisodes (the cost grows with its square)
  double gamma = 1.0;
  std::uint64_t seed = 1;  // run r draws from derive_seed(seed, 200), r
  int threads = 2;
};

struct BatchFigure {
  double alpha = 0.0;          // min(0.001, 1 / (10 · episodes)): α·N(s) < 1, so sweeps converge
  double theta = 1e-6;         // the sweeps stop when no value changes by theta or more
  std::vector<double> td_rms;  // after 1, ..., episodes episodes, mean over runs; V_0 = 0.5
  std::vector<double> mc_rms;  // the same for batch MC
  double td_sweeps = 0.0;      // sweeps per episode, mean over episodes and runs
  double mc_sweeps = 0.0;
};

BatchFigure batch_figure(const BatchSettings& settings);

// ---------------------------------------------------------------------------------------------
// S&B Figures 7.2 and 12.6 on the 19-state walk: the RMS error averaged over the first 10
// episodes (after each of them) and the runs, against α, one curve per n or λ. V_0 = 0.

// α = 1/steps, 2/steps, ..., 1.
std::vector<double> alpha_grid(int steps);

struct AlphaSweep {
  std::vector<std::string> names;  // one per curve: "n=4", "l=0.9"
  std::vector<double> alphas;
  std::vector<std::vector<double>> rms;  // [curve][alpha]
  // The α of curve c with the lowest error (the first of equals), and that error.
  std::pair<double, double> best(std::size_t c) const;
};

struct NStepSettings {
  std::vector<int> ns = {1, 2, 4, 8, 16, 32, 64, 128, 256, 512};
  std::vector<double> alphas = alpha_grid(20);
  int runs = 100;
  int episodes = 10;
  double gamma = 1.0;
  // n = ns[i] at α = alphas[a], run r: derive_seed(derive_seed(seed, 1000 + i), a), r.
  std::uint64_t seed = 1;
  int threads = 2;
};

// n-step TD (7.2), S&B Figure 7.2.
AlphaSweep n_step_figure(const NStepSettings& settings);
// Prints a sweep as lesson-td does: a chart of RMS against α (one curve per n or λ) titled
// `title`, then a table of the numbers titled `table_title` (> 10: the estimates blew up).
void print_parameter_chart(cli::Output& out, const AlphaSweep& sweep, const std::string& title,
                           const std::string& table_title);

struct LambdaSettings {
  std::vector<double> lambdas = {0.0, 0.4, 0.8, 0.9, 0.95, 0.975, 0.99, 1.0};
  std::vector<double> alphas = alpha_grid(20);
  int runs = 100;
  int episodes = 10;
  double gamma = 1.0;
  // λ = lambdas[i] at α = alphas[a], run r: derive_seed(derive_seed(seed, 100000 + i), a), r;
  // both trace kinds see the same episodes.
  std::uint64_t seed = 1;
  int threads = 2;
};

struct LambdaFigure {
  AlphaSweep accumulating;  // S&B Figure 12.6
  AlphaSweep replacing;     // the same with replacing traces (§12.3)
};

// TD(λ) with eligibility traces (12.5)-(12.7).
LambdaFigure td_lambda_figure(const LambdaSettings& settings);

// ---------------------------------------------------------------------------------------------
// TD(0) and MC on a gridworld (S&B Example 4.1, or any map) beside the exact v_π.

struct GridProblem {
  mdp::FiniteMdp mdp;
  mdp::TabularPolicy policy{0, 0};
  mdp::Values truth;  // v_π by the exact linear solve (eq. 4.4)
  double gamma = 1.0;
  std::string policy_name;
};

// The policy evaluated: ε-greedy on q* (ε = 1: the equiprobable random policy). Throws
// InvalidOption when ε < 1 and value iteration does not converge, InvalidModel when the policy
// never terminates from some state with γ = 1.
GridProblem grid_problem(mdp::FiniteMdp mdp, double gamma, double epsilon);

struct GridSettings {
  int episodes = 5000;
  double alpha = 0.01;  // TD(0); MC averages (α = 1/N)
  int max_steps = 10000;
  std::uint64_t seed = 1;  // the episodes draw from derive_seed(seed, 900000)
};

struct GridPrediction {
  mdp::Values td;             // TD(0), V_0 = 0
  mdp::Values mc;             // first-visit MC with sample averages, V_0 = 0
  std::vector<bool> visited;  // the states some episode visited
  int truncated = 0;          // episodes stopped at max_steps (MC drops them)
};

// Both methods learn from the same episodes of the problem's policy.
GridPrediction grid_prediction(const GridProblem& problem, const GridSettings& settings);

}  // namespace rl::lessons
