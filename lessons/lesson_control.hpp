// What lesson-control computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "tabular/learner_registry.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

// A greedy episode: the states visited (the start first) and the actions taken.
struct GreedyPath {
  std::vector<State> states;
  std::vector<Action> actions;
  double total_reward = 0.0;
  bool reached_terminal = false;
};

// One greedy episode with respect to q on mdp (ties: the first action), at most max_steps steps;
// the start state is drawn from make_rng(seed).
GreedyPath greedy_path(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q, std::uint64_t seed,
                       int max_steps);

// The path drawn as the arrows of the actions it takes, on an otherwise empty grid of mdp (which
// has a grid layout). With --csv, also written as <title>.csv.
std::string render_path(const mdp::FiniteMdp& mdp, const GreedyPath& path, const std::string& title,
                        cli::Output& out);

// ---------------------------------------------------------------------------------------------
// S&B Example 6.5 / Figure 6.3: one learner on the windy gridworld.

struct WindySettings {
  std::string learner = "sarsa";  // a registered learner (tabular/learner_registry.hpp)
  tabular::LearnerSettings learning = {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1};
  int episodes = 170;
  std::uint64_t seed = 1;  // the episodes draw from derive_seed(seed, 1), the path from (seed, 2)
};

struct WindyRun {
  std::string name;                // the learner's title ("SARSA")
  std::vector<double> time_steps;  // total steps after 0, 1, ..., episodes episodes
  std::vector<double> episodes;    // 0, 1, ..., episodes (the y axis of Figure 6.3)
  int last_steps = 0;              // steps of the last episode
  mdp::ActionValues q;             // Q after `episodes` episodes
  // The greedy path of the final Q. With a constant α the greedy policy can loop for a while;
  // then the learner runs on (at most 1000 more episodes) until the path reaches G.
  GreedyPath path;
  int more_episodes = 0;     // the episodes run after `episodes` for the path
  mdp::ActionValues q_path;  // Q after those (= q when more_episodes is 0)
};

// Throws InvalidOption for an unknown learner name. With the default settings the numbers are
// those of lesson-control's Figure 6.3.
WindyRun windy_run(const WindySettings& settings);

// Figure 6.3's chart: episodes completed against time steps, one curve per run.
void print_windy_chart(cli::Output& out, const std::vector<WindyRun>& runs);

// One run of one learner on cliff walking.
struct CliffRun {
  std::vector<double> rewards;  // sum of rewards of each episode
  GreedyPath greedy;            // the greedy path of the final Q
  mdp::ActionValues q;          // the final Q
};

// One learner's curve of S&B Figure 6.4.
struct CliffMethod {
  std::string name;                  // the learner's title ("Q-learning")
  std::vector<CliffRun> runs;        // in run order
  std::vector<double> mean_rewards;  // sum of rewards per episode, mean over runs
  int reached = 0;                   // runs whose final greedy path reaches G
  // The most common final greedy path among the runs that reach G (or run 1's when none does).
  GreedyPath common_path;
  bool has_common_path = false;
};

struct CliffSettings {
  std::vector<std::string> learners = {"sarsa", "q-learning", "expected-sarsa"};
  tabular::LearnerSettings learning = {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1};
  int runs = 100;
  int episodes = 500;
  std::uint64_t seed = 1;  // learner i's run r draws from derive_seed(derive_seed(seed', i), r)
  int threads = 2;         // the result does not depend on it
};

// S&B Example 6.6 / Figure 6.4: each learner on cliff walking, `runs` runs of `episodes`
// episodes. Throws InvalidOption for an unknown learner name.
std::vector<CliffMethod> cliff_figure(const CliffSettings& settings);

// Figure 6.4 as lesson-control prints it: the chart of the sum of rewards per episode, the table
// of means and greedy paths, and each method's most common greedy path (with --csv, each run).
// `runs` is the number of runs behind each curve.
void print_cliff_figure(cli::Output& out, const std::vector<CliffMethod>& methods, int runs);

// ---------------------------------------------------------------------------------------------
// S&B Example 6.7 / Figure 6.5: % left actions from A on the maximization-bias MDP.

struct BiasSettings {
  std::vector<std::string> learners = {"q-learning", "double-q"};
  tabular::LearnerSettings learning = {.alpha = 0.1, .gamma = 1.0, .epsilon = 0.1};
  int runs = 10000;
  int episodes = 300;
  std::uint64_t seed = 1;  // learner i's run r draws from derive_seed(derive_seed(seed', i), r)
  int threads = 2;         // the result does not depend on it
};

struct BiasCurve {
  std::string name;                  // the learner's title ("Double Q-learning")
  std::vector<double> left_percent;  // % of runs that took "left" in A, episode by episode
};

// Throws InvalidOption for an unknown learner name. With the default learners the numbers are
// those of lesson-control's Figure 6.5.
std::vector<BiasCurve> bias_figure(const BiasSettings& settings);

// Figure 6.5's chart (with the optimal 100·ε/2 %) and its table at episodes 1, 10, ..., 300.
void print_bias_figure(cli::Output& out, const std::vector<BiasCurve>& curves, double epsilon);

}  // namespace rl::lessons
