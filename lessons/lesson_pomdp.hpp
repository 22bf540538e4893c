// What lesson-pomdp computes before it prints, for its tests.
//
// Evaluations run on `threads` threads: episode i draws from its own stream (pomdp/evaluation.hpp),
// so the numbers do not depend on the thread count.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pomdp/alpha_vectors.hpp"
#include "pomdp/finite_pomdp.hpp"
#include "pomdp/gridworld_pomdp.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

// ---------------------------------------------------------------------------------------------
// Tiger (Kaelbling, Littman & Cassandra 1998): the belief after each listen

struct ListenStep {
  std::string observation;   // what was heard
  double probability = 0.0;  // P(o | b, listen) before it was heard
  double tiger_left = 0.0;   // b(tiger-left) after it
};

struct TigerListening {
  double initial_left = 0.5;  // b₀(tiger-left)
  std::vector<ListenStep> steps;
};

// Listens from b₀ and hears `heard` (observation names of the tiger problem, in order).
TigerListening tiger_listening(const pomdp::FinitePomdp& tiger,
                               const std::vector<std::string>& heard);
void print_tiger_listening(cli::Output& out, const TigerListening& listening);

// ---------------------------------------------------------------------------------------------
// Tiger's value function as α-vectors over b(tiger-left), horizon by horizon

struct TigerValueSettings {
  std::vector<int> horizons = {1, 2, 3, 10};  // shown as they are, then the converged one
  double epsilon = 1e-7;  // exact value iteration stops at sup |V_t − V_{t−1}| ≤ epsilon
  int points = 101;       // b(tiger-left) = 0, 1/(points−1), …, 1 for the curves
};

struct HorizonValue {
  int horizon = 0;
  bool converged = false;  // the last one: run until sup |V_t − V_{t−1}| ≤ epsilon
  pomdp::ValueFunction value;
  std::vector<pomdp::EnvelopePiece> regions;  // along b(tiger-left) from 0 to 1
  double value_at_half = 0.0;                 // V_t(½, ½)
  std::vector<double> curve;                  // V_t at the `points` beliefs
};

struct TigerValueFunctions {
  std::vector<double> tiger_left;      // the x of the curves
  std::vector<HorizonValue> horizons;  // the settings' horizons, then the converged one
  double difference = 0.0;             // the converged one's last sup |V_t − V_{t−1}|
};

TigerValueFunctions tiger_value_functions(const pomdp::FinitePomdp& tiger,
                                          const TigerValueSettings& settings);
void print_tiger_value_functions(cli::Output& out, const TigerValueFunctions& values,
                                 const pomdp::FinitePomdp& tiger);

// ---------------------------------------------------------------------------------------------
// Where QMDP goes wrong: tiger's thresholds, and heaven and hell, where only asking tells

struct QmdpOnTiger {
  double qmdp_value_at_half = 0.0;   // V_QMDP(½, ½)
  double exact_value_at_half = 0.0;  // V*(½, ½)
  // The policies as thresholds on b(tiger-left): open the left door below `open_left_below`,
  // the right door above `open_right_above`, listen between.
  double qmdp_open_left_below = 0.0;
  double qmdp_open_right_above = 0.0;
  double exact_open_left_below = 0.0;
  double exact_open_right_above = 0.0;
};

struct HeavenHellRun {
  std::string method;
  std::vector<std::string> actions;  // episode 0, action by action
  double discounted_return = 0.0;    // of episode 0
  int asked = 0;                     // episodes (of `episodes`) in which it asked the priest
  int episodes = 0;
  double mean = 0.0;  // mean discounted return over the episodes
  double standard_error = 0.0;
};

struct QmdpSettings {
  double epsilon = 1e-7;       // exact value iteration on tiger
  int exact_horizon = 7;       // exact value iteration on heaven and hell (the shortest plan
                               // that asks and reaches heaven is 7 steps)
  int pbvi_expansions = 10;    // heaven and hell's belief chain is 7 steps long
  int mcts_iterations = 2000;  // per step
  int episodes = 100;
  int horizon = 40;  // steps per episode
  std::uint64_t seed = 1;
  int threads = 2;
};

struct QmdpFailure {
  QmdpOnTiger tiger;
  // exact, PBVI, belief MCTS with random and with QMDP rollouts, QMDP, most likely state
  std::vector<HeavenHellRun> heaven_hell;
};

QmdpFailure qmdp_failure(const QmdpSettings& settings);
void print_qmdp_failure(cli::Output& out, const QmdpFailure& failure, const QmdpSettings& settings);

// ---------------------------------------------------------------------------------------------
// The maze: the belief over cells, step by step

struct MazeStep {
  int t = 0;
  std::string action;               // the action taken at t (empty for the last picture)
  std::string observation;          // the wall pattern read after it
  double probability = 0.0;         // P(o | b_t, a_t)
  std::vector<double> cell_belief;  // b_t summed per cell, rows·cols row-major
  int true_cell = -1;               // where the agent really is (hidden from it)
  double entropy_bits = 0.0;        // H(b_t)
  double top_belief = 0.0;          // max_cell b_t
};

struct MazeWalk {
  std::string name;              // the maze's name
  bool patterns_repeat = false;  // every free cell's wall pattern is another cell's too
  int rows = 0;
  int cols = 0;
  std::vector<int> walls;  // cells that are walls
  int goal_cell = -1;
  std::vector<MazeStep> steps;  // b_0 … b_T
  bool reached_goal = false;
};

struct MazeSettings {
  double sensor_noise = 0.1;
  int max_steps = 15;
  std::uint64_t seed = 1;
};

// One episode of the QMDP policy on a gridworld POMDP (pomdp/gridworld_pomdp.hpp), traced; the
// first form on the built-in wall-sensing maze with settings.sensor_noise. Throws InvalidOption
// when the maze's γ is 1 (QMDP's values must be finite).
MazeWalk maze_walk(const MazeSettings& settings);
MazeWalk maze_walk(const pomdp::GridworldPomdp& maze, const MazeSettings& settings);
void print_maze_walk(cli::Output& out, const MazeWalk& walk, const MazeSettings& settings);

// ---------------------------------------------------------------------------------------------
// Agents need memory: Q-learning on windows of the last k observations, on the memory corridor

struct MemorySettings {
  int length = 3;                                 // L: the sign is L + 1 steps before the junction
  std::vector<int> windows = {0, 1, 2, 3, 4, 5};  // k
  int runs = 10;                                  // seeds per window
  int episodes = 2000;                            // of training per run
  std::uint64_t seed = 1;  // run r of window k draws from derive_seed(derive_seed(seed, k), r)
  int threads = 2;
};

struct MemoryRow {
  int window = 0;
  double mean_value = 0.0;  // the greedy window policy's exact value from b₀, mean over runs
  int optimal_runs = 0;     // runs whose greedy policy is worth V* (within 1e-9)
  int runs = 0;
};

struct MemoryStudy {
  int length = 0;
  double optimum = 0.0;      // V* = 4 γ^(L+2)
  double blind_bound = 0.0;  // ½ · 4 γ^(L+2): the most a window that misses the sign can earn
  std::vector<MemoryRow> rows;
};

MemoryStudy memory_study(const MemorySettings& settings);
void print_memory_study(cli::Output& out, const MemoryStudy& study, const MemorySettings& settings);

// ---------------------------------------------------------------------------------------------
// Exact, PBVI, QMDP, most likely state and belief MCTS on three problems

struct ComparisonRow {
  std::string problem;
  std::string method;
  double mean = 0.0;  // mean discounted return over the episodes
  double standard_error = 0.0;
  double solve_seconds = 0.0;  // offline solve (0 for belief MCTS, which plans while acting)
  double act_ms = 0.0;         // mean time to choose an action
  std::string note;            // e.g. "horizon 3: more vectors would not fit"
};

struct ComparisonSettings {
  int episodes = 200;
  int mcts_episodes = 50;  // belief MCTS is slower: fewer episodes
  int mcts_iterations = 2000;
  int horizon = 60;
  double tiger_epsilon = 1e-7;
  int heaven_hell_exact_horizon = 7;  // the shortest plan that asks and reaches heaven
  int maze_exact_horizon = 3;
  // More problems after the three (lesson-pomdp --pomdp FILE): exact value iteration runs to
  // convergence, or to horizon 30, or until a cross-sum would exceed 2000 vectors; PBVI expands 8
  // times.
  std::vector<pomdp::FinitePomdp> more = {};
  int maze_expansions = 6;  // PBVI's on the maze (61 beliefs; 4 are too few, 10 give about 1000)
  std::uint64_t seed = 1;
  int threads = 2;
};

std::vector<ComparisonRow> solver_comparison(const ComparisonSettings& settings);
void print_solver_comparison(cli::Output& out, const std::vector<ComparisonRow>& rows,
                             const ComparisonSettings& settings);

}  // namespace rl::lessons
