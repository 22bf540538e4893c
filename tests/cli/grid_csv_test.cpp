// The numbers behind an MDP's value and policy grids (--csv DIR): the state of each cell on a map
// with a wall, v(s) at full precision, π(a|s) per action, and the files Output writes.
#include "lessons/cli/grid_csv.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "mdp/gridworld_map.hpp"

namespace {

using rl::mdp::FiniteMdp;

// 2 × 3, a wall at (0,1). States are numbered row by row over the cells that are not walls
// (docs/map-format.md): (0,0)=0, (0,2)=1, (1,0)=2, (1,1)=3, (1,2)=4. G and H are terminal.
FiniteMdp walled_map() {
  return rl::mdp::build_gridworld(rl::mdp::parse_gridworld_map(
      "name walled\nactions 4\nstep_reward -1\ngrid\nS#G\n..H\n"));
}

TEST(GridCsv, StatesOfAMapWithAWall) {
  const FiniteMdp mdp = walled_map();
  ASSERT_EQ(mdp.num_states(), 5);
  EXPECT_EQ(mdp.state_name(3), "(1,1)");  // the numbering this test assumes
  const rl::text::GridCsv cells = rl::cli::grid_cells(mdp);
  EXPECT_EQ(cells.rows, 2);
  EXPECT_EQ(cells.cols, 3);
  EXPECT_EQ(cells.states, (std::vector<int>{0, -1, 1, 2, 3, 4}));
}

TEST(GridCsv, ValuesOfEveryStateDrawnTerminalsToo) {
  const FiniteMdp mdp = walled_map();
  rl::mdp::Values v(5);
  v << 1.0 / 3.0, 0.5, -2.0 / 3.0, 0.1, -0.0;
  EXPECT_EQ(rl::text::to_csv(rl::cli::value_cells(mdp, v)),
            "row,col,state,value\n"
            "0,0,0,0.3333333333333333\n"
            "0,2,1,0.5\n"
            "1,0,2,-0.6666666666666666\n"
            "1,1,3,0.1\n"
            "1,2,4,0\n");
}

TEST(GridCsv, ArrowsGiveTheUniformPolicyOverTheDrawnActions) {
  const FiniteMdp mdp = walled_map();
  // Cells: (0,0) up+right (a tie), (1,0) right, (1,1) up+down+left; terminals draw none.
  const std::vector<std::uint16_t> arrows = {
      rl::text::kUp | rl::text::kRight, 0, 0, rl::text::kRight,
      rl::text::kUp | rl::text::kDown | rl::text::kLeft, 0};
  EXPECT_EQ(rl::text::to_csv(rl::cli::policy_cells(mdp, arrows)),
            "row,col,state,up,down,left,right,arrows\n"
            "0,0,0,0.5,0,0,0.5,up|right\n"
            "0,2,1,,,,,\n"
            "1,0,2,0,0,0,1,right\n"
            "1,1,3,0.3333333333333333,0.3333333333333333,0.3333333333333333,0,up|down|left\n"
            "1,2,4,,,,,\n");
}

TEST(GridCsv, AGivenPolicyKeepsItsProbabilities) {
  const FiniteMdp mdp = walled_map();
  const rl::mdp::TabularPolicy uniform = rl::mdp::TabularPolicy::uniform(mdp);
  const std::string csv =
      rl::text::to_csv(rl::cli::policy_cells(mdp, uniform, rl::cli::policy_arrows(mdp, uniform)));
  EXPECT_NE(csv.find("\n0,0,0,0.25,0.25,0.25,0.25,up|down|left|right\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n0,2,1,,,,,\n"), std::string::npos) << csv;  // G: terminal
}

class OutputCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("rl-grid-csv-test-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  static std::string read(const std::filesystem::path& path) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }
  std::filesystem::path dir_;
};

TEST_F(OutputCsv, GridsArePrintedAndWrittenNamedAfterTheirTitles) {
  const FiniteMdp mdp = walled_map();
  rl::mdp::Values v(5);
  v << 1.0 / 3.0, 0.0, 1.0, 2.0, 0.0;
  rl::cli::CommonOptions options;
  options.csv_dir = dir_.string();
  options.color = rl::cli::ColorMode::Never;
  std::ostringstream printed;
  std::istringstream in;
  {
    rl::cli::Output out(options, printed, in);
    const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
    out.value_grid(shape, rl::cli::values_on_grid(mdp, v), {.title = "v* (Fig 1)"},
                   rl::cli::value_cells(mdp, v));
    const std::string block = out.policy_grid_block(
        shape, std::vector<std::uint16_t>(6, rl::text::kLeft), "π*", {});
    EXPECT_NE(block.find("←"), std::string::npos);
    EXPECT_EQ(printed.str().find("π*"), std::string::npos);  // a block is returned, not printed
  }
  EXPECT_NE(printed.str().find("0.33"), std::string::npos);  // printed to 2 decimals
  EXPECT_EQ(read(dir_ / "v-fig-1.csv"),
            "row,col,state,value\n"
            "0,0,0,0.3333333333333333\n"
            "0,2,1,0\n"
            "1,0,2,1\n"
            "1,1,3,2\n"
            "1,2,4,0\n");
  // Without cells the picture's own: the state is the cell index, walls are skipped. "π*" is
  // spelled "pi*" in ASCII.
  EXPECT_EQ(read(dir_ / "pi.csv"),
            "row,col,state,arrows\n"
            "0,0,0,left\n"
            "0,2,2,left\n"
            "1,0,3,left\n"
            "1,1,4,left\n"
            "1,2,5,left\n");
}

TEST_F(OutputCsv, WithoutCsvNothingIsWritten) {
  rl::cli::CommonOptions options;
  std::ostringstream printed;
  std::istringstream in;
  rl::cli::Output out(options, printed, in);
  EXPECT_FALSE(out.writes_csv());
  out.value_grid({.rows = 1, .cols = 1, .kinds = {}, .labels = {}}, {0.5}, {.title = "v"});
  EXPECT_NE(printed.str().find("0.50"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_));
}

TEST_F(OutputCsv, ASmoothedChartKeepsTheRawCurve) {
  rl::cli::CommonOptions options;
  options.csv_dir = dir_.string();
  std::ostringstream printed;
  std::istringstream in;
  {
    rl::cli::Output out(options, printed, in);
    out.chart({{.name = "G", .y = {1.5, 1.5}, .x = {}}}, {.title = "Returns (smoothed)", .x_label = "", .y_label = ""},
              {{.name = "G", .y = {1.0, 2.0}, .x = {}}});
  }
  EXPECT_EQ(read(dir_ / "returns-smoothed.csv"), "x,G,G (smoothed)\n1,1,1.5\n2,2,1.5\n");
}

}  // namespace
