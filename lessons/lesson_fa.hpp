// What lesson-fa computes before it prints, for its tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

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

}  // namespace rl::lessons
