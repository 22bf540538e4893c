#include "pomdp/heaven_hell.hpp"

#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

namespace {

constexpr int kRows = 4;
constexpr int kCols = 5;
// The free cells in state order.
constexpr std::array<std::array<int, 2>, kHeavenHellCells> kCells = {
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {2, 2}, {3, 2}}};
constexpr int kStartIndex = 4;
constexpr int kPriestIndex = 5;

int cell_index_at(int row, int col) {
  for (int i = 0; i < kHeavenHellCells; ++i) {
    if (kCells[static_cast<std::size_t>(i)][0] == row &&
        kCells[static_cast<std::size_t>(i)][1] == col)
      return i;
  }
  return -1;
}

std::string number(double x) {
  return fmt::format("{}", x);
}

}  // namespace

void validate(const HeavenHellOptions& o) {
  if (!std::isfinite(o.heaven_reward)) {
    throw_invalid_option("HeavenHellOptions.heaven_reward", number(o.heaven_reward),
                         "a finite number > hell_reward");
  }
  if (!std::isfinite(o.hell_reward) || !(o.hell_reward < o.heaven_reward)) {
    throw_invalid_option("HeavenHellOptions.hell_reward", number(o.hell_reward),
                         fmt::format("a finite number < heaven_reward ({})", o.heaven_reward));
  }
  if (!(o.sense_cost > 0.0) || !std::isfinite(o.sense_cost)) {
    throw_invalid_option("HeavenHellOptions.sense_cost", number(o.sense_cost),
                         "a finite number > 0");
  }
  if (!(o.priest_accuracy >= 0.5 && o.priest_accuracy <= 1.0)) {
    throw_invalid_option("HeavenHellOptions.priest_accuracy", number(o.priest_accuracy),
                         "[0.5, 1]");
  }
  if (!(o.gamma >= 0.0 && o.gamma < 1.0)) {
    throw_invalid_option("HeavenHellOptions.gamma", number(o.gamma), "[0, 1)");
  }
}

HeavenHell heaven_hell(const HeavenHellOptions& options) {
  validate(options);
  const int num_states = 2 * kHeavenHellCells + 1;
  PomdpBuilder b(num_states, 5, 4);
  b.set_name("heaven and hell (Bonet & Geffner 1998)").set_gamma(options.gamma);
  const char* action_names[5] = {"up", "down", "left", "right", "sense"};
  for (Action a = 0; a < 5; ++a) b.set_action_name(a, action_names[a]);
  b.set_observation_name(kHeavenHellNone, "none")
      .set_observation_name(kHeavenHellSaysLeft, "heaven-left")
      .set_observation_name(kHeavenHellSaysRight, "heaven-right")
      .set_observation_name(kHeavenHellSeesDone, "done");

  HeavenHellLayout layout;
  layout.grid = mdp::GridLayout(kRows, kCols);
  layout.grid.cell_state.assign(kRows * kCols, -1);
  layout.grid.wall.assign(kRows * kCols, true);
  layout.grid.cell_label.assign(kRows * kCols, "");
  for (const auto& rc : kCells)
    layout.grid.wall[static_cast<std::size_t>(rc[0] * kCols + rc[1])] = false;
  layout.left_exit_cell = 0;
  layout.right_exit_cell = kCols - 1;
  layout.grid.wall[0] = false;
  layout.grid.wall[kCols - 1] = false;
  layout.grid.cell_label[0] = "?";
  layout.grid.cell_label[kCols - 1] = "?";
  const auto cell_of = [](int i) {
    return kCells[static_cast<std::size_t>(i)][0] * kCols + kCells[static_cast<std::size_t>(i)][1];
  };
  layout.start_cell = cell_of(kStartIndex);
  layout.priest_cell = cell_of(kPriestIndex);
  layout.grid.cell_label[static_cast<std::size_t>(layout.start_cell)] = "S";
  layout.grid.cell_label[static_cast<std::size_t>(layout.priest_cell)] = "P";
  // The grid's one-state-per-cell map shows the heaven-left states; state_cell has them all.
  layout.state_cell.assign(static_cast<std::size_t>(num_states), -1);
  layout.heaven_side.assign(static_cast<std::size_t>(num_states), -1);
  layout.grid.state_cell.assign(static_cast<std::size_t>(num_states), -1);
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < kHeavenHellCells; ++i) {
      const State s = side * kHeavenHellCells + i;
      layout.state_cell[static_cast<std::size_t>(s)] = cell_of(i);
      layout.heaven_side[static_cast<std::size_t>(s)] = side;
      layout.grid.state_cell[static_cast<std::size_t>(s)] = cell_of(i);
      if (side == 0) layout.grid.cell_state[static_cast<std::size_t>(cell_of(i))] = s;
    }
  }

  const int moves[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};  // up down left right
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < kHeavenHellCells; ++i) {
      const State s = side * kHeavenHellCells + i;
      const int row = kCells[static_cast<std::size_t>(i)][0];
      const int col = kCells[static_cast<std::size_t>(i)][1];
      b.set_state_name(s, fmt::format("({},{}) {}", row, col, side == 0 ? "L" : "R"));
      for (Action a = 0; a < 4; ++a) {
        const int r = row + moves[a][0];
        const int c = col + moves[a][1];
        if (r == 0 && (c == 0 || c == kCols - 1)) {
          const bool heaven = (c == 0) == (side == 0);
          b.set_transition(s, a, kHeavenHellDone, 1.0);
          b.set_reward(s, a, heaven ? options.heaven_reward : options.hell_reward);
          continue;
        }
        const int j = cell_index_at(r, c);  // −1: a wall or off the grid, the agent stays
        b.set_transition(s, a, j < 0 ? s : side * kHeavenHellCells + j, 1.0);
      }
      b.set_transition(s, kHeavenHellSense, s, 1.0);
      b.set_reward(s, kHeavenHellSense, -options.sense_cost);
      // What is seen in s (as the state moved to): the priest answers `sense` in his cell.
      for (Action a = 0; a < 5; ++a) {
        if (a == kHeavenHellSense && i == kPriestIndex) {
          const Observation truth = side == 0 ? kHeavenHellSaysLeft : kHeavenHellSaysRight;
          const Observation lie = side == 0 ? kHeavenHellSaysRight : kHeavenHellSaysLeft;
          b.set_observation(a, s, truth, options.priest_accuracy);
          if (options.priest_accuracy < 1.0) {
            b.set_observation(a, s, lie, 1.0 - options.priest_accuracy);
          }
        } else {
          b.set_observation(a, s, kHeavenHellNone, 1.0);
        }
      }
    }
  }
  b.set_state_name(kHeavenHellDone, "done");
  for (Action a = 0; a < 5; ++a) {
    b.set_transition(kHeavenHellDone, a, kHeavenHellDone, 1.0);
    b.set_observation(a, kHeavenHellDone, kHeavenHellSeesDone, 1.0);
  }

  std::vector<double> b0(static_cast<std::size_t>(num_states), 0.0);
  b0[kStartIndex] = 0.5;
  b0[kHeavenHellCells + kStartIndex] = 0.5;
  b.set_initial_belief(std::move(b0));
  return {b.build(), std::move(layout)};
}

}  // namespace rl::pomdp
