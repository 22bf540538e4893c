#include "mdp/gridworlds.hpp"

#include <string>
#include <utility>

#include <fmt/format.h>

#include "mdp/errors.hpp"

namespace rl::mdp {

// The maps below are also in maps/*.txt (the tests check that both build the same model).

GridworldMap sutton_barto_gridworld_3_5_map() {
  return parse_gridworld_map(R"(; Sutton & Barto, Example 3.5 (Figure 3.2)
name gridworld (S&B Example 3.5)
gamma 0.9
continuing
uniform_start
off_grid_reward -1
teleport A a 10   ; from A every action gives +10 and moves to A'
teleport B b 5    ; from B every action gives +5 and moves to B'
grid
.A.B.
.....
...b.
.....
.a...
)",
                             "sutton_barto_gridworld_3_5");
}

FiniteMdp sutton_barto_gridworld_3_5() {
  return build_gridworld(sutton_barto_gridworld_3_5_map());
}

GridworldMap small_gridworld_4_1_map() {
  return parse_gridworld_map(
      R"(; Sutton & Barto, Example 4.1 (Figure 4.1): the two G are the terminal corners
name small gridworld (S&B Example 4.1)
step_reward -1
uniform_start
grid
G...
....
....
...G
)",
      "small_gridworld_4_1");
}

FiniteMdp small_gridworld_4_1() {
  return build_gridworld(small_gridworld_4_1_map());
}

GridworldMap windy_gridworld_map(WindyOptions options) {
  std::string actions = options.king_moves ? "king" : "4";
  if (options.stay) actions += "+stay";
  std::string name = "windy gridworld (S&B Example 6.5";
  if (options.king_moves) name += ", king's moves";
  if (options.stay) name += ", stay";
  if (options.stochastic_wind) name += ", stochastic wind";
  name += ")";
  const std::string text =
      fmt::format(R"(; Sutton & Barto, Example 6.5 (Exercises 6.9 and 6.10 for the options)
name {}
step_reward -1
actions {}
wind_columns 0 0 0 1 1 1 2 2 1 0
{}
grid
..........
..........
..........
S......G..
..........
..........
..........
)",
                  name, actions, options.stochastic_wind ? "stochastic_wind" : "");
  return parse_gridworld_map(text, "windy_gridworld");
}

FiniteMdp windy_gridworld(WindyOptions options) {
  return build_gridworld(windy_gridworld_map(options));
}

GridworldMap cliff_walking_map() {
  return parse_gridworld_map(R"(; Sutton & Barto, Example 6.6 (Gymnasium CliffWalking-v0)
name cliff walking (S&B Example 6.6)
step_reward -1
cliff_reward -100   ; and back to S, the episode goes on
grid
............
............
............
SCCCCCCCCCCG
)",
                             "cliff_walking");
}

FiniteMdp cliff_walking() {
  return build_gridworld(cliff_walking_map());
}

int frozen_lake_time_limit(FrozenLakeOptions options) {
  if (options.size == 4) return kFrozenLake4x4TimeLimit;
  if (options.size == 8) return kFrozenLake8x8TimeLimit;
  throw InvalidOption(
      fmt::format("FrozenLakeOptions::size = {}: allowed sizes are 4 and 8", options.size));
}

GridworldMap frozen_lake_map(FrozenLakeOptions options) {
  const int limit = frozen_lake_time_limit(options);  // validates the size
  const char* grid4 = R"(SFFF
FHFH
FFFH
HFFG
)";
  const char* grid8 = R"(SFFFFFFF
FFFFFFFF
FFFHFFFF
FFFFFHFF
FFFHFFFF
FHHFFFHF
FHFFHFHF
FFFHFFFG
)";
  const std::string text =
      fmt::format(R"(; Gymnasium FrozenLake-v1 ({}x{}{})
name FrozenLake {}x{}{}
actions left down right up   ; Gymnasium's order: LEFT=0 DOWN=1 RIGHT=2 UP=3
slip {}
goal_reward 1
time_limit {}
grid
{})",
                  options.size, options.size, options.slippery ? ", slippery" : "", options.size,
                  options.size, options.slippery ? "" : " (not slippery)",
                  options.slippery ? "2/3" : "0", limit, options.size == 4 ? grid4 : grid8);
  return parse_gridworld_map(text, "frozen_lake");
}

FiniteMdp frozen_lake(FrozenLakeOptions options) {
  return build_gridworld(frozen_lake_map(options));
}

GridworldMap dyna_maze_map(DynaMazeVariant variant) {
  switch (variant) {
    case DynaMazeVariant::standard:
      return parse_gridworld_map(R"(; Sutton & Barto, Example 8.1 (Figure 8.2)
name Dyna maze (S&B Example 8.1)
gamma 0.95
goal_reward 1
grid
.......#G
..#....#.
S.#....#.
..#......
.....#...
.........
)",
                                 "dyna_maze");
    case DynaMazeVariant::blocking_before:
    case DynaMazeVariant::blocking_after:
    case DynaMazeVariant::shortcut_before:
    case DynaMazeVariant::shortcut_after:
      break;
  }
  const bool blocking =
      variant == DynaMazeVariant::blocking_before || variant == DynaMazeVariant::blocking_after;
  const bool before =
      variant == DynaMazeVariant::blocking_before || variant == DynaMazeVariant::shortcut_before;
  // Row 3: blocking 0..7 then 1..8; shortcut 1..8 then 1..7 (S&B Figures 8.4 and 8.5).
  const char* wall_row =
      blocking ? (before ? "########." : ".########") : (before ? ".########" : ".#######.");
  const std::string name =
      fmt::format("{} maze, {} (S&B Example {})", blocking ? "blocking" : "shortcut",
                  before ? "before the change" : "after the change", blocking ? "8.2" : "8.3");
  const std::string text = fmt::format(
      R"(; Sutton & Barto, {}
name {}
gamma 0.95
goal_reward 1
wall_states   ; every cell is a state, so "before" and "after" share state numbers
grid
........G
.........
.........
{}
.........
...S.....
)",
      blocking ? "Example 8.2 (Figure 8.4)" : "Example 8.3 (Figure 8.5)", name, wall_row);
  return parse_gridworld_map(text, "dyna_maze");
}

FiniteMdp dyna_maze(DynaMazeVariant variant) {
  return build_gridworld(dyna_maze_map(variant));
}

FiniteMdp open_gridworld(int n) {
  if (n < 2 || n > 2048) {
    throw InvalidOption(fmt::format("open_gridworld: n = {} is outside [2, 2048]", n));
  }
  const int num_states = n * n;
  const int goal = num_states - 1;
  MdpBuilder builder(num_states, 4);
  builder.set_name(fmt::format("open gridworld {}x{}", n, n)).set_gamma(1.0);
  const Move moves[4] = {Move::up, Move::down, Move::left, Move::right};
  for (int a = 0; a < 4; ++a) builder.set_action_name(a, move_name(moves[a]));

  GridLayout layout;
  layout.rows = n;
  layout.cols = n;
  layout.cell_state.resize(static_cast<std::size_t>(num_states));
  layout.state_cell.resize(static_cast<std::size_t>(num_states));
  layout.wall.assign(static_cast<std::size_t>(num_states), false);
  layout.cell_label.assign(static_cast<std::size_t>(num_states), std::string());
  layout.cell_label[0] = "S";
  layout.cell_label[static_cast<std::size_t>(goal)] = "G";

  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const State s = r * n + c;
      layout.cell_state[s] = s;
      layout.state_cell[s] = s;
      builder.set_state_name(s, fmt::format("({},{})", r, c));
      if (s == goal) continue;
      for (int a = 0; a < 4; ++a) {
        const MoveDelta d = move_delta(moves[a]);
        const int tr = r + d.drow;
        const int tc = c + d.dcol;
        const bool inside = tr >= 0 && tr < n && tc >= 0 && tc < n;
        builder.add_transition(s, a, 1.0, inside ? tr * n + tc : s, -1.0);
      }
    }
  }
  builder.set_terminal(goal).set_start(0).set_grid(std::move(layout));
  return std::move(builder).build();  // moves the names and the grid into the model
}

}  // namespace rl::mdp
