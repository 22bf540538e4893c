// Checks of exercise 04: your map text goes through the toolkit's parser, then its structure is
// checked cell by cell, then value iteration on it must give the numbers Russell & Norvig publish.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "exercises/04-map-file/aima_4x3.hpp"
#include "exercises/04-map-file/map_file.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gridworld_map.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::exercises {
namespace {

namespace aima = aima_4x3;

// Your map, parsed by rl::mdp::parse_gridworld_map. A parse error fails the check with the
// parser's message, "russell_norvig_4x3_map:LINE:COLUMN: what is wrong"; lines count the lines of
// the text you return, from 1.
std::optional<mdp::GridworldMap> parsed_map() {
  const std::string text = russell_norvig_4x3_map();
  try {
    return mdp::parse_gridworld_map(text, "russell_norvig_4x3_map");
  } catch (const ParseError& e) {
    ADD_FAILURE() << "your map does not parse:\n  " << e.what()
                  << hint(
                         "the parser names the line and column of the text you return (line 1 "
                         "is its first line); docs/map-format.md lists the cells and directives");
    return std::nullopt;
  }
}

// The state drawn at (row, col), or -1.
State state_at(const mdp::FiniteMdp& m, int row, int col) {
  const std::string name = "(" + std::to_string(row) + "," + std::to_string(col) + ")";
  for (State s = 0; s < m.num_states(); ++s) {
    if (m.state_name(s) == name) return s;
  }
  return -1;
}

// P(next = (row, col) with reward r | s, a) in the built model.
double prob_to(const mdp::FiniteMdp& m, State s, const std::string& action, int row, int col,
               double reward) {
  for (const Action a : m.legal_actions(s)) {
    if (m.action_name(a) != action) continue;
    double p = 0.0;
    for (const mdp::Outcome& o : m.outcomes(s, a)) {
      if (o.next == state_at(m, row, col) && std::abs(o.reward - reward) < 1e-12) p += o.prob;
    }
    return p;
  }
  return -1.0;  // no such action
}

TEST(MapFile, ParsesWithTheToolkitsParser) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  for (const std::string& warning : mdp::validate_gridworld(*map)) {
    ADD_FAILURE() << "validate_gridworld: " << warning
                  << hint(
                         "the map parses, but the toolkit thinks it is probably not what you "
                         "meant");
  }
}

TEST(MapFile, HasFourColumnsThreeRowsAndFourMoves) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  ASSERT_EQ(map->rows(), 3) << hint("the 4×3 world has 3 rows (one grid line each)");
  ASSERT_EQ(map->cols(), 4) << hint("the 4×3 world has 4 columns");
  const mdp::FiniteMdp m = mdp::build_gridworld(*map);
  EXPECT_EQ(m.num_states(), 11) << hint("12 cells minus one wall: 11 states");
  ASSERT_EQ(m.num_actions(), 4) << hint("four actions: up, down, left, right (the default)");
  for (Action a = 0; a < 4; ++a) {
    EXPECT_EQ(m.action_name(a), (std::vector<std::string>{"up", "down", "left",
                                                          "right"})[static_cast<std::size_t>(a)])
        << hint("keep the default action order: leave out `actions` or write `actions 4`");
  }
}

TEST(MapFile, HasOneWallInTheMiddleRow) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  ASSERT_EQ(map->rows(), 3) << hint("the 4×3 world has 3 rows");
  ASSERT_EQ(map->cols(), 4) << hint("the 4×3 world has 4 columns");
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      const bool wall = map->grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] == '#';
      EXPECT_EQ(wall, r == 1 && c == 1)
          << "cell (" << r << "," << c << ")"
          << hint(
                 "the only wall is in the second column of the middle row: row 1, column 1 "
                 "(rows and columns count from 0, row 0 at the top)");
    }
  }
}

TEST(MapFile, StartsInTheBottomLeftCorner) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  EXPECT_FALSE(map->uniform_start) << hint("the 4×3 world has one start cell, S");
  const mdp::FiniteMdp m = mdp::build_gridworld(*map);
  const State start = state_at(m, 2, 0);
  ASSERT_GE(start, 0) << hint("cell (2,0), bottom left, must be a state");
  EXPECT_DOUBLE_EQ(m.start_distribution()[start], 1.0)
      << hint("the start S is the bottom-left cell: row 2 (the last grid line), column 0");
}

TEST(MapFile, HasTheTwoTerminalsInTheRightColumn) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  const mdp::FiniteMdp m = mdp::build_gridworld(*map);
  for (State s = 0; s < m.num_states(); ++s) {
    const bool expected = s == state_at(m, 0, 3) || s == state_at(m, 1, 3);
    EXPECT_EQ(m.is_terminal(s), expected)
        << "state " << m.state_name(s)
        << hint(
               "exactly two cells end the episode: the +1 at (0,3), top right, and the −1 at "
               "(1,3) below it. G and H are the terminal cells of the format");
  }
}

TEST(MapFile, HasTheRewardsAndTheDiscountOfTheBook) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  EXPECT_DOUBLE_EQ(map->gamma, 1.0) << hint("the 4×3 world is not discounted: gamma 1");
  EXPECT_FALSE(map->continuing) << hint("the episode ends in a terminal cell: not `continuing`");
  const mdp::FiniteMdp m = mdp::build_gridworld(*map);
  const State above_plus = state_at(m, 1, 2);  // (1,2): up leads to (0,2), right to the −1
  const State left_of_plus = state_at(m, 0, 2);
  ASSERT_GE(above_plus, 0) << hint("cell (1,2) must be a state");
  ASSERT_GE(left_of_plus, 0) << hint("cell (0,2) must be a state");
  EXPECT_GT(prob_to(m, left_of_plus, "right", 0, 3, 1.0), 0.0)
      << hint("entering the top-right terminal (0,3) earns +1 (goal_reward 1 for a G)");
  EXPECT_GT(prob_to(m, above_plus, "right", 1, 3, -1.0), 0.0)
      << hint("entering the terminal (1,3) earns −1 (hole_reward -1 for an H)");
  EXPECT_GT(prob_to(m, above_plus, "up", 0, 2, -0.04), 0.0)
      << hint("every move into a non-terminal cell earns −0.04: step_reward -0.04");
  EXPECT_GT(prob_to(m, left_of_plus, "up", 0, 2, -0.04), 0.0) << hint(
      "a move off the grid stays put and earns −0.04 too (off_grid_reward follows "
      "step_reward unless you set it)");
}

TEST(MapFile, SlipsAtRightAnglesWithProbabilityPointOneEachWay) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  const mdp::FiniteMdp m = mdp::build_gridworld(*map);
  // From the start (2,0), up: (1,0) with 0.8; right to (2,1) with 0.1; left is off the grid and
  // stays in (2,0) with 0.1.
  const State start = state_at(m, 2, 0);
  ASSERT_GE(start, 0) << hint("cell (2,0) must be a state");
  EXPECT_NEAR(prob_to(m, start, "up", 1, 0, -0.04), 0.8, 1e-12) << hint(
      "the intended move has probability 0.8. `slip P` moves at right angles with P in "
      "all, P/2 each way: 0.1 each way is slip 0.2");
  EXPECT_NEAR(prob_to(m, start, "up", 2, 1, -0.04), 0.1, 1e-12)
      << hint("a right angle to up is right: 0.1");
  EXPECT_NEAR(prob_to(m, start, "up", 2, 0, -0.04), 0.1, 1e-12)
      << hint("the other right angle is left, off the grid: the agent stays, with 0.1");
  // From (1,0), right runs into the wall and stays with 0.8; up and down 0.1 each.
  const State beside_wall = state_at(m, 1, 0);
  ASSERT_GE(beside_wall, 0) << hint("cell (1,0) must be a state");
  EXPECT_NEAR(prob_to(m, beside_wall, "right", 1, 0, -0.04), 0.8, 1e-12)
      << hint("a move into the wall leaves the agent where it was, and costs −0.04");
  EXPECT_NEAR(prob_to(m, beside_wall, "right", 0, 0, -0.04), 0.1, 1e-12)
      << hint("right slips up to (0,0) with 0.1");
}

TEST(MapFile, ValueIterationGivesTheBooksUtilities) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  const mdp::FiniteMdp m = mdp::build_gridworld(*map);
  const tabular::ValueIterationResult vi =
      tabular::value_iteration(m, {.gamma = m.gamma(), .theta = 1e-12});
  ASSERT_TRUE(vi.converged) << hint("value iteration did not converge on your map");
  // AIMA Figure 17.3, to three decimals (so ±0.0005, and 1e-4 more for rounding), shifted by
  // the one reward: the book's U(s) counts R(s) = −0.04 of the state itself, the map's v(s)
  // counts the reward of the move out of it, so v(s) = U(s) + 0.04.
  std::string wrong;  // one line per cell that differs, reported in one failure
  for (int r = 0; r < aima::kRows; ++r) {
    for (int c = 0; c < aima::kCols; ++c) {
      const double u = aima::kUtilities[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (std::isnan(u)) continue;
      const State s = state_at(m, r, c);
      ASSERT_GE(s, 0) << "cell (" << r << "," << c << ")" << hint("this cell must be a state");
      const double yours = vi.values[s] + aima::kStepReward;
      if (std::abs(yours - u) > 6e-4) {
        wrong +=
            fmt::format("\n  ({},{}): v* = {:.4f}, so U = v* - 0.04 = {:.4f}; the book has {:.3f}",
                        r, c, vi.values[s], yours, u);
      }
    }
  }
  EXPECT_TRUE(wrong.empty()) << "value iteration on your map differs from AIMA Figure 17.3:"
                             << wrong
                             << hint(
                                    "the structure checks say which part of the map differs; if "
                                    "they all pass, look at the slip and the rewards once more");
}

TEST(MapFile, TheOptimalPolicyIsTheBooks) {
  const std::optional<mdp::GridworldMap> map = parsed_map();
  if (!map) return;
  const mdp::FiniteMdp m = mdp::build_gridworld(*map);
  const tabular::ValueIterationResult vi =
      tabular::value_iteration(m, {.gamma = m.gamma(), .theta = 1e-12});
  ASSERT_TRUE(vi.converged) << hint("value iteration did not converge on your map");
  // AIMA Figure 17.2(a): the optimal policy for R(s) = −0.04, one action in every cell.
  std::string wrong;  // one line per cell that differs, reported in one failure
  for (int r = 0; r < aima::kRows; ++r) {
    for (int c = 0; c < aima::kCols; ++c) {
      const std::string want =
          aima::kPolicy[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (want.empty()) continue;
      const State s = state_at(m, r, c);
      ASSERT_GE(s, 0) << "cell (" << r << "," << c << ")" << hint("this cell must be a state");
      std::string got;
      for (const Action a : vi.optimal_actions[s]) {
        got += (got.empty() ? "" : " ") + m.action_name(a);
      }
      if (got != want) {
        wrong += fmt::format("\n  ({},{}): yours {}, the book's {}", r, c, got, want);
      }
    }
  }
  EXPECT_TRUE(wrong.empty()) << "the optimal actions on your map differ from AIMA Figure 17.2(a):"
                             << wrong
                             << hint("the values differ too (the check before): fix them first");
}

}  // namespace
}  // namespace rl::exercises
