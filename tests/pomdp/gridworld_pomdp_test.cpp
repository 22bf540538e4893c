#include "pomdp/gridworld_pomdp.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/gridworlds.hpp"
#include "pomdp/belief.hpp"

namespace rl::pomdp {
namespace {

State state_at(const mdp::GridLayout& layout, int row, int col) {
  return layout.cell_state[static_cast<std::size_t>(layout.cell(row, col))];
}

// (1−ε)^k ε^(4−k) for k bits of o that match `pattern`, counted by hand per bit.
double by_hand(int pattern, int o, double eps) {
  double z = 1.0;
  for (int bit : {kWallNorth, kWallEast, kWallSouth, kWallWest}) {
    z *= ((pattern & bit) == (o & bit)) ? 1.0 - eps : eps;
  }
  return z;
}

TEST(GridworldPomdp, ObservationRowsOfHandPickedMazeCellsMatchTheSensorModel) {
  const double eps = 0.1;
  const GridworldPomdp maze = wall_sensing_maze({.sensor_noise = eps});
  const FinitePomdp& p = maze.pomdp;
  ASSERT_EQ(p.num_states(), 22);
  ASSERT_EQ(p.num_observations(), 17);
  // The wall patterns read off the map by hand (bits N=1, E=2, S=4, W=8):
  struct Cell {
    int row, col, pattern;
  };
  const Cell cells[] = {
      {0, 0, kWallNorth | kWallWest},              // the top-left corner "N--W"
      {0, 1, kWallNorth | kWallSouth},             // a corridor "N-S-"
      {1, 0, kWallEast | kWallWest},               // a vertical corridor "-E-W"
      {3, 2, kWallNorth},                          // left of the goal "N---"
      {4, 2, kWallEast | kWallSouth | kWallWest},  // a dead end "-ESW"
  };
  for (const Cell& c : cells) {
    const State s = state_at(maze.layout, c.row, c.col);
    ASSERT_GE(s, 0);
    EXPECT_EQ(wall_pattern(maze.layout, c.row, c.col), c.pattern) << c.row << "," << c.col;
    for (Action a = 0; a < p.num_actions(); ++a) {
      for (Observation o = 0; o < 16; ++o) {
        EXPECT_NEAR(p.observation(a, s, o), by_hand(c.pattern, o, eps), 1e-15)
            << "cell (" << c.row << "," << c.col << "), o = " << wall_pattern_name(o);
      }
      EXPECT_EQ(p.observation(a, s, kTerminalObservation), 0.0);
    }
  }
  // The exact reading of a dead end: 0.9^4; one bit wrong: 0.9^3 · 0.1; all wrong: 0.1^4.
  const State dead_end = state_at(maze.layout, 4, 2);
  EXPECT_NEAR(p.observation(0, dead_end, 14), 0.6561, 1e-15);
  EXPECT_NEAR(p.observation(0, dead_end, 15), 0.0729, 1e-15);
  EXPECT_NEAR(p.observation(0, dead_end, 1), 0.0001, 1e-15);
  // The goal: "terminal" without noise, absorbing, reward 0.
  const State goal = state_at(maze.layout, 3, 3);
  for (Action a = 0; a < p.num_actions(); ++a) {
    EXPECT_EQ(p.observation(a, goal, kTerminalObservation), 1.0);
    EXPECT_EQ(p.transition(goal, a, goal), 1.0);
    EXPECT_EQ(p.reward(goal, a), 0.0);
  }
  EXPECT_EQ(wall_pattern_name(5), "N-S-");
  EXPECT_EQ(wall_pattern_name(0), "----");
  EXPECT_EQ(wall_pattern_name(kTerminalObservation), "terminal");
}

TEST(GridworldPomdp, EveryFreeCellPatternOfTheMazeRepeats) {
  const GridworldPomdp maze = wall_sensing_maze();
  int count[16] = {};
  for (State s = 0; s < maze.pomdp.num_states(); ++s) {
    const int cell = maze.layout.state_cell[static_cast<std::size_t>(s)];
    if (maze.layout.cell_label[static_cast<std::size_t>(cell)] == "G") continue;
    ++count[wall_pattern(maze.layout, maze.layout.row_of(cell), maze.layout.col_of(cell))];
  }
  for (int pattern = 0; pattern < 16; ++pattern) {
    EXPECT_NE(count[pattern], 1) << wall_pattern_name(pattern);
  }
  EXPECT_EQ(count[kWallNorth | kWallSouth], 5);
  EXPECT_EQ(count[kWallEast | kWallWest], 4);
}

TEST(GridworldPomdp, TransitionsAndRewardsAreTheMdpsAndTerminalsBecomeAbsorbing) {
  for (const mdp::FiniteMdp& m :
       {mdp::dyna_maze(), mdp::build_gridworld(wall_sensing_maze_map()), mdp::frozen_lake()}) {
    const GridworldPomdp g = make_gridworld_pomdp(m, {.sensor_noise = 0.2});
    const FinitePomdp& p = g.pomdp;
    ASSERT_EQ(p.num_states(), m.num_states()) << m.name();
    ASSERT_EQ(p.num_actions(), m.num_actions());
    EXPECT_EQ(p.gamma(), m.gamma());
    for (State s = 0; s < m.num_states(); ++s) {
      for (Action a = 0; a < m.num_actions(); ++a) {
        Eigen::VectorXd row = Eigen::VectorXd::Zero(m.num_states());
        double r = 0.0;
        if (m.is_terminal(s)) {
          row(s) = 1.0;
        } else {
          for (const mdp::Outcome& o : m.outcomes(s, a)) {
            row(o.next) += o.prob;
            r += o.prob * o.reward;
          }
        }
        for (State t = 0; t < m.num_states(); ++t) {
          EXPECT_NEAR(p.transition(s, a, t), row(t), 1e-15) << m.name() << " s=" << s;
        }
        EXPECT_NEAR(p.reward(s, a), r, 1e-12);
      }
    }
  }
}

TEST(GridworldPomdp, InitialBeliefIsUniformOverFreeCellsOrTheMapStart) {
  const GridworldPomdp dyna = dyna_maze_pomdp();
  ASSERT_EQ(dyna.pomdp.num_states(), 47);
  const mdp::FiniteMdp m = mdp::dyna_maze();
  for (State s = 0; s < 47; ++s) {
    EXPECT_NEAR(dyna.pomdp.initial_belief()(s), m.is_terminal(s) ? 0.0 : 1.0 / 46.0, 1e-15);
  }
  const GridworldPomdp started = dyna_maze_pomdp({.start = GridworldPomdpStart::mdp_start});
  const State start = state_at(started.layout, 2, 0);
  EXPECT_EQ(started.pomdp.initial_belief()(start), 1.0);
  // The cliff cells are never occupied, so they are not free: 48 − 10 cliff − goal = 37.
  const GridworldPomdp cliff = make_gridworld_pomdp(mdp::cliff_walking());
  int support = 0;
  for (State s = 0; s < cliff.pomdp.num_states(); ++s) {
    if (cliff.pomdp.initial_belief()(s) > 0.0) ++support;
  }
  EXPECT_EQ(support, 37);
}

TEST(GridworldPomdp, OneReadingInTheMazeLeavesTheBeliefOnEveryCellOfThatPattern) {
  const GridworldPomdp maze = wall_sensing_maze({.sensor_noise = 0.0});
  const FinitePomdp& p = maze.pomdp;
  // From the uniform belief, moving up and reading "N-S-" (no noise): the agent is in one of the
  // five corridor cells "N-S-", each reached by "up" only from itself (a wall above it and one
  // below), so the belief is uniform over them.
  const BeliefUpdate u = update_belief(p, p.initial_belief(), 0, kWallNorth | kWallSouth);
  const Eigen::VectorXd cells = belief_over_cells(maze.layout, u.belief);
  int nonzero = 0;
  for (int c = 0; c < 35; ++c) {
    if (cells(c) > 0.0) {
      ++nonzero;
      EXPECT_EQ(wall_pattern(maze.layout, c / 7, c % 7), kWallNorth | kWallSouth);
    }
  }
  EXPECT_EQ(nonzero, 5);
  for (const auto& [row, col] : {std::pair{0, 1}, {0, 5}, {1, 3}, {3, 1}, {3, 5}}) {
    EXPECT_NEAR(cells(row * 7 + col), 0.2, 1e-12);
  }
}

TEST(GridworldPomdp, BadOptionsThrowNamingTheOptionAndItsRange) {
  using ::testing::HasSubstr;
  try {
    wall_sensing_maze({.sensor_noise = 0.7});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(), HasSubstr("GridworldPomdpOptions.sensor_noise = 0.7: allowed: [0, 0.5]"));
  }
  try {
    wall_sensing_maze({.sensor_noise = 0.1, .gamma = 1.5});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(), HasSubstr("GridworldPomdpOptions.gamma = 1.5: allowed: [0, 1]"));
  }
  EXPECT_THROW(wall_sensing_maze({.sensor_noise = std::nan("")}), InvalidOption);
  // An MDP that is not drawn on a grid has no walls to sense.
  mdp::MdpBuilder b(1, 1);
  b.add_transition(0, 0, 1.0, 0, -1.0);
  try {
    make_gridworld_pomdp(b.build());
    FAIL() << "no exception";
  } catch (const InvalidModel& e) {
    EXPECT_THAT(e.what(), HasSubstr("has no GridLayout"));
  }
}

}  // namespace
}  // namespace rl::pomdp
