#include "lessons/text/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace rl::text {
namespace {

constexpr Style kAscii{.unicode = false, .color = false};
constexpr Style kUnicode{.unicode = true, .color = false};
constexpr Style kColour{.unicode = true, .color = true};
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

bool all_ascii(const std::string& s) {
  for (const char c : s) {
    if (static_cast<unsigned char>(c) >= 128) return false;
  }
  return true;
}

// 2×3: start, free, terminal (NaN) / free, wall, terminal (with a value).
GridShape small_shape() {
  return {.rows = 2,
          .cols = 3,
          .kinds = {CellKind::Start, CellKind::Free, CellKind::Terminal, CellKind::Free,
                    CellKind::Wall, CellKind::Terminal},
          .labels = {}};
}
const std::vector<double> kSmallValues = {-1.5, 0.25, kNaN, -10, 0, 1};

TEST(ValueGrid, AsciiGolden) {
  // Widest cell text is "S -1.50" (7), so cells are 9 wide: a space each side. Values are
  // right-aligned, the start's "S" and a valued terminal's "T" sit on the left, the NaN
  // terminal shows only its marker.
  EXPECT_EQ(render_value_grid(small_shape(), kSmallValues, {.title = "V", .precision = 2}, kAscii),
            "V\n"
            "+---------+---------+---------+\n"
            "| S -1.50 |    0.25 |    T    |\n"
            "+---------+---------+---------+\n"
            "|  -10.00 |#########| T  1.00 |\n"
            "+---------+---------+---------+");
}

TEST(ValueGrid, UnicodeGolden) {
  EXPECT_EQ(
      render_value_grid(small_shape(), kSmallValues, {.title = "V", .precision = 2}, kUnicode),
      "V\n"
      "┌─────────┬─────────┬─────────┐\n"
      "│ S -1.50 │    0.25 │    ■    │\n"
      "├─────────┼─────────┼─────────┤\n"
      "│  -10.00 │█████████│ ■  1.00 │\n"
      "└─────────┴─────────┴─────────┘");
}

TEST(ValueGrid, LabelsAndNaN) {
  const GridShape shape{.rows = 1,
                        .cols = 3,
                        .kinds = {CellKind::Free, CellKind::Free, CellKind::Terminal},
                        .labels = {"A", "", "G"}};
  EXPECT_EQ(render_value_grid(shape, {5, kNaN, kNaN}, {.title = "", .precision = 0}, kAscii),
            "+-----+-----+-----+\n"
            "| A 5 | nan |  G  |\n"
            "+-----+-----+-----+");
}

TEST(ValueGrid, InfinityCells) {
  const GridShape shape{.rows = 1, .cols = 2, .kinds = {}, .labels = {}};
  EXPECT_EQ(render_value_grid(shape, {kInf, -kInf}, {}, kAscii),
            "+------+------+\n"
            "|  inf | -inf |\n"
            "+------+------+");
}

TEST(ValueGrid, CellWidthOptionWidensCells) {
  const GridShape shape{.rows = 1, .cols = 1, .kinds = {}, .labels = {}};
  EXPECT_EQ(render_value_grid(
                shape, {1}, {.title = "", .precision = 0, .heat = false, .cell_width = 7}, kAscii),
            "+-------+\n"
            "|     1 |\n"
            "+-------+");
  // Too narrow a request never cuts a number.
  EXPECT_EQ(
      render_value_grid(shape, {-12.5},
                        {.title = "", .precision = 1, .heat = false, .cell_width = 2}, kAscii),
      "+-------+\n"
      "| -12.5 |\n"
      "+-------+");
}

TEST(ValueGrid, HeatColourOnlyWithColourAndHeat) {
  const GridShape shape{.rows = 1, .cols = 4, .kinds = {}, .labels = {}};
  const std::vector<double> v = {0, 5, 10, kNaN};
  // heat without colour, and colour without heat: no escapes at all.
  EXPECT_EQ(render_value_grid(shape, v, {.title = "", .precision = 2, .heat = true}, kUnicode)
                .find('\x1b'),
            std::string::npos);
  EXPECT_EQ(render_value_grid(shape, v, {.title = "", .precision = 2, .heat = false}, kColour)
                .find('\x1b'),
            std::string::npos);
  const std::string heat =
      render_value_grid(shape, v, {.title = "", .precision = 0, .heat = true}, kColour);
  // Cells are 5 wide ("nan" and "10" plus padding). The minimum gets the darkest background (53,
  // dark purple) with white text (231), the maximum the brightest (220, yellow) with black text
  // (16); NaN is not coloured.
  EXPECT_NE(heat.find("\x1b[48;5;53;38;5;231m   0 \x1b[0m"), std::string::npos) << heat;
  EXPECT_NE(heat.find("\x1b[48;5;220;38;5;16m  10 \x1b[0m"), std::string::npos) << heat;
  EXPECT_NE(heat.find("│ nan │"), std::string::npos) << heat;
}

TEST(ValueGrid, ValuesAreOptional) {
  // Without values the grid shows the map: walls, terminals, the start, labels.
  const GridShape shape{.rows = 1,
                        .cols = 3,
                        .kinds = {CellKind::Start, CellKind::Wall, CellKind::Terminal},
                        .labels = {}};
  EXPECT_EQ(render_value_grid(shape, {}, {}, kAscii),
            "+---+---+---+\n"
            "| S |###| T |\n"
            "+---+---+---+");
}

TEST(ValueGrid, BadSizesAreErrors) {
  const GridShape shape{.rows = 2, .cols = 2, .kinds = {}, .labels = {}};
  EXPECT_THROW(render_value_grid(shape, {1, 2, 3}, {}, kAscii), std::invalid_argument);
  const GridShape bad_kinds{.rows = 2, .cols = 2, .kinds = {CellKind::Free}, .labels = {}};
  EXPECT_THROW(render_value_grid(bad_kinds, {1, 2, 3, 4}, {}, kAscii), std::invalid_argument);
  const GridShape negative{.rows = -1, .cols = 2, .kinds = {}, .labels = {}};
  EXPECT_THROW(render_value_grid(negative, {}, {}, kAscii), std::invalid_argument);
}

TEST(ValueGrid, EmptyGridIsJustTheTitle) {
  const GridShape shape{.rows = 0, .cols = 0, .kinds = {}, .labels = {}};
  EXPECT_EQ(render_value_grid(shape, {}, {.title = "nothing"}, kAscii), "nothing");
}

TEST(ValueGrid, AsciiModeIsPureAscii) {
  GridShape shape = small_shape();
  shape.labels = {"", "ε", "", "", "", "γ"};
  const std::string out = render_value_grid(shape, kSmallValues, {.title = "v_π"}, kAscii);
  EXPECT_TRUE(all_ascii(out)) << out;
  EXPECT_NE(out.find("eps"), std::string::npos);
}

// 2×3: free, free, terminal / start, wall, free, with ties and diagonals.
GridShape policy_shape() {
  return {.rows = 2,
          .cols = 3,
          .kinds = {CellKind::Free, CellKind::Free, CellKind::Terminal, CellKind::Start,
                    CellKind::Wall, CellKind::Free},
          .labels = {}};
}
const std::vector<std::uint16_t> kPolicy = {kUp, kLeft | kRight, 0, kUp | kDown | kLeft | kRight,
                                            0,   kUpLeft | kStay};

TEST(PolicyGrid, AsciiGolden) {
  // The widest cell is the start with a four-way tie, "S ^v<>" (6), so cells are 8 wide;
  // arrows are centred. q is the up-left diagonal, o is "stay".
  EXPECT_EQ(render_policy_grid(policy_shape(), kPolicy, "pi", kAscii),
            "pi\n"
            "+--------+--------+--------+\n"
            "|   ^    |   <>   |   T    |\n"
            "+--------+--------+--------+\n"
            "| S ^v<> |########|   qo   |\n"
            "+--------+--------+--------+");
}

TEST(PolicyGrid, UnicodeGolden) {
  EXPECT_EQ(render_policy_grid(policy_shape(), kPolicy, "π", kUnicode),
            "π\n"
            "┌────────┬────────┬────────┐\n"
            "│   ↑    │   ←→   │   ■    │\n"
            "├────────┼────────┼────────┤\n"
            "│ S ↑↓←→ │████████│   ↖o   │\n"
            "└────────┴────────┴────────┘");
}

TEST(PolicyGrid, TiesShowEveryArrow) {
  const GridShape shape{.rows = 1, .cols = 2, .kinds = {}, .labels = {}};
  EXPECT_EQ(render_policy_grid(shape, {kUp | kRight, kDownLeft | kDownRight}, "", kUnicode),
            "┌────┬────┐\n"
            "│ ↑→ │ ↙↘ │\n"
            "└────┴────┘");
  EXPECT_EQ(render_policy_grid(shape, {kUp | kRight, kDownLeft | kDownRight}, "", kAscii),
            "+----+----+\n"
            "| ^> | zc |\n"
            "+----+----+");
}

TEST(ValuePolicyGrid, AsciiGolden) {
  // Two lines per cell: the value (right-aligned), then the arrows (centred).
  const GridShape shape{
      .rows = 1, .cols = 2, .kinds = {CellKind::Free, CellKind::Terminal}, .labels = {}};
  EXPECT_EQ(render_value_policy_grid(shape, {-2.5, kNaN}, {kLeft | kDown, kUp},
                                     {.title = "", .precision = 1}, kAscii),
            "+------+------+\n"
            "| -2.5 |  T   |\n"
            "|  v<  |      |\n"
            "+------+------+");
}

TEST(ValuePolicyGrid, UnicodeGoldenWithWall) {
  const GridShape shape{
      .rows = 1, .cols = 2, .kinds = {CellKind::Wall, CellKind::Start}, .labels = {}};
  EXPECT_EQ(render_value_policy_grid(shape, {0, 3}, {0, kRight}, {.title = "q", .precision = 0},
                                     kUnicode),
            "q\n"
            "┌─────┬─────┐\n"
            "│█████│ S 3 │\n"
            "│█████│  →  │\n"
            "└─────┴─────┘");
}

TEST(SideBySide, PadsByDisplayWidth) {
  EXPECT_EQ(side_by_side({"ab\nc", "■\n\x1b[1mxy\x1b[0m\nz"}, 2),
            "ab  ■\n"
            "c   \x1b[1mxy\x1b[0m\n"
            "    z");
  EXPECT_EQ(side_by_side({}, 2), "");
  EXPECT_EQ(side_by_side({"a\n", "b"}, 0), "ab");
}

TEST(SideBySide, GridsInARow) {
  const GridShape shape{.rows = 1, .cols = 1, .kinds = {}, .labels = {}};
  const std::string a = render_value_grid(shape, {1}, {.title = "k = 0", .precision = 0}, kUnicode);
  const std::string b =
      render_value_grid(shape, {-2}, {.title = "k = 1", .precision = 0}, kUnicode);
  EXPECT_EQ(side_by_side({a, b}, 3),
            "k = 0   k = 1\n"
            "┌───┐   ┌────┐\n"
            "│ 1 │   │ -2 │\n"
            "└───┘   └────┘");
}


// --- Grids too large to draw: summaries ---------------------------------------------------------

// rows × cols free cells with v(r, c) = c.
std::vector<double> column_values(int rows, int cols) {
  std::vector<double> v;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) v.push_back(c);
  }
  return v;
}

int widest_line(const std::string& text) {
  int width = 0;
  for (const std::string& line : split_lines(text)) width = std::max(width, display_width(line));
  return width;
}

TEST(GridLimits, MayFitFromTheShapeAlone) {
  // A cell needs 3 columns with its border: 33 cells make 100 columns, 34 make 103.
  EXPECT_TRUE(grid_may_fit({.rows = 1, .cols = 33, .kinds = {}, .labels = {}}, {}));
  EXPECT_FALSE(grid_may_fit({.rows = 1, .cols = 34, .kinds = {}, .labels = {}}, {}));
  // One line a cell and one a border: 99 rows make 199 lines, 100 make 201.
  EXPECT_TRUE(grid_may_fit({.rows = 99, .cols = 1, .kinds = {}, .labels = {}}, {}));
  EXPECT_FALSE(grid_may_fit({.rows = 100, .cols = 1, .kinds = {}, .labels = {}}, {}));
  // Two lines a cell (value and arrows): 66 rows make 199 lines, 67 make 202.
  EXPECT_TRUE(grid_may_fit({.rows = 66, .cols = 1, .kinds = {}, .labels = {}}, {}, 2));
  EXPECT_FALSE(grid_may_fit({.rows = 67, .cols = 1, .kinds = {}, .labels = {}}, {}, 2));
  EXPECT_TRUE(grid_may_fit({.rows = 100, .cols = 1000, .kinds = {}, .labels = {}},
                           {.max_width = 0, .max_height = 0}));
}

TEST(ValueSummary, AsciiGolden) {
  // 2 × 40, v = column: too wide for boxes (at least 121 columns). Blocks of 2 × 1 cells (a
  // character is about twice as tall as wide); the digit of column c is ⌊10 c / 39⌋.
  const GridShape shape{.rows = 2, .cols = 40, .kinds = {}, .labels = {}};
  const std::string expected =
      "V: 2 x 40 grid, too large to draw in 100 columns and 200 lines: a summary\n"
      "  values from 0.00 at (0,0) to 39.00 at (0,39); 0 walls, 0 terminals\n"
      "  heat view, a digit per block of 2 x 1 cells: its mean, 0 (lowest tenth) to 9 (highest)\n"
      "  +----------------------------------------+\n"
      "  |0000111122223333444455556666777788889999|\n"
      "  +----------------------------------------+";
  EXPECT_EQ(render_value_summary(shape, column_values(2, 40), "V", {}, kAscii), expected);
  // The grid renderer hands over to the summary when the boxes do not fit.
  EXPECT_EQ(render_value_grid(shape, column_values(2, 40), {.title = "V", .precision = 2}, kAscii),
            expected);
  EXPECT_TRUE(all_ascii(expected));
}

TEST(ValueSummary, DrawnInFullWithoutLimits) {
  const GridShape shape{.rows = 2, .cols = 40, .kinds = {}, .labels = {}};
  const std::string full =
      render_value_grid(shape, column_values(2, 40),
                        {.title = "", .precision = 0, .limits = {.max_width = 0, .max_height = 0}},
                        kAscii);
  // 40 cells of " 39 " (4 columns) and 41 borders.
  EXPECT_EQ(widest_line(full), 40 * 5 + 1);
}

TEST(ValueSummary, WidthCheckedAfterFormatting) {
  // 20 cells fit the shape test (61 columns) but "-1000.00" makes cells 10 wide: 221 columns.
  const GridShape shape{.rows = 1, .cols = 20, .kinds = {}, .labels = {}};
  const std::vector<double> v(20, -1000.0);
  const std::string grid = render_value_grid(shape, v, {.title = "V"}, kAscii);
  EXPECT_EQ(split_lines(grid).front(),
            "V: 1 x 20 grid, too large to draw in 100 columns and 200 lines: a summary");
  EXPECT_LE(widest_line(grid), 100);
}

TEST(ValueSummary, WallsTerminalsAndMissingValues) {
  // 2 × 40: columns 0-1 walls, column 39 terminal with NaN, the rest v = column.
  GridShape shape{.rows = 2, .cols = 40, .kinds = {}, .labels = {}};
  shape.kinds.assign(80, CellKind::Free);
  std::vector<double> v = column_values(2, 40);
  for (int r = 0; r < 2; ++r) {
    shape.kinds[static_cast<std::size_t>(r * 40)] = CellKind::Wall;
    shape.kinds[static_cast<std::size_t>(r * 40 + 1)] = CellKind::Wall;
    shape.kinds[static_cast<std::size_t>(r * 40 + 39)] = CellKind::Terminal;
    v[static_cast<std::size_t>(r * 40 + 39)] = kNaN;
  }
  const std::vector<std::string> lines =
      split_lines(render_value_summary(shape, v, "V", {}, kAscii));
  ASSERT_EQ(lines.size(), 6u);
  // The range is over columns 2 … 38: digits ⌊10 (c − 2) / 36⌋, then the NaN terminal.
  EXPECT_EQ(lines[1], "  values from 2.00 at (0,2) to 38.00 at (0,38); 4 walls, 2 terminals");
  EXPECT_EQ(lines[4], "  |##0000111122233334445555666677788889999.|");
}

TEST(ValueSummary, AMillionCellsFitTheTerminal) {
  // v(r, c) = −(distance to the far corner) on 1000 × 1000, as v* of the open gridworld.
  const int n = 1000;
  const GridShape shape{.rows = n, .cols = n, .kinds = {}, .labels = {}};
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n) * n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) v.push_back(-((n - 1 - r) + (n - 1 - c)));
  }
  const std::string text = render_value_grid(shape, v, {.title = "v*", .heat = true}, kUnicode);
  const std::vector<std::string> lines = split_lines(text);
  EXPECT_LE(widest_line(text), 100);
  EXPECT_LE(lines.size(), 50u);
  EXPECT_EQ(lines[0], "v*: 1000 × 1000 grid, too large to draw in 100 columns and 200 lines: a summary");
  EXPECT_EQ(lines[1],
            "  values from -1998.00 at (0,0) to 0.00 at (999,999); 0 walls, 0 terminals");
  // Blocks of 25 × 11 cells (40 rows of 91 characters): the top-left block is the lowest tenth,
  // the bottom-right block the highest.
  EXPECT_EQ(lines[2],
            "  heat view, a digit per block of 25 × 11 cells: its mean, 0 (lowest tenth) to 9 "
            "(highest)");
  EXPECT_EQ(lines.size(), 3u + 40u + 2u);
  const std::string& top = lines[4];
  const std::string& bottom = lines[lines.size() - 2];
  EXPECT_EQ(display_width(top), 2 + 91 + 2);
  EXPECT_EQ(top.substr(0, 2 + 3 + 1), "  │0");   // "│" is 3 bytes
  EXPECT_EQ(bottom.substr(bottom.size() - 4), "9│");
  // With colour every digit gets its heat background.
  const std::string coloured = render_value_grid(shape, v, {.title = "v*", .heat = true}, kColour);
  EXPECT_NE(coloured.find("\x1b[48;5;"), std::string::npos);
}

TEST(PolicySummary, AsciiGolden) {
  // 2 × 40: columns 0-19 go right, columns 20-38 tie down and right, column 39 is terminal.
  // The counts give each tied arrow its cell; the view marks the tied blocks with '*'.
  GridShape shape{.rows = 2, .cols = 40, .kinds = {}, .labels = {}};
  shape.kinds.assign(80, CellKind::Free);
  std::vector<std::uint16_t> arrows(80, kRight);
  for (int r = 0; r < 2; ++r) {
    for (int c = 20; c < 39; ++c) arrows[static_cast<std::size_t>(r * 40 + c)] = kDown | kRight;
    shape.kinds[static_cast<std::size_t>(r * 40 + 39)] = CellKind::Terminal;
  }
  const std::string expected =
      "pi: 2 x 40 grid, too large to draw in 100 columns and 200 lines: a summary\n"
      "  cells per arrow: v 38, > 78; 38 cells with tied arrows\n"
      "  view, a character per block of 2 x 1 cells: its most common arrows (* several tied)\n"
      "  +----------------------------------------+\n"
      "  |>>>>>>>>>>>>>>>>>>>>*******************T|\n"
      "  +----------------------------------------+";
  EXPECT_EQ(render_policy_summary(shape, arrows, "pi", {}, kAscii), expected);
  EXPECT_EQ(render_policy_grid(shape, arrows, "pi", kAscii), expected);
}

TEST(PolicySummary, MostCommonArrowSetOfABlock) {
  // 4 × 80 in blocks of 2 × 1 (two cells each), left everywhere except in the first three blocks.
  GridShape shape{.rows = 4, .cols = 80, .kinds = {}, .labels = {}};
  std::vector<std::uint16_t> arrows(320, kLeft);
  arrows[0] = kUp;               // block (0, 0): up and left once each: the smaller mask, ^
  arrows[80 + 1] = kUp;          // block (0, 1): left and up: ^ again
  arrows[2] = kUp | kDown;       // block (0, 2): both cells tie up and down: *
  arrows[80 + 2] = kUp | kDown;
  const std::vector<std::string> lines =
      split_lines(render_policy_summary(shape, arrows, "", {}, kAscii));
  ASSERT_EQ(lines.size(), 7u);  // heading, counts, legend, border, 2 rows, border
  EXPECT_EQ(lines[1], "  cells per arrow: ^ 4, v 2, < 316; 2 cells with tied arrows");
  EXPECT_EQ(lines[4].substr(0, 6), "  |^^*");
  EXPECT_EQ(lines[5], "  |" + std::string(80, '<') + "|");
}

TEST(PolicySummary, ValuePolicyGridFallsBackToTheValueSummary) {
  const GridShape shape{.rows = 2, .cols = 40, .kinds = {}, .labels = {}};
  const std::vector<std::uint16_t> arrows(80, kUp);
  EXPECT_EQ(render_value_policy_grid(shape, column_values(2, 40), arrows, {.title = "V"}, kAscii),
            render_value_summary(shape, column_values(2, 40), "V", {}, kAscii));
}

}  // namespace
}  // namespace rl::text
