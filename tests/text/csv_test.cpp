#include "lessons/text/csv.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "lessons/text/style.hpp"

namespace rl::text {
namespace {

TEST(Slugify, LowerCaseWordsJoinedByDashes) {
  EXPECT_EQ(slugify("Figure 2.2: average reward"), "figure-2-2-average-reward");
  EXPECT_EQ(slugify("Q-learning"), "q-learning");
  EXPECT_EQ(slugify("ABC"), "abc");
  EXPECT_EQ(slugify("ε-greedy (ε = 0.1)"), "eps-greedy-eps-0-1");  // Greek letters by name
  EXPECT_EQ(slugify("v_π"), slugify(to_ascii("v_π")));  // the same name with --ascii
  EXPECT_EQ(slugify("v_π"), "v-pi");
  EXPECT_EQ(slugify("v* (Fig 1)"), "v-fig-1");
  EXPECT_EQ(slugify("  --  "), "table");
  EXPECT_EQ(slugify(""), "table");
}

TEST(TableCsv, HeaderThenRowsAtFullPrecision) {
  Table t;
  t.title = "Returns";
  t.columns = {"state", "value", "visits"};
  t.precision = {0, 2, 0};  // display only: the CSV keeps every digit
  t.add_row({std::string("A"), 1.0 / 3.0, 10.0});
  t.add_row({std::string("B"), -0.25, -0.0});
  t.add_row({std::string("C"), std::nan(""), Cell{}});
  EXPECT_EQ(to_csv(t),
            "state,value,visits\n"
            "A,0.3333333333333333,10\n"
            "B,-0.25,0\n"
            "C,nan,\n");
}

TEST(TableCsv, RowLabelsComeFirstAndFieldsAreQuoted) {
  Table t;
  t.row_label_header = "arm";
  t.columns = {"note", "q"};
  t.add_row("a, b", {std::string("say \"hi\""), 1e-20});
  t.add_row("c", {std::string("two\nlines"), std::numeric_limits<double>::infinity()});
  EXPECT_EQ(to_csv(t),
            "arm,note,q\n"
            "\"a, b\",\"say \"\"hi\"\"\",1e-20\n"
            "c,\"two\nlines\",inf\n");
}

TEST(Slugify, ColourSequencesAreNotPartOfTheName) {
  EXPECT_EQ(slugify("\x1b[1mv*\x1b[0m after 3 sweeps"), "v-after-3-sweeps");
  EXPECT_EQ(slugify("\x1b[38;5;208mQ\x1b[0m"), "q");
}

// 1/3 and 2/3 written with every digit read back as the same doubles.
TEST(GridCsv, ValueGridHasOneRowPerStateAtFullPrecision) {
  // 2 × 3 with a wall at (0,1): states 0 | wall | 1 / 2 3 4, as a map's row-by-row numbering.
  const GridCsv grid{.rows = 2,
                     .cols = 3,
                     .states = {0, -1, 1, 2, 3, 4},
                     .values = {1.0 / 3.0, std::nan(""), -0.25, 2.0 / 3.0, 1e-300, -0.0},
                     .actions = {},
                     .probabilities = {},
                     .arrows = {}};
  const std::string csv = to_csv(grid);
  EXPECT_EQ(csv,
            "row,col,state,value\n"
            "0,0,0,0.3333333333333333\n"
            "0,2,1,-0.25\n"
            "1,0,2,0.6666666666666666\n"
            "1,1,3,1e-300\n"
            "1,2,4,0\n");
  // The text reads back as the very same double.
  const std::size_t at = csv.find("0,0,0,") + 6;
  EXPECT_EQ(std::strtod(csv.c_str() + at, nullptr), 1.0 / 3.0);
}

TEST(GridCsv, PolicyGridHasProbabilitiesPerActionAndTheArrows) {
  const GridCsv grid{.rows = 1,
                     .cols = 3,
                     .states = {5, -1, 7},
                     .values = {},
                     .actions = {"up", "down", "left, or not"},
                     .probabilities = {{1.0 / 3.0, 2.0 / 3.0, 0.0}, {}, {}},
                     .arrows = {"up|down", "", ""}};
  EXPECT_EQ(to_csv(grid),
            "row,col,state,up,down,\"left, or not\",arrows\n"
            "0,0,5,0.3333333333333333,0.6666666666666666,0,up|down\n"
            "0,2,7,,,,\n");
}

TEST(GridCsv, ValueAndPolicyTogether) {
  const GridCsv grid{.rows = 1,
                     .cols = 1,
                     .states = {0},
                     .values = {0.1},
                     .actions = {"stick", "hit"},
                     .probabilities = {{0.0, 1.0}},
                     .arrows = {"hit"}};
  EXPECT_EQ(to_csv(grid), "row,col,state,value,stick,hit,arrows\n0,0,0,0.1,0,1,hit\n");
}

TEST(GridCsv, SizesThatDoNotMatchTheGridAreErrors) {
  GridCsv grid{.rows = 2, .cols = 2, .states = {0, 1, 2}, .values = {}, .actions = {},
               .probabilities = {}, .arrows = {}};
  EXPECT_THROW(to_csv(grid), std::invalid_argument);  // 3 states for 4 cells
  grid.states = {0, 1, 2, 3};
  grid.values = {1.0};
  EXPECT_THROW(to_csv(grid), std::invalid_argument);
  grid.values = {};
  grid.actions = {"a", "b"};
  grid.probabilities = {{1.0}, {}, {}, {}};
  EXPECT_THROW(to_csv(grid), std::invalid_argument);  // 1 probability for 2 actions
}

TEST(GridCsv, DirectionNamesInBitOrder) {
  EXPECT_EQ(direction_names(kRight | kUp), "up|right");
  EXPECT_EQ(direction_names(kUp | kDown | kLeft | kRight), "up|down|left|right");
  EXPECT_EQ(direction_names(kDownRight | kStay), "down_right|stay");
  EXPECT_EQ(direction_names(0), "");
}

TEST(GridCsv, FromAPictureTheStateIsTheCellIndexAndWallsAreSkipped) {
  const GridShape shape{.rows = 2,
                        .cols = 2,
                        .kinds = {CellKind::Start, CellKind::Wall, CellKind::Free,
                                  CellKind::Terminal},
                        .labels = {}};
  EXPECT_EQ(to_csv(grid_csv(shape, {1.5, 0.0, 2.5, 3.5}, {kLeft, 0, kUp | kLeft, 0})),
            "row,col,state,value,arrows\n"
            "0,0,0,1.5,left\n"
            "1,0,2,2.5,up|left\n"
            "1,1,3,3.5,\n");
}

TEST(SeriesCsv, UnsmoothedBesideSmoothed) {
  const std::vector<Series> smoothed = {{.name = "SARSA", .y = {1.5, 2.5}, .x = {}},
                                        {.name = "optimum", .y = {3, 3}, .x = {}}};
  const std::vector<Series> raw = {{.name = "", .y = {1, 4}, .x = {}}};
  EXPECT_EQ(to_csv(with_unsmoothed(smoothed, raw)),
            "x,SARSA,SARSA (smoothed),optimum\n"
            "1,1,1.5,3\n"
            "2,4,2.5,3\n");
}

TEST(TableCsv, StackedTablesGetAKeyColumn) {
  Table a;
  a.row_label_header = "learner";
  a.columns = {"steps"};
  a.add_row("PPO", {100.0});
  a.add_row("A2C", {std::string("never")});
  Table b = a;
  b.rows = {{250.0}, {300.0}};
  EXPECT_EQ(to_csv(stack_tables("each seed", "seed", {"1", "2"}, {a, b})),
            "learner,seed,steps\n"
            "PPO,1,100\n"
            "A2C,1,never\n"
            "PPO,2,250\n"
            "A2C,2,300\n");
}

TEST(SeriesCsv, SharedXIsWide) {
  EXPECT_EQ(to_csv({{.name = "a", .y = {1, 2}, .x = {}}, {.name = "b", .y = {3, 4.5}, .x = {}}}),
            "x,a,b\n"
            "1,1,3\n"
            "2,2,4.5\n");
}

TEST(SeriesCsv, DifferentXIsLong) {
  EXPECT_EQ(to_csv({{.name = "a", .y = {1, 2}, .x = {}}, {.name = "b,c", .y = {3}, .x = {10}}}),
            "series,x,y\n"
            "a,1,1\n"
            "a,2,2\n"
            "\"b,c\",10,3\n");
  EXPECT_EQ(to_csv(std::vector<Series>{}), "x\n");
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CsvWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::path(::testing::TempDir()) /
            ("rl_csv_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::filesystem::path root_;
};

TEST_F(CsvWriterTest, CreatesTheDirectoryAndWritesOneFilePerTitle) {
  const std::string dir = (root_ / "nested" / "dir").string();
  CsvWriter writer(dir);
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  const std::string path = writer.write("Figure 2.2: average reward", "x,y\n1,2\n");
  EXPECT_EQ(path, dir + "/figure-2-2-average-reward.csv");
  EXPECT_EQ(read(path), "x,y\n1,2\n");
}

TEST_F(CsvWriterTest, RepeatedTitlesGetNumberedSuffixes) {
  CsvWriter writer(root_.string());
  EXPECT_EQ(writer.write("Values", "1\n"), (root_ / "values.csv").string());
  EXPECT_EQ(writer.write("values", "2\n"), (root_ / "values-2.csv").string());
  EXPECT_EQ(writer.write("Values!", "3\n"), (root_ / "values-3.csv").string());
  EXPECT_EQ(read((root_ / "values.csv").string()), "1\n");
  EXPECT_EQ(read((root_ / "values-3.csv").string()), "3\n");
}

TEST_F(CsvWriterTest, AFileInTheWayIsAnError) {
  std::filesystem::create_directories(root_);
  const std::string file = (root_ / "plain-file").string();
  std::ofstream(file) << "x";
  EXPECT_THROW(CsvWriter{file}, std::runtime_error);
}

}  // namespace
}  // namespace rl::text
