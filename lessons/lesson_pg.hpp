// What lesson-pg computes before it prints, for its tests: the short corridor (S&B Example 13.1,
// Figures 13.1 and 13.2), PPO's clipped objective (the PPO paper's Figure 1), and the summaries
// of the CartPole runs.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "deep/ppo.hpp"
#include "deep/reinforce.hpp"
#include "lessons/cli/policy_training.hpp"

namespace rl::lessons {

// One policy of the short corridor: its probability of right and the exact v(start).
struct CorridorPolicy {
  std::string name;
  double p = 0.0;
  double v = 0.0;
};

struct CorridorFigure {
  std::vector<double> p;                         // π(right) = 0.01, 0.02, ..., 0.99
  std::vector<double> v;                         // the exact v(start) of each
  std::vector<CorridorPolicy> policies;          // ε-greedy left, ε-greedy right, optimal
  std::vector<deep::LearningCurve> figure_13_1;  // REINFORCE, three step sizes
  std::vector<deep::LearningCurve> figure_13_2;  // with and without a baseline
  std::vector<double> optimum;                   // v* for every episode, to draw
  int episodes = 0;
  int runs = 0;
  double seconds = 0.0;
};
CorridorFigure corridor_figure(int episodes, int runs, std::uint64_t seed);

// PPO's clipped objective for one sample, against the ratio r, for A = +1 and A = −1.
struct ClipRow {
  double ratio = 0.0;
  double advantage = 0.0;
  double objective = 0.0;  // L^CLIP
  double gradient = 0.0;   // dL^CLIP/dr
};
struct ClipFigure {
  std::vector<double> ratio;  // 0, 0.01, ..., 2
  std::vector<double> plus;   // L^CLIP for A = +1
  std::vector<double> minus;  // L^CLIP for A = −1
  std::vector<ClipRow> rows;  // the table's samples
};
// f(ratio, advantage, epsilon): the objective L^CLIP, or its derivative dL^CLIP/dr.
using ClipFunction = std::function<double(double ratio, double advantage, double epsilon)>;
ClipFigure clip_figure(double epsilon, const ClipFunction& objective = deep::ppo_clip_objective,
                       const ClipFunction& gradient = deep::ppo_clip_objective_gradient);
// Section 3 of the lesson for a figure: its heading, the chart, the table and what to notice.
void print_clip_figure(cli::Output& out, const ClipFigure& figure, double epsilon);

// PPO-clip on CartPole-v1 as the lesson's CartPole section trains it (the PPO paper's
// Algorithm 1 with deep::PpoOptions' defaults, total_steps = steps), tested every eval_every
// steps.
struct CartPolePpoSettings {
  int steps = 200000;  // rounded up to whole eval_every intervals
  int eval_every = 10000;
  int eval_episodes = 100;
  double gamma = 0.99;
  double clip_epsilon = 0.2;
  double stop_at = 475.0;  // stop after the first test mean at or above this; infinity: never
  std::uint64_t seed = 1;  // --seed: seed number k trains from derive_seed(seed, k − 1)
  int seed_number = 1;
  deep::PpoClipSurrogate clip_surrogate = {};  // empty: the toolkit's (deep::PpoOptions)
};
struct CartPolePpo {
  cli::PolicyRun run;
  std::unique_ptr<deep::Ppo> ppo;  // the trained learner
};
CartPolePpo cartpole_ppo(cli::Output& out, const CartPolePpoSettings& settings);

// CartPole: the training episodes before the first test checkpoint at or above `threshold` (the
// sum of the epochs' train_episodes up to it), or −1.
int episodes_to_solve(const cli::PolicyRun& run, double threshold);
// The population standard deviation of the last n values (NaN for none).
double recent_spread(const std::vector<double>& returns, int n);

// One row of "REINFORCE with and without a baseline": the noise of its last training returns.
struct BaselineRow {
  std::string name;
  int episodes_to_solve = -1;  // −1: never
  double spread = 0.0;         // std of the last `last` training returns
  double mean = 0.0;           // their mean
};
BaselineRow baseline_row(const cli::PolicyRun& run, double threshold, int last);

// The same learner over several seeds.
struct SeedSummary {
  std::string name;
  int solved = 0;            // seeds with a test mean ≥ threshold at some checkpoint
  int fell_back = 0;         // of those, the seeds below the threshold at the last checkpoint
  double mean_spread = 0.0;  // mean over seeds of recent_spread(returns, last)
};
SeedSummary summary_over_seeds(const std::vector<std::vector<cli::PolicyRun>>& per_seed,
                               std::size_t learner, double threshold, int last);

}  // namespace rl::lessons
