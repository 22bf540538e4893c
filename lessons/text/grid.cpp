#include "lessons/text/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

namespace rl::text {

namespace {

// The text inside one cell, before padding: a prefix (a label or a marker) and a body (a value
// or arrows).
struct CellText {
  std::string prefix;
  std::string body;
};

int cell_count(const GridShape& shape) {
  return shape.rows * shape.cols;
}

// The value of a cell; NaN when no values are given.
double value_at(const std::vector<double>& values, int cell) {
  return values.empty() ? std::numeric_limits<double>::quiet_NaN()
                        : values[static_cast<std::size_t>(cell)];
}

void check_size(const char* what, std::size_t size, const GridShape& shape, bool may_be_empty) {
  const auto expected = static_cast<std::size_t>(cell_count(shape));
  if (size == expected || (may_be_empty && size == 0)) return;
  throw std::invalid_argument(
      fmt::format("grid: {} has {} entries, expected rows*cols = {}*{} = {}{}", what, size,
                  shape.rows, shape.cols, expected, may_be_empty ? " (or none)" : ""));
}

void check_shape(const GridShape& shape) {
  if (shape.rows < 0 || shape.cols < 0) {
    throw std::invalid_argument(
        fmt::format("grid: rows = {} and cols = {} must be >= 0", shape.rows, shape.cols));
  }
  check_size("kinds", shape.kinds.size(), shape, true);
  check_size("labels", shape.labels.size(), shape, true);
}

CellKind kind_of(const GridShape& shape, int cell) {
  return shape.kinds.empty() ? CellKind::Free : shape.kinds[static_cast<std::size_t>(cell)];
}

// The label of a cell, or the marker of its kind: "S" for the start, ■ / T for a terminal.
std::string cell_prefix(const GridShape& shape, int cell, const Style& style) {
  if (!shape.labels.empty() && !shape.labels[static_cast<std::size_t>(cell)].empty()) {
    return styled_text(shape.labels[static_cast<std::size_t>(cell)], style);
  }
  switch (kind_of(shape, cell)) {
    case CellKind::Start:
      return "S";
    case CellKind::Terminal:
      return style.unicode ? "■" : "T";
    default:
      return "";
  }
}

// A terminal whose value is NaN shows only its marker.
std::string value_body(const GridShape& shape, const std::vector<double>& values, int cell,
                       int precision) {
  if (values.empty()) return "";
  const double v = value_at(values, cell);
  if (kind_of(shape, cell) == CellKind::Terminal && std::isnan(v)) return "";
  return format_number(v, precision);
}

std::string arrow_glyphs(std::uint16_t mask, const Style& style) {
  static const char* const kUnicode[] = {"↑", "↓", "←", "→", "↖", "↗", "↙", "↘", "o"};
  static const char* const kAscii[] = {"^", "v", "<", ">", "q", "e", "z", "c", "o"};
  std::string glyphs;
  for (int bit = 0; bit < 9; ++bit) {
    if (mask & (1u << bit)) glyphs += style.unicode ? kUnicode[bit] : kAscii[bit];
  }
  return glyphs;
}

std::string arrow_body(const GridShape& shape, const std::vector<std::uint16_t>& arrows, int cell,
                       const Style& style) {
  if (arrows.empty() || kind_of(shape, cell) == CellKind::Terminal) return "";
  return arrow_glyphs(arrows[static_cast<std::size_t>(cell)], style);
}

int text_width(const CellText& text) {
  const int prefix = display_width(text.prefix);
  const int body = display_width(text.body);
  return prefix + body + (prefix > 0 && body > 0 ? 1 : 0);
}

// A value cell: the prefix on the left, the value right-aligned (so decimal points line up);
// a prefix alone is centred.
std::string value_content(const CellText& text, int width) {
  if (text.body.empty()) return pad_center(text.prefix, width);
  if (text.prefix.empty()) return pad_left(text.body, width);
  return text.prefix + pad_left(text.body, width - display_width(text.prefix));
}

// An arrow cell: prefix and arrows together, centred.
std::string arrow_content(const CellText& text, int width) {
  const std::string joined = text.prefix.empty() || text.body.empty()
                                 ? text.prefix + text.body
                                 : text.prefix + " " + text.body;
  return pad_center(joined, width);
}

// --- heat colour ------------------------------------------------------------------------------

// From dark purple through teal and green to yellow (close to the viridis map).
constexpr int kHeatRamp[] = {53, 54, 61, 67, 31, 37, 36, 72, 78, 114, 149, 184, 220};

// Black or white text, whichever reads better on the xterm 256-colour `background`.
int readable_foreground(int background) {
  double r = 0, g = 0, b = 0;
  if (background >= 16 && background <= 231) {
    const int levels[] = {0, 95, 135, 175, 215, 255};
    const int i = background - 16;
    r = levels[i / 36];
    g = levels[(i / 6) % 6];
    b = levels[i % 6];
  } else if (background >= 232) {
    r = g = b = 8 + 10 * (background - 232);
  }
  const double luminance = 0.299 * r + 0.587 * g + 0.114 * b;
  return luminance > 128 ? 16 : 231;
}

struct HeatScale {
  bool active = false;
  double low = 0.0;
  double high = 0.0;
};

// The range of the finite values of the non-wall cells.
HeatScale heat_scale(const GridShape& shape, const std::vector<double>& values, bool wanted) {
  HeatScale scale;
  if (!wanted) return scale;
  for (std::size_t cell = 0; cell < values.size(); ++cell) {
    const double v = values[cell];
    if (!std::isfinite(v) || kind_of(shape, static_cast<int>(cell)) == CellKind::Wall) continue;
    if (!scale.active) scale.low = scale.high = v;
    scale.low = std::min(scale.low, v);
    scale.high = std::max(scale.high, v);
    scale.active = true;
  }
  return scale;
}

std::string heat_colour(const HeatScale& scale, double v) {
  if (!scale.active || !std::isfinite(v)) return "";
  return heat_sgr(v, scale.low, scale.high);
}

// --- the box ----------------------------------------------------------------------------------

struct BoxGlyphs {
  const char* horizontal;
  const char* vertical;
  const char* top[3];  // left, junction, right
  const char* middle[3];
  const char* bottom[3];
};

const BoxGlyphs& box_glyphs(const Style& style) {
  static const BoxGlyphs kUnicode{"─", "│", {"┌", "┬", "┐"}, {"├", "┼", "┤"}, {"└", "┴", "┘"}};
  static const BoxGlyphs kAscii{"-", "|", {"+", "+", "+"}, {"+", "+", "+"}, {"+", "+", "+"}};
  return style.unicode ? kUnicode : kAscii;
}

std::string rule(const char* const ends[3], const char* horizontal, int cols, int width) {
  std::string line = ends[0];
  for (int c = 0; c < cols; ++c) {
    if (c > 0) line += ends[1];
    line += repeat(horizontal, width);
  }
  return line + ends[2];
}

// Draws the grid: cells[cell] holds the cell's text lines, each exactly `width` columns wide.
std::string draw_box(const GridShape& shape, const std::vector<std::vector<std::string>>& cells,
                     int width, const std::string& title, const Style& style) {
  const BoxGlyphs& g = box_glyphs(style);
  std::vector<std::string> lines;
  if (!title.empty()) lines.push_back(paint(styled_text(title, style), "1", style));
  if (cell_count(shape) == 0) return join_lines(lines);
  const std::size_t height = cells[0].size();
  lines.push_back(rule(g.top, g.horizontal, shape.cols, width));
  for (int r = 0; r < shape.rows; ++r) {
    if (r > 0) lines.push_back(rule(g.middle, g.horizontal, shape.cols, width));
    for (std::size_t k = 0; k < height; ++k) {
      std::string line = g.vertical;
      for (int c = 0; c < shape.cols; ++c) {
        line += cells[static_cast<std::size_t>(r * shape.cols + c)][k];
        line += g.vertical;
      }
      lines.push_back(line);
    }
  }
  lines.push_back(rule(g.bottom, g.horizontal, shape.cols, width));
  return join_lines(lines);
}

std::string wall_fill(int width, const Style& style) {
  return repeat(style.unicode ? "█" : "#", width);
}

// Inner width of a cell: the widest content plus a space on each side, or the requested width
// when that is wider.
int inner_width(int widest_content, int requested) {
  return std::max(widest_content + 2, requested);
}

}  // namespace

std::string render_value_grid(const GridShape& shape, const std::vector<double>& values,
                              const ValueGridOptions& options, const Style& style) {
  check_shape(shape);
  check_size("values", values.size(), shape, true);
  const int n = cell_count(shape);
  std::vector<CellText> texts;
  int widest = 0;
  for (int cell = 0; cell < n; ++cell) {
    texts.push_back(
        {cell_prefix(shape, cell, style), value_body(shape, values, cell, options.precision)});
    if (kind_of(shape, cell) != CellKind::Wall) widest = std::max(widest, text_width(texts.back()));
  }
  const int width = inner_width(widest, options.cell_width);
  const HeatScale scale = heat_scale(shape, values, options.heat && style.color);
  std::vector<std::vector<std::string>> cells;
  for (int cell = 0; cell < n; ++cell) {
    if (kind_of(shape, cell) == CellKind::Wall) {
      cells.push_back({wall_fill(width, style)});
      continue;
    }
    const std::string inner =
        " " + value_content(texts[static_cast<std::size_t>(cell)], width - 2) + " ";
    cells.push_back({paint(inner, heat_colour(scale, value_at(values, cell)), style)});
  }
  return draw_box(shape, cells, width, options.title, style);
}

std::string render_policy_grid(const GridShape& shape, const std::vector<std::uint16_t>& arrows,
                               const std::string& title, const Style& style) {
  check_shape(shape);
  check_size("arrows", arrows.size(), shape, true);
  const int n = cell_count(shape);
  std::vector<CellText> texts;
  int widest = 0;
  for (int cell = 0; cell < n; ++cell) {
    texts.push_back({cell_prefix(shape, cell, style), arrow_body(shape, arrows, cell, style)});
    if (kind_of(shape, cell) != CellKind::Wall) widest = std::max(widest, text_width(texts.back()));
  }
  const int width = inner_width(widest, 0);
  std::vector<std::vector<std::string>> cells;
  for (int cell = 0; cell < n; ++cell) {
    if (kind_of(shape, cell) == CellKind::Wall) {
      cells.push_back({wall_fill(width, style)});
    } else {
      cells.push_back(
          {" " + arrow_content(texts[static_cast<std::size_t>(cell)], width - 2) + " "});
    }
  }
  return draw_box(shape, cells, width, title, style);
}

std::string render_value_policy_grid(const GridShape& shape, const std::vector<double>& values,
                                     const std::vector<std::uint16_t>& arrows,
                                     const ValueGridOptions& options, const Style& style) {
  check_shape(shape);
  check_size("values", values.size(), shape, true);
  check_size("arrows", arrows.size(), shape, true);
  const int n = cell_count(shape);
  std::vector<CellText> value_texts;
  std::vector<std::string> arrow_texts;
  int widest = 0;
  for (int cell = 0; cell < n; ++cell) {
    value_texts.push_back(
        {cell_prefix(shape, cell, style), value_body(shape, values, cell, options.precision)});
    arrow_texts.push_back(arrow_body(shape, arrows, cell, style));
    if (kind_of(shape, cell) == CellKind::Wall) continue;
    widest = std::max({widest, text_width(value_texts.back()), display_width(arrow_texts.back())});
  }
  const int width = inner_width(widest, options.cell_width);
  const HeatScale scale = heat_scale(shape, values, options.heat && style.color);
  std::vector<std::vector<std::string>> cells;
  for (int cell = 0; cell < n; ++cell) {
    const auto i = static_cast<std::size_t>(cell);
    if (kind_of(shape, cell) == CellKind::Wall) {
      cells.push_back({wall_fill(width, style), wall_fill(width, style)});
      continue;
    }
    const std::string colour = heat_colour(scale, value_at(values, cell));
    cells.push_back({paint(" " + value_content(value_texts[i], width - 2) + " ", colour, style),
                     paint(pad_center(arrow_texts[i], width), colour, style)});
  }
  return draw_box(shape, cells, width, options.title, style);
}

std::string side_by_side(const std::vector<std::string>& blocks, int gap) {
  std::vector<std::vector<std::string>> lines;
  std::vector<int> widths;
  std::size_t height = 0;
  for (const std::string& block : blocks) {
    lines.push_back(split_lines(block));
    int width = 0;
    for (const std::string& line : lines.back()) width = std::max(width, display_width(line));
    widths.push_back(width);
    height = std::max(height, lines.back().size());
  }
  const std::string spacer(static_cast<std::size_t>(std::max(0, gap)), ' ');
  std::vector<std::string> out;
  for (std::size_t k = 0; k < height; ++k) {
    std::string line;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (b > 0) line += spacer;
      line += pad_right(k < lines[b].size() ? lines[b][k] : "", widths[b]);
    }
    line.erase(line.find_last_not_of(' ') + 1);
    out.push_back(line);
  }
  return join_lines(out);
}

std::string heat_sgr(double value, double low, double high) {
  if (!std::isfinite(value)) return "";
  const int n = static_cast<int>(std::size(kHeatRamp));
  const double t = high > low ? (value - low) / (high - low) : 0.5;
  const int background =
      kHeatRamp[std::clamp(static_cast<int>(std::lround(t * (n - 1))), 0, n - 1)];
  return fmt::format("48;5;{};38;5;{}", background, readable_foreground(background));
}

}  // namespace rl::text
