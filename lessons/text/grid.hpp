// Gridworld pictures: value grids, policy grids (arrows), and both in one view.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lessons/text/style.hpp"

namespace rl::text {

enum class CellKind : std::uint8_t { Free, Wall, Terminal, Start };

// What is drawn where: rows × cols cells, row-major, each with a kind and an optional short label
// ("A", "B'", "G") that is shown instead of / beside the value.
struct GridShape {
  int rows = 0;
  int cols = 0;
  std::vector<CellKind> kinds;      // rows*cols; empty means all Free
  std::vector<std::string> labels;  // rows*cols; empty means none
};

// Directions as bit flags, so ties show several arrows.
enum Direction : std::uint16_t {
  kUp = 1 << 0,
  kDown = 1 << 1,
  kLeft = 1 << 2,
  kRight = 1 << 3,
  kUpLeft = 1 << 4,
  kUpRight = 1 << 5,
  kDownLeft = 1 << 6,
  kDownRight = 1 << 7,
  kStay = 1 << 8,
};

// How large a drawing may get. A grid whose drawing would be wider than max_width columns or
// taller than max_height lines is summarised instead of drawn cell by cell (see
// render_value_summary and render_policy_summary). 0 means no limit.
struct GridLimits {
  int max_width = 100;   // terminal columns
  int max_height = 200;  // lines
};

struct ValueGridOptions {
  std::string title;
  int precision = 2;
  bool heat = false;   // ANSI 256 background by value (only when style.color)
  int cell_width = 0;  // inner cell width; 0 (or too small for the text): chosen from the data
  GridLimits limits{};
};

// A box-drawn grid (or +---+ in ASCII) with one value per cell. Walls are filled (█ / #),
// terminals show ■ / T unless they hold a value, the start is marked. NaN/Inf print as nan/inf.
//
//   ┌─────────┬─────────┬─────────┐    Values are right-aligned, so decimal points line up.
//   │ S -1.50 │    0.25 │    ■    │    A marker sits left of the value: S for the start, ■ / T
//   ├─────────┼─────────┼─────────┤    for a terminal; a terminal whose value is NaN shows only
//   │  -10.00 │█████████│ ■  1.00 │    the marker. A label from GridShape.labels replaces the
//   └─────────┴─────────┴─────────┘    marker. Cells are the widest text plus a space each side.
//
// `values` may be empty (the map alone). With options.heat and style.color each cell gets an
// ANSI 256 background from dark purple (lowest finite value) to yellow (highest) and a black or
// white foreground, whichever reads better. Sizes that do not match rows*cols throw
// std::invalid_argument. A grid too large for options.limits comes out as render_value_summary.
std::string render_value_grid(const GridShape& shape, const std::vector<double>& values,
                              const ValueGridOptions& options, const Style& style);

// Arrows per cell from direction bit masks, several arrows for ties: ↑ ↓ ← → ↖ ↗ ↙ ↘ and o for
// stay in Unicode; ^ v < > and, for the diagonals, the letters q e z c (their places on a QWERTY
// keyboard around s) in ASCII. Walls and terminals are marked as in the value grid. Ties are
// listed in the order of the bits above ("↑→", "^v<>"); cells are wide enough for the widest.
// A grid too large for `limits` comes out as render_policy_summary.
std::string render_policy_grid(const GridShape& shape, const std::vector<std::uint16_t>& arrows,
                               const std::string& title, const Style& style,
                               const GridLimits& limits = {});

// Value and arrows in each cell: two text lines per cell, the value line as in the value grid,
// then the arrows, centred. A grid too large for options.limits comes out as the value summary.
std::string render_value_policy_grid(const GridShape& shape, const std::vector<double>& values,
                                     const std::vector<std::uint16_t>& arrows,
                                     const ValueGridOptions& options, const Style& style);

// Whether a box drawing of `shape` can fit `limits` at all, judged from the shape alone: a cell
// takes at least 3 columns with its border and `lines_per_cell` + 1 lines. Cheap (no cell is
// formatted), so callers can skip drawing attempts that cannot fit.
bool grid_may_fit(const GridShape& shape, const GridLimits& limits, int lines_per_cell = 1);

// A summary of a grid too large to draw cell by cell: the title, the shape, the range of the
// finite values (with the first cell of the lowest and of the highest), the numbers of walls and
// terminals, and a down-sampled heat view within the limits: one character per block of cells,
// the digit 0 … 9 of the block's mean value on the scale from the lowest to the highest value
// (0: the lowest tenth), '#' for a block of walls only and '.' for a block without a finite
// value; with style.color the heat palette as its background.
//
//   v*: 1000 × 1000 grid, too large to draw in 100 columns and 200 lines: a summary
//     values from -1998.00 at (0,0) to 0.00 at (999,999); 0 walls, 1 terminals
//     heat view, a digit per block of 25 × 11 cells: its mean, 0 (lowest tenth) to 9 (highest)
//     ┌──────────…┐
//     │0000111122…│
std::string render_value_summary(const GridShape& shape, const std::vector<double>& values,
                                 const std::string& title, const GridLimits& limits,
                                 const Style& style);

// The same for a policy: how many cells take each direction (a tie counts for each of its
// arrows) and how many have ties, and a down-sampled view whose character per block shows its
// most common set of arrows: the arrow when it is one, '*' for several tied arrows (equal
// counts: the smaller bit mask), '#' for walls only, '■' / 'T' for terminals only and ' ' for a
// block without arrows.
std::string render_policy_summary(const GridShape& shape, const std::vector<std::uint16_t>& arrows,
                                  const std::string& title, const GridLimits& limits,
                                  const Style& style);

// The ANSI SGR parameters ("48;5;B;38;5;F") of the heat palette for `value` on the scale
// [low, high]: a background from dark purple (low) to yellow (high) and a readable foreground.
// Empty for a non-finite value. Use with paint().
std::string heat_sgr(double value, double low, double high);

// Places several rendered blocks side by side, separated by `gap` spaces, each block padded to
// its widest line (used for "k = 0   k = 1   k = 2" sequences).
std::string side_by_side(const std::vector<std::string>& blocks, int gap = 2);

}  // namespace rl::text
