#include "mdp/gridworlds.hpp"

#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mdp/catalogue.hpp"
#include "mdp/embedded_maps.hpp"

namespace rl::mdp {

// Each map is the file of the same name in maps/ (compiled in: embedded_maps.hpp); the options
// of the windy gridworld, FrozenLake and the changing mazes are applied to the parsed map.

namespace {
GridworldMap map_file(const char* file) {
  return parse_gridworld_map(embedded_map(file), file);
}
}  // namespace

GridworldMap sutton_barto_gridworld_3_5_map() {
  return map_file("sutton_barto_3_5.txt");
}

FiniteMdp sutton_barto_gridworld_3_5() {
  return build_gridworld(sutton_barto_gridworld_3_5_map());
}

GridworldMap small_gridworld_4_1_map() {
  return map_file("small_gridworld_4_1.txt");
}

FiniteMdp small_gridworld_4_1() {
  return build_gridworld(small_gridworld_4_1_map());
}

GridworldMap windy_gridworld_map(WindyOptions options) {
  GridworldMap map = map_file("windy_gridworld.txt");
  if (options.king_moves) {  // Exercise 6.9: the 4 diagonal moves after up down left right
    map.actions.insert(map.actions.end(),
                       {Move::up_left, Move::up_right, Move::down_left, Move::down_right});
  }
  if (options.stay) map.actions.push_back(Move::stay);
  map.stochastic_wind = options.stochastic_wind;  // Exercise 6.10
  map.name = "windy gridworld (S&B Example 6.5";
  if (options.king_moves) map.name += ", king's moves";
  if (options.stay) map.name += ", stay";
  if (options.stochastic_wind) map.name += ", stochastic wind";
  map.name += ")";
  return map;
}

FiniteMdp windy_gridworld(WindyOptions options) {
  return build_gridworld(windy_gridworld_map(options));
}

GridworldMap cliff_walking_map() {
  return map_file("cliff_walking.txt");
}

FiniteMdp cliff_walking() {
  return build_gridworld(cliff_walking_map());
}

int frozen_lake_time_limit(FrozenLakeOptions options) {
  if (options.size == 4) return kFrozenLake4x4TimeLimit;
  if (options.size == 8) return kFrozenLake8x8TimeLimit;
  throw InvalidOption(fmt::format("FrozenLakeOptions.size = {}: allowed: 4 or 8", options.size));
}

GridworldMap frozen_lake_map(FrozenLakeOptions options) {
  frozen_lake_time_limit(options);  // validates the size
  GridworldMap map = map_file(options.size == 4 ? "frozen_lake_4x4.txt" : "frozen_lake_8x8.txt");
  if (!options.slippery) {
    map.slip = 0.0;
    map.name += " (not slippery)";
  }
  return map;
}

FiniteMdp frozen_lake(FrozenLakeOptions options) {
  return build_gridworld(frozen_lake_map(options));
}

GridworldMap dyna_maze_map(DynaMazeVariant variant) {
  switch (variant) {
    case DynaMazeVariant::standard:
      return map_file("dyna_maze.txt");
    case DynaMazeVariant::blocking_before:
      return map_file("blocking_maze.txt");
    case DynaMazeVariant::shortcut_before:
      return map_file("shortcut_maze.txt");
    case DynaMazeVariant::blocking_after: {
      // S&B Figure 8.4: the wall on row 3 moves from columns 0..7 to 1..8.
      GridworldMap map = map_file("blocking_maze.txt");
      map.grid[3] = ".########";
      map.name = "blocking maze, after the change (S&B Example 8.2)";
      return map;
    }
    case DynaMazeVariant::shortcut_after: {
      // S&B Figure 8.5: the wall on row 3 shrinks from columns 1..8 to 1..7.
      GridworldMap map = map_file("shortcut_maze.txt");
      map.grid[3] = ".#######.";
      map.name = "shortcut maze, after the change (S&B Example 8.3)";
      return map;
    }
  }
  throw InvalidOption(
      fmt::format("DynaMazeVariant = {}: allowed: 0 to 4", static_cast<int>(variant)));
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

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar_gridworld_3_5{
    {.name = "gridworld-3.5",
     .description = "S&B Ex. 3.5: 5x5, A->A' +10, B->B' +5",
     .build = [] { return sutton_barto_gridworld_3_5(); },
     .large = false,
     .order = 10}};
const ProblemRegistrar registrar_gridworld_4_1{{.name = "gridworld-4.1",
                                                .description = "S&B Ex. 4.1: 4x4, -1 a move",
                                                .build = [] { return small_gridworld_4_1(); },
                                                .large = false,
                                                .order = 20}};
const ProblemRegistrar registrar_windy{{.name = "windy",
                                        .description = "S&B Ex. 6.5: windy 7x10",
                                        .build = [] { return windy_gridworld(); },
                                        .large = false,
                                        .order = 70}};
const ProblemRegistrar registrar_windy_king{
    {.name = "windy-king",
     .description = "S&B Exer. 6.9: king's moves",
     .build =
         [] {
           return windy_gridworld({.king_moves = true, .stay = false, .stochastic_wind = false});
         },
     .large = false,
     .order = 80}};
const ProblemRegistrar registrar_windy_stochastic{
    {.name = "windy-stochastic",
     .description = "S&B Exer. 6.10: stochastic wind",
     .build =
         [] {
           return windy_gridworld({.king_moves = true, .stay = false, .stochastic_wind = true});
         },
     .large = false,
     .order = 90}};
const ProblemRegistrar registrar_cliff{{.name = "cliff",
                                        .description = "S&B Ex. 6.6: cliff walking 4x12",
                                        .build = [] { return cliff_walking(); },
                                        .large = false,
                                        .order = 100}};
const ProblemRegistrar registrar_frozenlake_4x4{
    {.name = "frozenlake-4x4",
     .description = "Gymnasium FrozenLake-v1, slippery",
     .build = [] { return frozen_lake({.size = 4, .slippery = true}); },
     .large = false,
     .order = 130}};
const ProblemRegistrar registrar_frozenlake_8x8{
    {.name = "frozenlake-8x8",
     .description = "Gymnasium FrozenLake-v1 8x8",
     .build = [] { return frozen_lake({.size = 8, .slippery = true}); },
     .large = false,
     .order = 140}};
const ProblemRegistrar registrar_dyna_maze{{.name = "dyna-maze",
                                            .description = "S&B Ex. 8.1: Dyna maze 6x9",
                                            .build = [] { return dyna_maze(); },
                                            .large = false,
                                            .order = 160}};
}  // namespace

}  // namespace rl::mdp
