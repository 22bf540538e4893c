#include "mdp/gridworld_map.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rl::mdp {
namespace {

using ::testing::HasSubstr;

// Parses `text` and expects a ParseError at line:column whose message contains `what`.
void expect_error(const std::string& text, int line, int column, const std::string& what) {
  SCOPED_TRACE("map:\n" + text);
  try {
    parse_gridworld_map(text, "test.txt");
    ADD_FAILURE() << "no ParseError; expected " << line << ":" << column << ": " << what;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "test.txt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(what));
    const std::string prefix =
        "test.txt:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0U) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

// The single outcome of (state at (r, c), action a), asserting there is exactly one.
struct Cell {
  int row;
  int col;
};

State state_at(const FiniteMdp& mdp, int row, int col) {
  const GridLayout& g = *mdp.grid();
  return g.cell_state[static_cast<std::size_t>(g.cell(row, col))];
}

Cell cell_of(const FiniteMdp& mdp, State s) {
  const GridLayout& g = *mdp.grid();
  const int cell = g.state_cell[static_cast<std::size_t>(s)];
  return {g.row_of(cell), g.col_of(cell)};
}

// Probability of reaching (row, col) with `reward` from (r, c) under action a.
double prob_of(const FiniteMdp& mdp, int r, int c, Action a, int row, int col, double reward) {
  double p = 0.0;
  for (const Outcome& o : mdp.outcomes(state_at(mdp, r, c), a)) {
    const Cell to = cell_of(mdp, o.next);
    if (to.row == row && to.col == col && o.reward == reward) p += o.prob;
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// Parse errors, each with its line and column.

TEST(GridworldMapErrors, UnknownCharacterNamesItAndTheAllowedOnes) {
  expect_error("grid\nS.x\n", 2, 3, "unknown cell character 'x'");
  expect_error("grid\nS.x\n", 2, 3, "allowed: . F (free) # (wall) S (start) G (goal)");
  expect_error("grid\nS.A\n", 2, 3, "letters declared by `teleport A ...`");
  expect_error("teleport A a 1\ngrid\nSAaQ\n", 3, 4, "the teleport letters A a");
  expect_error("grid\n  S.\xE2\n", 2, 5, "byte 0xE2");  // indentation counts in the column
}

TEST(GridworldMapErrors, RaggedRowsSayExpectedAndActualWidth) {
  expect_error("grid\nS...\n..\n", 3, 3, "this row has 2 cells but the first row has 4");
  expect_error("grid\nS..\n....G\n", 3, 4, "this row has 5 cells but the first row has 3");
}

TEST(GridworldMapErrors, NoStartAndTwoStarts) {
  expect_error("gamma 0.9\ngrid\n..G\n", 2, 1, "no start cell 'S'");
  expect_error("grid\nS..\n..S\n", 3, 3, "a second start 'S' (the first is at row 0, column 0)");
  expect_error("uniform_start\ngrid\n.S.\n", 3, 2, "contradict");
}

TEST(GridworldMapErrors, TeleportWithoutTargetOrSource) {
  expect_error("teleport A a 10\ngrid\nSA.\n", 1, 10, "leads to 'a', but the grid has no 'a'");
  expect_error("grid\nSa.\nteleport A a 10\n", 3, 10, "the grid has no 'A' cell");
  expect_error("teleport A a 10\ngrid\nSAa\n.a.\n", 4, 2, "target 'a' appears twice");
  expect_error("teleport S s 10\ngrid\nS..\n", 1, 10, "'S' is a built-in cell");
  expect_error("teleport A A 10\ngrid\nSA.\n", 1, 12, "leads to itself");
  expect_error("teleport AB a 10\ngrid\nS..\n", 1, 10, "must be one letter, got 'AB'");
  expect_error("teleport A a 1\nteleport A b 2\ngrid\nSAab\n", 2, 10, "declared twice");
  expect_error("teleport A a\ngrid\nSAa\n", 1, 13, "teleport needs a source letter");
}

TEST(GridworldMapErrors, BadNumbers) {
  expect_error("gamma 0.9x\ngrid\nS\n", 1, 7, "bad number '0.9x' for gamma");
  expect_error("step_reward 1e400\ngrid\nS\n", 1, 13, "out of range");
  expect_error("step_reward nan\ngrid\nS\n", 1, 13, "bad number 'nan'");
  expect_error("step_reward inf\ngrid\nS\n", 1, 13, "bad number 'inf'");
  expect_error("slip 2/0\ngrid\nS\n", 1, 6, "divides by zero");
  expect_error("wind_columns 0 1.5 0\ngrid\nS..\n", 1, 16, "not a whole number");
  expect_error("wind_columns 0 x 0\ngrid\nS..\n", 1, 16, "expected a whole number");
  expect_error("time_limit 99999999999999999999\ngrid\nS\n", 1, 12, "out of range");
}

TEST(GridworldMapErrors, UnknownDirectiveListsTheKnownOnes) {
  expect_error("gama 0.9\ngrid\nS\n", 1, 1, "unknown directive 'gama'; known: grid, name, gamma");
  expect_error("grid\nS..\nstep_rewrd -1\n", 3, 1,
               "unknown directive 'step_rewrd' inside the grid");
  expect_error("grid\nS.. .\n", 2, 4, "a space inside a grid row");
}

TEST(GridworldMapErrors, ValuesOutOfRange) {
  expect_error("slip 1.5\ngrid\nS\n", 1, 6, "slip '1.5' is outside [0, 1]");
  expect_error("gamma -0.1\ngrid\nS\n", 1, 7, "gamma '-0.1' is outside [0, 1]");
  expect_error("wind_columns 0 1001\ngrid\nS.\n", 1, 16, "outside [-1000, 1000]");
  expect_error("time_limit 0\ngrid\nS\n", 1, 12, "time_limit 0 is outside [1,");
  expect_error("wind_columns 0 1\ngrid\nS..\n", 1, 14,
               "wind_columns has 2 values but the grid has 3 columns");
  expect_error("grid\nS..\nwind_cell 1 0 1 0\n", 3, 11, "wind_cell (1, 0) is outside the 1x3 grid");
  expect_error("wind_cell 0 0 1 0\nwind_cell 0 0 0 1\ngrid\nS.\n", 2, 11, "given twice");
}

TEST(GridworldMapErrors, EmptyMapAndMissingGrid) {
  expect_error("", 1, 1, "empty map");
  expect_error("; only a comment\n\n   \n", 1, 1, "empty map");
  expect_error("gamma 0.9\nstep_reward -1\n", 3, 1, "no grid");
  expect_error("gamma 0.9\ngrid\n\n", 2, 1, "the grid has no rows");
}

TEST(GridworldMapErrors, GridStructure) {
  expect_error("S..\n", 1, 1, "a grid row before the grid started");
  expect_error("grid\nS..\n\n..G\n", 4, 1, "a grid row after the grid ended (on line 3)");
  expect_error("grid\nS..\ngrid\n...\n", 3, 1, "a second grid (the first starts on line 1)");
  expect_error("grid 5\nS\n", 1, 6, "`grid` takes no values");
}

TEST(GridworldMapErrors, DirectiveArguments) {
  expect_error("gamma\ngrid\nS\n", 1, 6, "gamma needs one number in [0, 1]; got 0 values");
  expect_error("gamma 0.9 0.8\ngrid\nS\n", 1, 11, "unexpected '0.8'");
  expect_error("continuing yes\ngrid\nS\n", 1, 12, "continuing takes no values");
  expect_error("gamma 0.9\ngamma 0.8\ngrid\nS\n", 2, 1, "gamma is given twice (first on line 1)");
  expect_error("name\ngrid\nS\n", 1, 5, "name needs a text");
}

TEST(GridworldMapErrors, Actions) {
  expect_error("actions up nort\ngrid\nS\n", 1, 12, "unknown action 'nort'");
  expect_error("actions up down up\ngrid\nS\n", 1, 17, "action up is listed twice");
  expect_error("actions king up\ngrid\nS\n", 1, 14, "preset");
  expect_error("actions\ngrid\nS\n", 1, 8, "actions needs a preset");
}

TEST(GridworldMapErrors, TerminalsAndCliffs) {
  expect_error("continuing\ngrid\nS.G\n", 3, 3,
               "a goal 'G' is terminal, but the map says `continuing`");
  expect_error("continuing\ngrid\nSH.\n", 3, 2, "a hole 'H'");
  expect_error("uniform_start\ngrid\n.C.\n", 3, 2, "a cliff 'C' sends the agent back to the start");
  expect_error("uniform_start\ngrid\n#GH\n", 2, 1, "no cell to start from");
}

TEST(GridworldMapErrors, MissingFileIsAClearError) {
  try {
    load_gridworld_map("/nonexistent/dir/map.txt");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    // A file that cannot be opened has no line or column: "FILE: what (reason)", no ":0:0".
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/dir/map.txt: cannot open the map file (No such file or directory)");
    EXPECT_EQ(e.file(), "/nonexistent/dir/map.txt");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.column(), 0);
  }
  try {
    load_gridworld_map(RL_SOURCE_DIR "/maps");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), RL_SOURCE_DIR "/maps: this is a directory, not a map file");
  }
}

TEST(GridworldMapErrors, ParseErrorsInAFileKeepFileLineColumn) {
  const std::string path = testing::TempDir() + "gridworld_map_test_bad.txt";
  {
    std::ofstream file(path);
    file << "name bad\ngrid\nS.G\n.xG\n";  // line 4, column 2: an unknown cell 'x'
  }
  try {
    load_gridworld_map(path);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":4:2: unknown cell character 'x'", 0), 0U)
        << e.what();
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.column(), 2);
  }
  std::remove(path.c_str());
}

// ---------------------------------------------------------------------------------------------
// What the parser accepts.

TEST(GridworldMapParse, CommentsDefaultsAndLineEndings) {
  const GridworldMap m = parse_gridworld_map(
      "; a comment\r\n// another\r\nname  my map   ; trailing\r\nstep_reward -1\r\n"
      "goal_reward 5\r\ngrid\r\n  S.F#   ; rows may be indented and commented\r\n"
      "; a comment line inside the grid\r\n..HG\r\n\r\ngamma 2/4\r\n",
      "x.txt");
  EXPECT_EQ(m.name, "my map");
  ASSERT_EQ(m.rows(), 2);
  EXPECT_EQ(m.cols(), 4);
  EXPECT_EQ(m.grid[0], "S.F#");
  EXPECT_EQ(m.grid[1], "..HG");
  EXPECT_DOUBLE_EQ(m.gamma, 0.5);
  EXPECT_EQ(m.step_reward, -1.0);
  EXPECT_EQ(m.goal_reward, 5.0);
  EXPECT_EQ(m.hole_reward, -1.0);  // the defaults follow step_reward
  EXPECT_EQ(m.cliff_reward, -1.0);
  EXPECT_EQ(m.off_grid_reward, -1.0);
  EXPECT_EQ(m.wall_reward, -1.0);
  EXPECT_EQ(m.actions, (std::vector<Move>{Move::up, Move::down, Move::left, Move::right}));
  EXPECT_EQ(parse_gridworld_map("grid\nS\n", "file.txt").name, "file.txt");
}

TEST(GridworldMapParse, ADirectiveEndsTheGrid) {
  const GridworldMap m = parse_gridworld_map("grid\nS.\n.G\nslip 0.5\n");
  EXPECT_EQ(m.rows(), 2);
  EXPECT_EQ(m.slip, 0.5);
}

TEST(GridworldMapParse, ActionPresetsAndLists) {
  EXPECT_EQ(parse_gridworld_map("actions king+stay\ngrid\nS\n").actions.size(), 9U);
  EXPECT_EQ(parse_gridworld_map("actions 4+stay\ngrid\nS\n").actions.back(), Move::stay);
  EXPECT_EQ(parse_gridworld_map("actions left down right up\ngrid\nS\n").actions,
            (std::vector<Move>{Move::left, Move::down, Move::right, Move::up}));
  for (Move m : {Move::up, Move::down_left, Move::stay}) {
    EXPECT_EQ(move_from_name(move_name(m)), m);
  }
  EXPECT_EQ(move_from_name("north"), std::nullopt);
}

// ---------------------------------------------------------------------------------------------
// Semantics, on hand-checked transitions.

TEST(GridworldMapBuild, StatesNamesLabelsAndLayout) {
  const FiniteMdp mdp =
      build_gridworld(parse_gridworld_map("name labels\nteleport A a 3\ngrid\nSA#\nCaG\n.H.\n"));
  EXPECT_EQ(mdp.name(), "labels");
  EXPECT_EQ(mdp.num_states(), 8);  // 9 cells, one wall
  EXPECT_EQ(mdp.num_actions(), 4);
  EXPECT_EQ(mdp.action_name(0), "up");
  EXPECT_EQ(mdp.action_name(3), "right");
  const GridLayout& g = *mdp.grid();
  EXPECT_EQ(g.rows, 3);
  EXPECT_EQ(g.cols, 3);
  EXPECT_EQ(g.cell_state, (std::vector<State>{0, 1, -1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(g.wall[2], true);
  EXPECT_EQ(g.cell_label, (std::vector<std::string>{"S", "A", "", "C", "A'", "G", "", "H", ""}));
  EXPECT_EQ(mdp.state_name(4), "(1,2)");
  EXPECT_EQ(mdp.state_name(7), "(2,2)");
  EXPECT_TRUE(mdp.is_terminal(4));  // G
  EXPECT_TRUE(mdp.is_terminal(6));  // H
  EXPECT_EQ(mdp.terminal_states().size(), 2U);
  EXPECT_EQ(mdp.start_distribution()[0], 1.0);
}

TEST(GridworldMapBuild, CliffSendsYouBackToTheStartWithItsReward) {
  const FiniteMdp mdp =
      build_gridworld(parse_gridworld_map("step_reward -1\ncliff_reward -100\ngrid\n....\nSCCG\n"));
  const Action up = 0, down = 1, right = 3;
  const State start = state_at(mdp, 1, 0);
  const auto into_cliff = mdp.outcomes(start, right);
  ASSERT_EQ(into_cliff.size(), 1U);
  EXPECT_EQ(into_cliff[0].next, start);
  EXPECT_EQ(into_cliff[0].reward, -100.0);
  EXPECT_FALSE(into_cliff[0].terminal);
  EXPECT_EQ(prob_of(mdp, 0, 2, down, 1, 0, -100.0), 1.0);  // from above the cliff too
  EXPECT_EQ(prob_of(mdp, 1, 0, up, 0, 0, -1.0), 1.0);
  const auto into_goal = mdp.outcomes(state_at(mdp, 0, 3), down);
  ASSERT_EQ(into_goal.size(), 1U);
  EXPECT_EQ(into_goal[0].reward, -1.0);  // goal_reward defaults to step_reward
  EXPECT_TRUE(into_goal[0].terminal);
}

TEST(GridworldMapBuild, WindOfTheColumnBeingLeftThenClampToTheGrid) {
  // Winds 1 2 2 0 on a 5-row grid.
  const FiniteMdp mdp = build_gridworld(parse_gridworld_map(
      "step_reward -1\nwind_columns 1 2 2 0\ngrid\n....\n....\n....\nS...\n....\n"));
  const Action up = 0, down = 1, right = 3;
  // From (3,1) right: the wind of column 1 (2) lifts the agent to (1,2) -- not column 2's.
  EXPECT_EQ(prob_of(mdp, 3, 1, right, 1, 2, -1.0), 1.0);
  // From (3,0) right: wind 1 -> (2,1).
  EXPECT_EQ(prob_of(mdp, 3, 0, right, 2, 1, -1.0), 1.0);
  // From (1,1) up: row 1 - 1 - 2 = -2, clamped to row 0.
  EXPECT_EQ(prob_of(mdp, 1, 1, up, 0, 1, -1.0), 1.0);
  // From (4,1) down: 4 + 1 - 2 = 3.
  EXPECT_EQ(prob_of(mdp, 4, 1, down, 3, 1, -1.0), 1.0);
  // Column 3 has no wind: right at the edge stays.
  EXPECT_EQ(prob_of(mdp, 2, 3, right, 2, 3, -1.0), 1.0);
}

TEST(GridworldMapBuild, WindCellPushesSideways) {
  const FiniteMdp mdp = build_gridworld(
      parse_gridworld_map("wind_cell 0 1 0 -1\nwind_cell 1 1 -1 0\ngrid\nS...\n....\n"));
  const Action right = 3, up = 0;
  EXPECT_EQ(prob_of(mdp, 0, 1, right, 0, 1, 0.0), 1.0);  // right + push left: stays
  EXPECT_EQ(prob_of(mdp, 1, 1, up, 1, 1, 0.0), 1.0);     // up + push down: stays
  EXPECT_EQ(prob_of(mdp, 1, 1, right, 1, 2, 0.0), 1.0);  // pushed down off the grid: clamped
}

TEST(GridworldMapBuild, StochasticWindIsPlusMinusOneWhereThereIsWind) {
  const FiniteMdp mdp = build_gridworld(
      parse_gridworld_map("wind_columns 0 1\nstochastic_wind\ngrid\n..\n..\nS.\n.."));
  const Action right = 3, up = 0;
  // From (3,0) right into column 1: column 0 has no wind, deterministic.
  EXPECT_EQ(mdp.outcomes(state_at(mdp, 3, 0), right).size(), 1U);
  // From (3,1) up: wind 1 becomes 2, 1 or 0: rows 3-1-{2,1,0} = 0, 1, 2, each 1/3.
  EXPECT_NEAR(prob_of(mdp, 3, 1, up, 0, 1, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, 3, 1, up, 1, 1, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, 3, 1, up, 2, 1, 0.0), 1.0 / 3.0, 1e-15);
}

TEST(GridworldMapBuild, TeleportGivesItsRewardWhateverTheAction) {
  const FiniteMdp mdp = build_gridworld(parse_gridworld_map(
      "continuing\nuniform_start\ngamma 0.9\nteleport A a 10\ngrid\n.A.\n...\n.a.\n"));
  for (Action a = 0; a < 4; ++a) {
    const auto out = mdp.outcomes(state_at(mdp, 0, 1), a);
    ASSERT_EQ(out.size(), 1U);
    EXPECT_EQ(cell_of(mdp, out[0].next).row, 2);
    EXPECT_EQ(cell_of(mdp, out[0].next).col, 1);
    EXPECT_EQ(out[0].reward, 10.0);
  }
  EXPECT_EQ(mdp.terminal_states().size(), 0U);
  for (State s = 0; s < 9; ++s) EXPECT_DOUBLE_EQ(mdp.start_distribution()[s], 1.0 / 9.0);
}

TEST(GridworldMapBuild, SlipGoesSidewaysWithOneThirdEach) {
  // FrozenLake's order: left=0 down=1 right=2 up=3.
  const FiniteMdp mdp = build_gridworld(parse_gridworld_map(
      "actions left down right up\nslip 2/3\ngoal_reward 1\ngrid\nS...\n....\n...G\n"));
  const Action left = 0, right = 2, up = 3;
  // From the middle (1,1) right: (1,2) intended, (0,1) and (2,1) perpendicular.
  EXPECT_NEAR(prob_of(mdp, 1, 1, right, 1, 2, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, 1, 1, right, 0, 1, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, 1, 1, right, 2, 1, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_EQ(mdp.outcomes(state_at(mdp, 1, 1), right).size(), 3U);
  // From the corner (0,0) left: left and up stay (merged into one outcome), down goes to (1,0).
  EXPECT_EQ(mdp.outcomes(state_at(mdp, 0, 0), left).size(), 2U);
  EXPECT_NEAR(prob_of(mdp, 0, 0, left, 0, 0, 0.0), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, 0, 0, left, 1, 0, 0.0), 1.0 / 3.0, 1e-15);
  // From (1,3) up: (0,3) intended, slips to (1,2) and off the grid to the right (stays).
  EXPECT_NEAR(prob_of(mdp, 1, 3, up, 0, 3, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, 1, 3, up, 1, 2, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, 1, 3, up, 1, 3, 0.0), 1.0 / 3.0, 1e-15);
  // From (2,2) up slips right into the goal with reward 1.
  EXPECT_NEAR(prob_of(mdp, 2, 2, up, 2, 3, 1.0), 1.0 / 3.0, 1e-15);
}

TEST(GridworldMapBuild, KingMovesSlipDiagonallyAndStayNeverSlips) {
  const FiniteMdp mdp =
      build_gridworld(parse_gridworld_map("actions king+stay\nslip 0.5\ngrid\n...\n.S.\n...\n"));
  const Action up_right = 5, stay = 8;
  EXPECT_EQ(mdp.action_name(up_right), "up_right");
  EXPECT_DOUBLE_EQ(prob_of(mdp, 1, 1, up_right, 0, 2, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(prob_of(mdp, 1, 1, up_right, 0, 0, 0.0), 0.25);  // up_left
  EXPECT_DOUBLE_EQ(prob_of(mdp, 1, 1, up_right, 2, 2, 0.0), 0.25);  // down_right
  EXPECT_EQ(prob_of(mdp, 1, 1, stay, 1, 1, 0.0), 1.0);
  // Diagonal at the edge: clamped coordinate by coordinate (up_right from (0,1) goes right).
  const FiniteMdp plain = build_gridworld(parse_gridworld_map("actions king\ngrid\n.S.\n...\n"));
  EXPECT_EQ(prob_of(plain, 0, 1, up_right, 0, 2, 0.0), 1.0);
}

TEST(GridworldMapBuild, WallsBlockAndOffGridAndWallRewards) {
  const FiniteMdp mdp = build_gridworld(
      parse_gridworld_map("step_reward -1\nwall_reward -5\noff_grid_reward -2\ngrid\nS#G\n...\n"));
  const Action up = 0, down = 1, right = 3;
  EXPECT_EQ(prob_of(mdp, 0, 0, right, 0, 0, -5.0), 1.0);  // into the wall: stays
  EXPECT_EQ(prob_of(mdp, 0, 0, up, 0, 0, -2.0), 1.0);     // off the grid: stays
  EXPECT_EQ(prob_of(mdp, 0, 0, down, 1, 0, -1.0), 1.0);
  EXPECT_EQ(prob_of(mdp, 1, 2, up, 0, 2, -1.0), 1.0);  // into G with the default goal reward
}

TEST(GridworldMapBuild, HolesEndTheEpisodeWithTheirReward) {
  const FiniteMdp mdp = build_gridworld(parse_gridworld_map("hole_reward -3\ngrid\nSH\n"));
  const auto out = mdp.outcomes(state_at(mdp, 0, 0), 3);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].reward, -3.0);
  EXPECT_TRUE(out[0].terminal);
  EXPECT_TRUE(mdp.legal_actions(state_at(mdp, 0, 1)).empty());
}

TEST(GridworldMapBuild, WallStatesNumberEveryCell) {
  const FiniteMdp mdp = build_gridworld(parse_gridworld_map("wall_states\ngrid\nS#\n.G\n"));
  EXPECT_EQ(mdp.num_states(), 4);
  EXPECT_EQ(state_at(mdp, 0, 1), 1);
  EXPECT_TRUE(mdp.is_terminal(1));
  EXPECT_TRUE(mdp.grid()->wall[1]);
  EXPECT_EQ(prob_of(mdp, 0, 0, 3, 0, 0, 0.0), 1.0);  // the wall still blocks
}

TEST(GridworldMapBuild, InconsistentMapsBuiltInCodeThrowInvalidModel) {
  GridworldMap m;
  m.grid = {"S..", ".."};
  EXPECT_THROW(build_gridworld(m), InvalidModel);
  m.grid = {"...", "..."};
  EXPECT_THROW(build_gridworld(m), InvalidModel);  // no start
  m.grid = {"S..", "..G"};
  m.gamma = 1.5;
  EXPECT_THROW(build_gridworld(m), InvalidModel);
  m.gamma = 1.0;
  m.actions = {};
  EXPECT_THROW(build_gridworld(m), InvalidModel);
  m.actions = {Move::up};
  m.teleports = {{'A', 'a', 1.0}};
  EXPECT_THROW(build_gridworld(m), InvalidModel);  // no A cell
  m.teleports.clear();
  EXPECT_EQ(build_gridworld(m).num_states(), 6);
}

// ---------------------------------------------------------------------------------------------
// Warnings.

TEST(GridworldMapValidate, WarnsAboutUnreachableGoals) {
  const auto w = validate_gridworld(parse_gridworld_map("goal_reward 1\ngrid\nS.#G\n..#.\n"));
  ASSERT_EQ(w.size(), 3U);
  EXPECT_THAT(w[0], HasSubstr("the goal at (0,3) cannot be reached from the start"));
  EXPECT_THAT(w[1], HasSubstr("no goal or hole can be reached"));
  EXPECT_THAT(w[2], HasSubstr("2 cells are walled off from the start"));  // (0,3) and (1,3)
  // The wind can make a goal unreachable without any wall: only the goal is reported.
  const auto windy = validate_gridworld(
      parse_gridworld_map("step_reward -1\nwind_columns 0 2 2\ngrid\n...\nS.G\n"));
  ASSERT_EQ(windy.size(), 2U);
  EXPECT_THAT(windy[0], HasSubstr("the goal at (1,2) cannot be reached"));
  // One of two goals: counted.
  const auto two = validate_gridworld(parse_gridworld_map("goal_reward 1\ngrid\nS.#G\nG.#.\n"));
  ASSERT_EQ(two.size(), 2U);
  EXPECT_THAT(two[0], HasSubstr("1 of 2 goals cannot be reached from the start: (0,3)"));
}

TEST(GridworldMapValidate, WarnsAboutEndlessOrRewardlessMaps) {
  const auto endless = validate_gridworld(parse_gridworld_map("step_reward -1\ngrid\nS..\n"));
  ASSERT_EQ(endless.size(), 1U);
  EXPECT_THAT(endless[0], HasSubstr("write `continuing`"));
  const auto gamma1 =
      validate_gridworld(parse_gridworld_map("continuing\nstep_reward -1\ngrid\nS..\n"));
  ASSERT_EQ(gamma1.size(), 1U);
  EXPECT_THAT(gamma1[0], HasSubstr("gamma 1 in a continuing task"));
  const auto zero = validate_gridworld(parse_gridworld_map("grid\nS.G\n"));
  ASSERT_EQ(zero.size(), 1U);
  EXPECT_THAT(zero[0], HasSubstr("every reward is 0"));
  EXPECT_TRUE(validate_gridworld(parse_gridworld_map("goal_reward 1\ngrid\nS.G\n")).empty());
}

TEST(GridworldMapFiles, EveryExampleMapLoadsBuildsAndHasNoWarnings) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RL_SOURCE_DIR "/maps")) {
    if (entry.path().extension() != ".txt") continue;
    SCOPED_TRACE(entry.path().string());
    const GridworldMap m = load_gridworld_map(entry.path().string());
    const FiniteMdp mdp = build_gridworld(m);
    EXPECT_GT(mdp.num_states(), 0);
    EXPECT_EQ(validate_gridworld(m), std::vector<std::string>{});
    ++count;
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace rl::mdp
