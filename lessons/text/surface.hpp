// A function of two continuous variables drawn as a grid of numbers, e.g. a value function over
// (θ, θ̇) or a policy's probability of "right" over a slice of CartPole's state space.
//
//   π(right | θ, θ̇)
//   θ̇
//    +1.75 │ 0.02 0.05 0.31 0.88 0.99
//    +0.25 │ 0.01 0.03 0.12 0.70 0.97      rows: the row variable, largest at the top
//    -1.25 │ 0.00 0.01 0.04 0.35 0.90
//          └─────────────────────────
//            -0.16       0.00     0.16  θ   columns: labels at the first, middle and last centre
//
// Each cell is the value at the centre of its box: low + (i + ½)(high − low)/cells. With
// options.heat and style.color every number gets a background from the value-grid palette
// (dark purple for the lowest value of the grid, yellow for the highest). As every renderer of
// rl::text, it returns lines joined by '\n' without a trailing newline; in ASCII style the title
// and axis names go through to_ascii.
#pragma once

#include <string>
#include <vector>

#include "lessons/text/style.hpp"

namespace rl::text {

struct SurfaceAxis {
  std::string name;  // e.g. "theta (rad)"
  double low = 0.0;  // the grid spans [low, high], cut into `cells` equal boxes
  double high = 1.0;
  int cells = 10;     // ≥ 1
  int precision = 2;  // of the axis labels
};

// The centre of each box of the axis, in increasing order.
std::vector<double> axis_centres(const SurfaceAxis& axis);

struct SurfaceOptions {
  std::string title;
  int precision = 2;  // of the values
  bool heat = true;
};

// `values` is row-major with rows.cells × cols.cells entries; row 0 is the TOP row, which holds
// the row variable's largest centre (so "up" means larger, as on a plot). Throws
// std::invalid_argument if the sizes do not match or an axis has no cells or low ≥ high.
std::string render_surface(const SurfaceAxis& rows, const SurfaceAxis& cols,
                           const std::vector<double>& values, const SurfaceOptions& options,
                           const Style& style);

// The same data as CSV: "<rows.name>,<cols.name>,<value_name>" then one line per cell.
std::string surface_csv(const SurfaceAxis& rows, const SurfaceAxis& cols,
                        const std::vector<double>& values, const std::string& value_name);

}  // namespace rl::text
