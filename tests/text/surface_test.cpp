#include "lessons/text/surface.hpp"

#include "lessons/text/grid.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace rl::text {
namespace {

constexpr Style kAscii{.unicode = false, .color = false};
constexpr Style kUnicode{.unicode = true, .color = false};
constexpr Style kColour{.unicode = true, .color = true};

// Rows v in [0, 2] (centres 0.5, 1.5), columns x in [0, 3] (centres 0.5, 1.5, 2.5).
const SurfaceAxis kRows{.name = "v", .low = 0.0, .high = 2.0, .cells = 2, .precision = 1};
const SurfaceAxis kCols{.name = "x", .low = 0.0, .high = 3.0, .cells = 3, .precision = 1};

TEST(Surface, AxisCentres) {
  EXPECT_EQ(axis_centres(kCols), (std::vector<double>{0.5, 1.5, 2.5}));
}

TEST(Surface, ACentreAtZeroIsExactlyZero) {
  // −0.2 + 4.5 × 0.4/9 is −1.4e-17 in floating point: it must print as 0.000, not -0.000.
  const SurfaceAxis axis{.name = "theta", .low = -0.2, .high = 0.2, .cells = 9, .precision = 3};
  EXPECT_EQ(axis_centres(axis)[4], 0.0);
}

TEST(Surface, AsciiGoldenWithTheLargestRowOnTop) {
  // Cell width = widest value (1) + 1; the middle column label would overlap the first, so only
  // the first and last are drawn, right-aligned under their cells.
  const std::string expected =
      "v\n"
      " +1.5 | 1 2 3\n"
      " +0.5 | 4 5 6\n"
      "      +------\n"
      "      0.5 2.5  x";
  EXPECT_EQ(render_surface(kRows, kCols, {1, 2, 3, 4, 5, 6},
                           {.title = "", .precision = 0, .heat = false}, kAscii),
            expected);
}

TEST(Surface, UnicodeWithTitleAndAllThreeLabels) {
  const std::string expected =
      "pi(right)\n"
      "v\n"
      " +1.5 │  0.10  0.20  0.30\n"
      " +0.5 │ -0.40  0.50  0.60\n"
      "      └──────────────────\n"
      "          0.5   1.5   2.5  x";
  EXPECT_EQ(render_surface(kRows, kCols, {0.1, 0.2, 0.3, -0.4, 0.5, 0.6},
                           {.title = "pi(right)", .precision = 2, .heat = true}, kUnicode),
            expected);
}

TEST(Surface, HeatPaintsTheLowestAndHighestWithTheEndsOfThePalette) {
  const std::string s = render_surface(kRows, kCols, {0, 1, 2, 3, 4, 5},
                                       {.title = "", .precision = 0, .heat = true}, kColour);
  EXPECT_NE(s.find("\x1b[" + heat_sgr(0, 0, 5) + "m 0"), std::string::npos);
  EXPECT_NE(s.find("\x1b[" + heat_sgr(5, 0, 5) + "m 5"), std::string::npos);
  EXPECT_EQ(heat_sgr(0, 0, 5).substr(0, 7), "48;5;53");   // dark purple
  EXPECT_EQ(heat_sgr(5, 0, 5).substr(0, 8), "48;5;220");  // yellow
}

TEST(Surface, CsvListsEveryCellWithItsCentres) {
  EXPECT_EQ(surface_csv(kRows, kCols, {1, 2, 3, 4, 5, 6}, "q"),
            "v,x,q\n1.5,0.5,1\n1.5,1.5,2\n1.5,2.5,3\n0.5,0.5,4\n0.5,1.5,5\n0.5,2.5,6\n");
}

TEST(Surface, RejectsMismatchedSizesAndEmptyAxes) {
  EXPECT_THROW(render_surface(kRows, kCols, {1, 2, 3}, {}, kAscii), std::invalid_argument);
  SurfaceAxis empty = kCols;
  empty.cells = 0;
  EXPECT_THROW(axis_centres(empty), std::invalid_argument);
  SurfaceAxis reversed = kCols;
  reversed.low = 4.0;
  EXPECT_THROW(render_surface(kRows, reversed, {1, 2, 3, 4, 5, 6}, {}, kAscii),
               std::invalid_argument);
}

}  // namespace
}  // namespace rl::text
