// What lesson-dyna computes before it prints, for its tests.
//
// Every averaged experiment runs on `threads` threads: run r of a curve draws from its own stream
// derive_seed(derive_seed(seed, curve), r) and the runs are summed in run order, so the numbers do
// not depend on the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/td_common.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

// ---------------------------------------------------------------------------------------------
// S&B Example 8.1, Figure 8.2: steps per episode of Dyna-Q for several planning steps n

struct DynaStepsSettings {
  std::vector<int> planning_steps = {0, 5, 50};  // n of each curve
  double alpha = 0.1;
  double gamma = 0.95;
  double epsilon = 0.1;
  int runs = 30;
  int episodes = 50;
  int max_steps = 100000;  // per episode, a guard against episodes that never end
  std::uint64_t seed = 1;  // the curve of n draws from stream derive_seed(seed, 100 + n)
  int threads = 2;         // the result does not depend on it
};

struct DynaStepsCurve {
  int planning_steps = 0;
  std::vector<double> mean_steps;  // steps of each episode, mean over the runs
  int truncated = 0;               // episodes cut at max_steps, over all runs
};

// Dyna-Q (§8.2, Q_0 = 0, ties at random) on `maze`, one curve per n, in the order given.
std::vector<DynaStepsCurve> dyna_steps_figure(const mdp::FiniteMdp& maze,
                                              const DynaStepsSettings& settings);
// Prints them as lesson-dyna does: a chart of the steps per episode from episode 2 on, then a
// table of a few episodes (`episodes` and `runs`: the settings they were computed with).
void print_steps_chart(cli::Output& out, const std::vector<DynaStepsCurve>& curves, int episodes,
                       int runs);

// ---------------------------------------------------------------------------------------------
// S&B Figure 8.3: the greedy policies of a non-planning and a planning agent, one run each

struct DynaPoliciesSettings {
  int planning_steps = 50;  // the planning agent's n; the other plans 0 steps
  double alpha = 0.1;
  double gamma = 0.95;
  double epsilon = 0.1;
  int episodes = 50;       // both learn this long
  int shown_episode = 2;   // Figure 8.3: the policies after this episode (<= episodes)
  int max_steps = 100000;  // per episode
  std::uint64_t seed = 1;  // the two agents draw from runs 0 and 1 of derive_seed(seed, 200)
};

struct DynaPolicies {
  int planning_steps = 0;
  int shown_episode = 0;
  // Both agents after episode `shown_episode`, and the steps that episode took.
  mdp::ActionValues plain_q;  // n = 0
  mdp::ActionValues planner_q;
  int plain_steps = 0;
  int planner_steps = 0;
  // The planning agent after the last episode.
  mdp::ActionValues planner_final_q;
  long long planner_updates = 0;  // Q backups, real and planned
  long long planner_real_steps = 0;
  long long plain_updates = 0;
};

// What the lesson shows while the agents learn (every member may be left empty).
struct DynaPoliciesObserver {
  // Each real step of the first `trace_episodes` episodes (1-based `episode`), of the agent with
  // n = planning_steps, with the planning updates that step made (in the order they were made).
  int trace_episodes = 0;
  std::function<void(int episode, int planning_steps, const tabular::StepInfo& step,
                     const std::vector<tabular::Update>& planned)>
      on_step;
  // After each episode: both agents' Q and the steps of that episode.
  std::function<void(int episode, const mdp::ActionValues& plain_q, int plain_steps,
                     const mdp::ActionValues& planner_q, int planner_steps)>
      on_episode;
};

// Dyna-Q with n = 0 and with n = planning_steps on `maze`, side by side.
DynaPolicies dyna_policies(const mdp::FiniteMdp& maze, const DynaPoliciesSettings& settings,
                           const DynaPoliciesObserver& observer = {});

// ---------------------------------------------------------------------------------------------
// S&B Examples 8.2 and 8.3, Figures 8.4 and 8.5: Dyna-Q against Dyna-Q+ when the maze changes

struct ChangingMazeSettings {
  bool blocking = true;  // Example 8.2's blocking maze; false: Example 8.3's shortcut maze
  int total_steps = 3000;
  int switch_step = 1000;  // the maze changes at the first episode starting after this step
  int planning_steps = 10;
  double kappa = 1e-4;  // Dyna-Q+'s bonus κ√τ
  double alpha = 1.0;
  double gamma = 0.95;
  double epsilon = 0.1;
  int runs = 30;
  std::uint64_t seed = 1;  // Dyna-Q draws from stream derive_seed(seed, 300 or 400), Dyna-Q+ from
                           // the next one
  int threads = 2;
};

struct ChangingMazeAgent {
  std::string name;                         // "Dyna-Q", "Dyna-Q+"
  std::vector<double> mean_cumulative;      // cumulative reward at each time step, mean over runs
  std::vector<double> reward_after_switch;  // per run, the reward of steps switch_step + 1 on
  // Per run, the steps of the greedy path (first maximum on ties) from S in the changed maze
  // with the final Q; −1 where it loops.
  std::vector<int> greedy_steps;
};

struct ChangingMaze {
  ChangingMazeAgent dyna_q;
  ChangingMazeAgent dyna_q_plus;
};

ChangingMaze changing_maze_figure(const ChangingMazeSettings& settings);

// ---------------------------------------------------------------------------------------------
// S&B Example 8.4: prioritized sweeping against Dyna-Q, Q backups until the greedy path is optimal

struct SweepingSettings {
  // Each cell of the Dyna maze becomes rows × cols cells (S at the top left of its block, G at
  // the top right of its block).
  std::vector<std::pair<int, int>> scales = {{1, 1}, {1, 2}, {2, 2}};
  int planning_steps = 5;  // at most n backups a real step, for both
  double alpha = 1.0;
  double gamma = 0.95;
  double epsilon = 0.1;
  double theta = 1e-4;  // prioritized sweeping's priority threshold
  int runs = 30;
  int max_episodes = 5000;  // a run that is not optimal by then counts as never (NaN)
  std::uint64_t seed = 1;   // scale k draws from derive_seed(seed, 500 + 10k), + 1 for sweeping
  int threads = 2;
};

struct SweepingMaze {
  std::string name;  // "6x9"
  int states = 0;
  int shortest_path = 0;  // steps from S to G, by breadth-first search
  // Per run, Q backups until the greedy path from S was `shortest_path` long (NaN: never).
  std::vector<double> dyna_q_backups;
  std::vector<double> sweeping_backups;
  // The medians over the runs; a run that never got there counts as larger than any other.
  // NaN when half of the runs or more never got there.
  double dyna_q_median = std::numeric_limits<double>::quiet_NaN();
  double sweeping_median = std::numeric_limits<double>::quiet_NaN();
};

std::vector<SweepingMaze> sweeping_figure(const SweepingSettings& settings);

}  // namespace rl::lessons
