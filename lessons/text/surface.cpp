#include "lessons/text/surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lessons/text/grid.hpp"

namespace rl::text {

namespace {

void check_axis(const SurfaceAxis& axis) {
  if (axis.cells < 1)
    throw std::invalid_argument(
        fmt::format("surface axis '{}': cells = {} must be ≥ 1", axis.name, axis.cells));
  if (!(axis.low < axis.high))
    throw std::invalid_argument(fmt::format("surface axis '{}': low = {} must be below high = {}",
                                            axis.name, axis.low, axis.high));
}

}  // namespace

std::vector<double> axis_centres(const SurfaceAxis& axis) {
  check_axis(axis);
  std::vector<double> centres;
  const double width = (axis.high - axis.low) / axis.cells;
  for (int i = 0; i < axis.cells; ++i) {
    const double c = axis.low + (i + 0.5) * width;
    // A centre that should be 0 comes out as ±1e-17 and would print as "-0.00".
    centres.push_back(std::abs(c) < 1e-9 * width ? 0.0 : c);
  }
  return centres;
}

std::string render_surface(const SurfaceAxis& rows, const SurfaceAxis& cols,
                           const std::vector<double>& values, const SurfaceOptions& options,
                           const Style& style) {
  const std::vector<double> row_centres = axis_centres(rows);
  const std::vector<double> col_centres = axis_centres(cols);
  const std::size_t n = static_cast<std::size_t>(rows.cells) * static_cast<std::size_t>(cols.cells);
  if (values.size() != n)
    throw std::invalid_argument(fmt::format("render_surface: {} values for a {}×{} grid",
                                            values.size(), rows.cells, cols.cells));

  // Cells: the widest formatted value, one space before it.
  std::vector<std::string> cells;
  int width = 1;
  double low = 0.0, high = 0.0;
  bool any = false;
  for (double v : values) {
    cells.push_back(format_number(v, options.precision));
    width = std::max(width, display_width(cells.back()));
    if (!std::isfinite(v)) continue;
    low = any ? std::min(low, v) : v;
    high = any ? std::max(high, v) : v;
    any = true;
  }
  const int cell_width = width + 1;

  std::vector<std::string> row_labels;
  int label_width = 0;
  for (double c : row_centres) {
    row_labels.push_back(fmt::format("{:+.{}f}", c, rows.precision));
    label_width = std::max(label_width, display_width(row_labels.back()));
  }

  std::string out;
  if (!options.title.empty()) out += styled_text(options.title, style) + "\n";
  out += styled_text(rows.name, style) + "\n";
  const std::string bar = style.unicode ? "│" : "|";
  for (int r = 0; r < rows.cells; ++r) {
    // Row 0 is the top: the largest centre.
    out += " " + pad_left(row_labels[static_cast<std::size_t>(rows.cells - 1 - r)], label_width) +
           " " + bar;
    for (int c = 0; c < cols.cells; ++c) {
      const std::size_t i = static_cast<std::size_t>(r * cols.cells + c);
      std::string cell = pad_left(cells[i], cell_width);
      if (options.heat && any) cell = paint(cell, heat_sgr(values[i], low, high), style);
      out += cell;
    }
    out += "\n";
  }
  const int indent = label_width + 2;  // the leading space, the label, the space before │
  out += std::string(static_cast<std::size_t>(indent), ' ') + (style.unicode ? "└" : "+") +
         repeat(style.unicode ? "─" : "-", cell_width * cols.cells) + "\n";

  // Column labels right-aligned under the first, middle and last cells.
  const std::size_t line_width =
      static_cast<std::size_t>(indent + 1 + cell_width * cols.cells + 12);
  std::string labels(line_width, ' ');
  std::size_t used_to = 0;
  for (int c : {0, cols.cells / 2, cols.cells - 1}) {
    const std::string text =
        fmt::format("{:.{}f}", col_centres[static_cast<std::size_t>(c)], cols.precision);
    const std::size_t end = static_cast<std::size_t>(indent + 1 + cell_width * (c + 1));
    const std::size_t start = end - std::min(end, text.size());
    if (start < used_to && c != 0) continue;  // too narrow: skip a label rather than overlap
    labels.replace(start, text.size(), text);
    used_to = end + 1;
  }
  while (!labels.empty() && labels.back() == ' ') labels.pop_back();
  out += labels + "  " + styled_text(cols.name, style);
  return out;
}

std::string surface_csv(const SurfaceAxis& rows, const SurfaceAxis& cols,
                        const std::vector<double>& values, const std::string& value_name) {
  const std::vector<double> row_centres = axis_centres(rows);
  const std::vector<double> col_centres = axis_centres(cols);
  if (values.size() != row_centres.size() * col_centres.size())
    throw std::invalid_argument("surface_csv: the values do not match the axes");
  std::string csv = rows.name + "," + cols.name + "," + value_name + "\n";
  for (int r = 0; r < rows.cells; ++r)
    for (int c = 0; c < cols.cells; ++c)
      csv += fmt::format("{},{},{}\n", row_centres[static_cast<std::size_t>(rows.cells - 1 - r)],
                         col_centres[static_cast<std::size_t>(c)],
                         values[static_cast<std::size_t>(r * cols.cells + c)]);
  return csv;
}

}  // namespace rl::text
