// What lesson-fa computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "deep/semi_gradient_sarsa.hpp"
#include "deep/tile_coding.hpp"

namespace rl::lessons {

// One step of a control environment from a fixed state, to check by hand against the
// environment's documented equations.
struct ControlStepExample {
  std::string environment;             // "MountainCar-v0"
  std::vector<std::string> variables;  // names of the state components: "x", "v"
  std::vector<double> state;           // s
  std::string action;                  // "a = 2 (right)"
  // Quantities of the equations at s, e.g. {"theta''", -14.63}: what a student computes first.
  std::vector<std::pair<std::string, double>> intermediates;
  std::vector<double> next;  // s' (the state, not the observation)
  double reward = 0.0;
  bool terminated = false;
  std::vector<std::string> equations;  // the update, with the numbers of this step
};

// CartPole-v1, MountainCar-v0, Acrobot-v1 and Pendulum-v1, one step each.
std::vector<ControlStepExample> control_step_examples();

// The position tiles of Mountain Car's tile coding: the book's scaling (Example 10.1: 8 tiles over
// 0.5 + 1.2 = 1.7, i.e. the positions [-1.2, 0.5]) or the full observation range [-1.2, 0.6].
struct TileRange {
  std::string name;  // "book" or "full"
  double position_low = -1.2;
  double position_high = 0.5;
  double velocity_low = -0.07;
  double velocity_high = 0.07;
};
TileRange mountain_car_tile_range(const std::string& name);  // "book" or "full"

// Semi-gradient SARSA with tile coding on Mountain Car (Example 10.1).
struct FaSettings {
  double epsilon = 0.0;  // the book's: optimistic zero values explore
  int tilings = 8;
  int tiles = 8;
  std::string offsets = "asymmetric";  // or "uniform"
  std::string tile_range = "book";     // see mountain_car_tile_range
  int time_limit = 0;                  // 0: none (the book's); 200 is MountainCar-v0
  std::uint64_t seed = 1;
  int threads = 2;  // Figure 10.2's runs; the result does not depend on it
};
deep::TileCoder mountain_car_coder(const FaSettings& settings);

// The cost-to-go −max_a q̂(x, v, w) at the centres of a grid over the whole state space: row 0
// holds the fastest positive velocity, column 0 the leftmost position.
struct CostSurface {
  int rows = 0;
  int cols = 0;
  std::vector<double> cost;  // row-major
};
CostSurface cost_to_go(const deep::SemiGradientSarsa& agent, int rows, int cols);

// Figure 10.1: one run, the surface after each snapshot episode count.
struct SurfaceFigure {
  std::vector<int> counts;                       // the snapshot episode counts, increasing
  std::vector<CostSurface> surfaces;             // 14 × 20, the numbers
  std::vector<CostSurface> overviews;            // 10 × 16, the shade maps
  std::vector<int> lengths;                      // the steps of each snapshot's episode
  std::vector<deep::SemiGradientUpdate> traced;  // the first `traced_updates` of episode 1
  int first_episode_steps = 0;
  deep::SemiGradientSarsa agent;  // after the last snapshot
};
SurfaceFigure figure_10_1(const FaSettings& settings, double alpha, const std::vector<int>& counts,
                          int traced_updates = 0);

// Figure 10.2: steps per episode, mean over runs, for each step size.
struct AlphaCurve {
  double alpha = 0.0;        // per update: alpha / tilings a weight
  std::vector<double> mean;  // steps of episode e, mean over runs
  double first50 = 0.0;      // mean over episodes 1–50
  double last = 0.0;         // mean over the last 100 episodes (or all, if fewer)
};
std::vector<AlphaCurve> figure_10_2(const FaSettings& settings, const std::vector<double>& alphas,
                                    int episodes, int runs);
// Run `run` of one curve: the steps of each episode (its stream: derive_seed(stream, run)).
std::vector<double> steps_per_episode(const FaSettings& settings, double alpha, int episodes,
                                      std::uint64_t stream, int run);

// One greedy episode (ε = 0) of a learned agent from a usual start.
struct TurningPoint {
  int step = 0;  // the velocity changes sign after this step
  double position = 0.0;
  double velocity = 0.0;
  int action = 0;  // the action that led there
};
struct GreedyEpisode {
  std::vector<double> positions;   // x_0, x_1, ...
  std::vector<double> velocities;  // v_0, v_1, ...
  std::vector<int> actions;        // A_0, A_1, ...
  std::vector<TurningPoint> turns;
  bool reached_goal = false;
  std::vector<std::string> frames;  // the hill at the start, at the first turn (if any), the end
};
GreedyEpisode greedy_episode(const FaSettings& settings, const deep::SemiGradientSarsa& agent,
                             bool ascii_frames);

}  // namespace rl::lessons
