#include "pomdp/gridworld_pomdp.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/gridworlds.hpp"

namespace rl::pomdp {

void validate(const GridworldPomdpOptions& options) {
  if (!(options.sensor_noise >= 0.0 && options.sensor_noise <= 0.5)) {
    throw_invalid_option("GridworldPomdpOptions.sensor_noise",
                         fmt::format("{}", options.sensor_noise), "[0, 0.5]");
  }
  if (options.start != GridworldPomdpStart::uniform &&
      options.start != GridworldPomdpStart::mdp_start) {
    throw_invalid_option("GridworldPomdpOptions.start",
                         fmt::format("{}", static_cast<int>(options.start)),
                         "uniform (0) or mdp_start (1)");
  }
  if (options.gamma && !(*options.gamma >= 0.0 && *options.gamma <= 1.0)) {
    throw_invalid_option("GridworldPomdpOptions.gamma", fmt::format("{}", *options.gamma),
                         "[0, 1]");
  }
}

int wall_pattern(const mdp::GridLayout& layout, int row, int col) {
  const auto blocked = [&](int r, int c) {
    return r < 0 || r >= layout.rows || c < 0 || c >= layout.cols ||
           layout.wall[static_cast<std::size_t>(layout.cell(r, c))];
  };
  int pattern = 0;
  if (blocked(row - 1, col)) pattern |= kWallNorth;
  if (blocked(row, col + 1)) pattern |= kWallEast;
  if (blocked(row + 1, col)) pattern |= kWallSouth;
  if (blocked(row, col - 1)) pattern |= kWallWest;
  return pattern;
}

std::string wall_pattern_name(Observation o) {
  if (o == kTerminalObservation) return "terminal";
  std::string name = "----";
  if (o & kWallNorth) name[0] = 'N';
  if (o & kWallEast) name[1] = 'E';
  if (o & kWallSouth) name[2] = 'S';
  if (o & kWallWest) name[3] = 'W';
  return name;
}

Eigen::VectorXd belief_over_cells(const std::vector<int>& state_cell, int num_cells,
                                  const Belief& b) {
  if (static_cast<Eigen::Index>(state_cell.size()) != b.size()) {
    throw InvalidModel(fmt::format("belief_over_cells: the belief has {} entries, the layout {}",
                                   b.size(), state_cell.size()));
  }
  Eigen::VectorXd cells = Eigen::VectorXd::Zero(num_cells);
  for (std::size_t s = 0; s < state_cell.size(); ++s) {
    const int cell = state_cell[s];
    if (cell >= 0 && cell < num_cells) cells(cell) += b(static_cast<Eigen::Index>(s));
  }
  return cells;
}

Eigen::VectorXd belief_over_cells(const mdp::GridLayout& layout, const Belief& b) {
  return belief_over_cells(layout.state_cell, layout.rows * layout.cols, b);
}

GridworldPomdp make_gridworld_pomdp(const mdp::FiniteMdp& mdp,
                                    const GridworldPomdpOptions& options) {
  validate(options);
  if (!mdp.grid()) {
    throw InvalidModel(fmt::format("make_gridworld_pomdp: '{}' has no GridLayout", mdp.name()));
  }
  const mdp::GridLayout& layout = *mdp.grid();
  const int num_states = mdp.num_states();
  const int num_actions = mdp.num_actions();
  const double eps = options.sensor_noise;
  PomdpBuilder builder(num_states, num_actions, kNumWallPatterns + 1);
  builder.set_name(fmt::format("{} (walls sensed, noise {})", mdp.name(), eps));
  builder.set_gamma(options.gamma.value_or(mdp.gamma()));
  for (Action a = 0; a < num_actions; ++a) builder.set_action_name(a, mdp.action_name(a));
  for (Observation o = 0; o <= kNumWallPatterns; ++o) {
    builder.set_observation_name(o, wall_pattern_name(o));
  }

  for (State s = 0; s < num_states; ++s) {
    builder.set_state_name(s, mdp.state_name(s));
    if (mdp.is_terminal(s)) {
      // A terminal state of the MDP: absorbing, reward 0, seen as "terminal" without noise.
      for (Action a = 0; a < num_actions; ++a) {
        builder.set_transition(s, a, s, 1.0);
        builder.set_observation(a, s, kTerminalObservation, 1.0);
      }
      continue;
    }
    const int cell = s < static_cast<State>(layout.state_cell.size())
                         ? layout.state_cell[static_cast<std::size_t>(s)]
                         : -1;
    if (cell < 0) {
      throw InvalidModel(
          fmt::format("make_gridworld_pomdp: '{}': state {} ({}) has no cell in the GridLayout",
                      mdp.name(), s, mdp.state_name(s)));
    }
    for (Action a = 0; a < num_actions; ++a) {
      if (!mdp.is_legal(s, a)) {
        throw InvalidModel(fmt::format(
            "make_gridworld_pomdp: '{}': action {} ({}) is not legal in state {} ({}); a POMDP "
            "needs every action in every non-terminal state",
            mdp.name(), a, mdp.action_name(a), s, mdp.state_name(s)));
      }
      for (const mdp::Outcome& out : mdp.outcomes(s, a)) {
        builder.add_transition(s, a, out.next, out.prob);
      }
      builder.set_reward(s, a, mdp.expected_reward(s, a));
    }
    // Z(o|s′,a) = (1−ε)^k ε^(4−k), k the bits of o that match the cell's pattern.
    const int pattern = wall_pattern(layout, layout.row_of(cell), layout.col_of(cell));
    for (Observation o = 0; o < kNumWallPatterns; ++o) {
      const int wrong = __builtin_popcount(static_cast<unsigned>(o ^ pattern));
      const double z = std::pow(1.0 - eps, 4 - wrong) * std::pow(eps, wrong);
      if (z == 0.0) continue;
      for (Action a = 0; a < num_actions; ++a) builder.set_observation(a, s, o, z);
    }
  }

  std::vector<double> b0(static_cast<std::size_t>(num_states), 0.0);
  if (options.start == GridworldPomdpStart::mdp_start) {
    for (State s = 0; s < num_states; ++s)
      b0[static_cast<std::size_t>(s)] = mdp.start_distribution()(s);
  } else {
    int free_cells = 0;
    for (State s = 0; s < num_states; ++s) {
      const int cell = layout.state_cell[static_cast<std::size_t>(s)];
      const bool free = !mdp.is_terminal(s) && !layout.wall[static_cast<std::size_t>(cell)] &&
                        layout.cell_label[static_cast<std::size_t>(cell)] != "C";
      if (free) {
        b0[static_cast<std::size_t>(s)] = 1.0;
        ++free_cells;
      }
    }
    if (free_cells == 0) {
      throw InvalidModel(
          fmt::format("make_gridworld_pomdp: '{}' has no free non-terminal cell", mdp.name()));
    }
    for (double& p : b0) p /= free_cells;
  }
  builder.set_initial_belief(std::move(b0));
  return {builder.build(), layout};
}

mdp::GridworldMap wall_sensing_maze_map() {
  return mdp::parse_gridworld_map(R"(; A maze whose wall patterns repeat, for wall sensing
name wall-sensing maze
gamma 0.95
goal_reward 1
grid
S..#...
.#...#.
.#####.
...G...
##.#.##
)",
                                  "wall-sensing maze");
}

GridworldPomdp wall_sensing_maze(const GridworldPomdpOptions& options) {
  return make_gridworld_pomdp(mdp::build_gridworld(wall_sensing_maze_map()), options);
}

GridworldPomdp dyna_maze_pomdp(const GridworldPomdpOptions& options) {
  return make_gridworld_pomdp(mdp::dyna_maze(), options);
}

}  // namespace rl::pomdp
