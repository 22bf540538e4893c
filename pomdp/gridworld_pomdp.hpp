// A gridworld in which the agent senses only the walls around it: the classic "robot in a maze
// with noisy wall sensors" of the POMDP literature (Littman, Cassandra & Kaelbling 1995,
// "Learning policies for partially observable environments: scaling up", whose hallway problems
// observe the walls in the four directions; Thrun, Burgard & Fox 2005, "Probabilistic Robotics",
// ch. 7-8, for Markov localization on a grid with a sensor that errs at a known rate).
//
// From a gridworld FiniteMdp with a GridLayout (mdp::build_gridworld of a map, or a catalogue
// problem) the POMDP has the same states, actions, transitions T(s′|s,a) and expected rewards
// R(s,a) = r(s,a) (S&B eq. 3.5), and:
//
//   observation   the 4-bit pattern of walls around the cell reached, bit 0 = north, 1 = east,
//                 2 = south, 3 = west (a wall cell or the edge of the grid is a wall), each bit
//                 read wrongly with probability ε = sensor_noise, independently:
//                   Z(o|s′,a) = (1−ε)^k ε^(4−k),  k = the number of bits of o that match s′;
//                 observations 0..15 are the patterns, named "N-S-" (walls north and south);
//   terminal      a terminal cell of the MDP (a goal or a hole) gives the observation
//                 "terminal" (16) without noise, and becomes an absorbing state with reward 0
//                 (a POMDP has no terminal states: the episode goes on, but nothing more happens);
//   b₀            uniform over the free non-terminal cells (not walls, goals, holes or cliffs),
//                 or the MDP's start distribution (the map's S) with start = mdp_start.
//
// Every action must be legal in every non-terminal state of the MDP (true of every gridworld map).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mdp/finite_mdp.hpp"
#include "mdp/gridworld_map.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

// The wall bits, as in the observation's number.
inline constexpr int kWallNorth = 1;
inline constexpr int kWallEast = 2;
inline constexpr int kWallSouth = 4;
inline constexpr int kWallWest = 8;
inline constexpr int kNumWallPatterns = 16;
inline constexpr Observation kTerminalObservation = 16;  // a terminal cell

enum class GridworldPomdpStart {
  uniform,    // uniform over the free non-terminal cells
  mdp_start,  // the MDP's start distribution
};

struct GridworldPomdpOptions {
  double sensor_noise = 0.1;  // ε, the chance that each wall bit is read wrongly: [0, 0.5]
  GridworldPomdpStart start = GridworldPomdpStart::uniform;
  std::optional<double> gamma = std::nullopt;  // [0, 1]; default: the MDP's γ
};

// Throws InvalidOption naming the option and its allowed range.
void validate(const GridworldPomdpOptions& options);

// A gridworld POMDP and where its states sit on the grid (layout.state_cell[s], with
// layout.row_of / col_of), to draw beliefs and policies.
struct GridworldPomdp {
  FinitePomdp pomdp;
  mdp::GridLayout layout;
};

// Throws InvalidModel when `mdp` has no GridLayout or an action is illegal in a non-terminal
// state, InvalidOption for bad options.
GridworldPomdp make_gridworld_pomdp(const mdp::FiniteMdp& mdp,
                                    const GridworldPomdpOptions& options = {});

// The wall pattern of a cell (bits kWallNorth .. kWallWest; the grid's edge counts as a wall).
int wall_pattern(const mdp::GridLayout& layout, int row, int col);
// "N-S-" for pattern 5, "----" for 0; "terminal" for kTerminalObservation.
std::string wall_pattern_name(Observation o);

// b(s) summed over the states of each cell: a rows·cols vector (row-major) for a heat grid;
// walls and cells without a state get 0. `state_cell` maps each state to its cell (−1: not
// drawn), as GridLayout::state_cell does.
Eigen::VectorXd belief_over_cells(const std::vector<int>& state_cell, int num_cells,
                                  const Belief& b);
Eigen::VectorXd belief_over_cells(const mdp::GridLayout& layout, const Belief& b);

// A small maze built from a map string in this file: 5×7, corridors one cell wide whose wall
// patterns repeat (every pattern of a free cell occurs at least twice), so a single reading
// leaves the belief spread over several cells and the agent must move to localise itself.
// Reward 1 on entering G, 0 otherwise, γ = 0.95; S marks a start for start = mdp_start.
//
//   S . . # . . .      21 free cells and the goal: 8 wall patterns, each on 2 to 5 cells
//   . # . . . # .      (the five "N-S-" corridor cells, the four "-E-W" ones, and pairs),
//   . # # # # # .      so no single reading tells where the agent is: it localises by
//   . . . G . . .      moving and reading again.
//   # # . # . # #
mdp::GridworldMap wall_sensing_maze_map();
GridworldPomdp wall_sensing_maze(const GridworldPomdpOptions& options = {});

// The Dyna maze (S&B Example 8.1, mdp::dyna_maze(): 6×9, 46 free cells, +1 at the goal, γ = 0.95)
// with wall sensors. It is the catalogue gridworld chosen here because its inner walls give many
// different patterns beside long stretches of the open pattern "----", γ < 1 keeps every
// policy's value finite (the 4×4 gridworld of Example 4.1 has γ = 1 and −1 a step, unbounded
// for a policy that wanders), and 47 states are still few for exact belief updates.
GridworldPomdp dyna_maze_pomdp(const GridworldPomdpOptions& options = {});

}  // namespace rl::pomdp
