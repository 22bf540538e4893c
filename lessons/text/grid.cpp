#include "lessons/text/grid.hpp"

#include <algorithm>
#include <bit>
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

// Whether a drawing of `cols` cells `width` wide and `rows` cells of `lines` lines (plus the
// title line) exceeds the limits.
bool too_large(const GridShape& shape, int width, int lines, bool titled,
               const GridLimits& limits) {
  if (cell_count(shape) == 0) return false;
  const long long drawn_width = static_cast<long long>(shape.cols) * (width + 1) + 1;
  const long long drawn_height = static_cast<long long>(shape.rows) * (lines + 1) + 1 + titled;
  return (limits.max_width > 0 && drawn_width > limits.max_width) ||
         (limits.max_height > 0 && drawn_height > limits.max_height);
}

// --- summaries of large grids -------------------------------------------------------------------

// How a summary down-samples: blocks of block_rows × block_cols cells, view_rows × view_cols of
// them. A character is about twice as tall as wide, so blocks are about twice as many rows as
// columns, and the view stays within 40 lines.
struct Blocks {
  int block_rows = 1;
  int block_cols = 1;
  int view_rows = 0;
  int view_cols = 0;
};

int ceil_div(int a, int b) {
  return (a + b - 1) / b;
}

Blocks blocks_for(const GridShape& shape, const GridLimits& limits) {
  const int width = limits.max_width > 0 ? limits.max_width : 100;
  const int height = limits.max_height > 0 ? limits.max_height : 100;
  const int view_width = std::max(1, width - 4);                    // indent and border
  const int view_height = std::clamp(height - 6, 1, 40);            // the lines above and the box
  Blocks b;
  b.block_cols = std::max(1, ceil_div(shape.cols, view_width));
  b.block_rows = std::max({1, ceil_div(shape.rows, view_height), 2 * b.block_cols});
  b.block_rows = std::min(b.block_rows, std::max(1, shape.rows));
  b.view_rows = ceil_div(shape.rows, b.block_rows);
  b.view_cols = ceil_div(shape.cols, b.block_cols);
  return b;
}

// The cells of block (br, bc), visited by f(cell).
template <typename F>
void for_each_cell_of_block(const GridShape& shape, const Blocks& b, int br, int bc, F&& f) {
  const int row_end = std::min(shape.rows, (br + 1) * b.block_rows);
  const int col_end = std::min(shape.cols, (bc + 1) * b.block_cols);
  for (int r = br * b.block_rows; r < row_end; ++r) {
    for (int c = bc * b.block_cols; c < col_end; ++c) f(r * shape.cols + c);
  }
}

std::string times(const Style& style) {
  return style.unicode ? " × " : " x ";
}

// "v*: 1000 × 1000 grid, too large to draw in 100 columns and 200 lines: a summary"
std::string summary_heading(const GridShape& shape, const std::string& title,
                            const GridLimits& limits, const Style& style) {
  std::string room;
  if (limits.max_width > 0) room = fmt::format("{} columns", limits.max_width);
  if (limits.max_height > 0) {
    room += fmt::format("{}{} lines", room.empty() ? "" : " and ", limits.max_height);
  }
  const std::string head = fmt::format("{}{}{} grid, too large to draw in {}: a summary",
                                       shape.rows, times(style), shape.cols, room);
  return paint(title.empty() ? head : styled_text(title, style) + ": " + head, "1", style);
}

// The boxed view: `chars[row][col]` is one character (already painted).
std::vector<std::string> boxed_view(const std::vector<std::vector<std::string>>& chars,
                                    int view_cols, const Style& style) {
  const BoxGlyphs& g = box_glyphs(style);
  std::vector<std::string> lines;
  lines.push_back("  " + std::string(g.top[0]) + repeat(g.horizontal, view_cols) + g.top[2]);
  for (const std::vector<std::string>& row : chars) {
    std::string line = "  " + std::string(g.vertical);
    for (const std::string& ch : row) line += ch;
    lines.push_back(line + g.vertical);
  }
  lines.push_back("  " + std::string(g.bottom[0]) + repeat(g.horizontal, view_cols) +
                  g.bottom[2]);
  return lines;
}

std::string cell_position(const GridShape& shape, int cell) {
  return fmt::format("({},{})", cell / shape.cols, cell % shape.cols);
}

}  // namespace

bool grid_may_fit(const GridShape& shape, const GridLimits& limits, int lines_per_cell) {
  if (shape.rows <= 0 || shape.cols <= 0) return true;
  const long long least_width = 3LL * shape.cols + 1;
  const long long least_height = static_cast<long long>(lines_per_cell + 1) * shape.rows + 1;
  return (limits.max_width <= 0 || least_width <= limits.max_width) &&
         (limits.max_height <= 0 || least_height <= limits.max_height);
}

std::string render_value_summary(const GridShape& shape, const std::vector<double>& values,
                                 const std::string& title, const GridLimits& limits,
                                 const Style& style) {
  check_shape(shape);
  check_size("values", values.size(), shape, true);
  std::vector<std::string> lines = {summary_heading(shape, title, limits, style)};
  const int n = cell_count(shape);
  int walls = 0;
  int terminals = 0;
  int lowest = -1;
  int highest = -1;
  for (int cell = 0; cell < n; ++cell) {
    const CellKind kind = kind_of(shape, cell);
    walls += kind == CellKind::Wall;
    terminals += kind == CellKind::Terminal;
    const double v = value_at(values, cell);
    if (kind == CellKind::Wall || !std::isfinite(v)) continue;
    if (lowest < 0 || v < value_at(values, lowest)) lowest = cell;
    if (highest < 0 || v > value_at(values, highest)) highest = cell;
  }
  const std::string counts = fmt::format("{} walls, {} terminals", walls, terminals);
  if (lowest < 0) {
    lines.push_back("  no finite values; " + counts);
    return join_lines(lines);
  }
  const double low = value_at(values, lowest);
  const double high = value_at(values, highest);
  lines.push_back(fmt::format("  values from {} at {} to {} at {}; {}", format_number(low, 2),
                              cell_position(shape, lowest), format_number(high, 2),
                              cell_position(shape, highest), counts));
  const Blocks b = blocks_for(shape, limits);
  lines.push_back(fmt::format(
      "  heat view, a digit per block of {}{}{} cells: its mean, 0 (lowest tenth) to 9 (highest)",
      b.block_rows, times(style), b.block_cols));
  std::vector<std::vector<std::string>> chars(static_cast<std::size_t>(b.view_rows));
  for (int br = 0; br < b.view_rows; ++br) {
    for (int bc = 0; bc < b.view_cols; ++bc) {
      double sum = 0.0;
      int finite = 0;
      bool only_walls = true;
      for_each_cell_of_block(shape, b, br, bc, [&](int cell) {
        if (kind_of(shape, cell) == CellKind::Wall) return;
        only_walls = false;
        const double v = value_at(values, cell);
        if (std::isfinite(v)) {
          sum += v;
          ++finite;
        }
      });
      std::string ch;
      if (only_walls) {
        ch = "#";
      } else if (finite == 0) {
        ch = ".";
      } else {
        const double mean = sum / finite;
        const double t = high > low ? (mean - low) / (high - low) : 0.5;
        const int digit = std::clamp(static_cast<int>(std::floor(t * 10.0)), 0, 9);
        ch = paint(std::to_string(digit), heat_sgr(mean, low, high), style);
      }
      chars[static_cast<std::size_t>(br)].push_back(std::move(ch));
    }
  }
  for (std::string& line : boxed_view(chars, b.view_cols, style)) lines.push_back(std::move(line));
  return join_lines(lines);
}

std::string render_policy_summary(const GridShape& shape, const std::vector<std::uint16_t>& arrows,
                                  const std::string& title, const GridLimits& limits,
                                  const Style& style) {
  check_shape(shape);
  check_size("arrows", arrows.size(), shape, true);
  std::vector<std::string> lines = {summary_heading(shape, title, limits, style)};
  const int n = cell_count(shape);
  constexpr int kBits = 9;
  long long per_direction[kBits] = {};
  int ties = 0;
  auto has_arrows = [&](int cell) {
    const CellKind kind = kind_of(shape, cell);
    return !arrows.empty() && kind != CellKind::Wall && kind != CellKind::Terminal;
  };
  for (int cell = 0; cell < n; ++cell) {
    if (!has_arrows(cell)) continue;
    const std::uint16_t mask = arrows[static_cast<std::size_t>(cell)];
    int count = 0;
    for (int bit = 0; bit < kBits; ++bit) {
      if (mask & (1u << bit)) {
        ++per_direction[bit];
        ++count;
      }
    }
    ties += count > 1;
  }
  std::string counts;
  for (int bit = 0; bit < kBits; ++bit) {
    if (per_direction[bit] == 0) continue;
    counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ",
                          arrow_glyphs(static_cast<std::uint16_t>(1u << bit), style),
                          per_direction[bit]);
  }
  lines.push_back(fmt::format("  cells per arrow: {}; {} cells with tied arrows",
                              counts.empty() ? "none" : counts, ties));
  const Blocks b = blocks_for(shape, limits);
  lines.push_back(fmt::format(
      "  view, a character per block of {}{}{} cells: its most common arrows (* several tied)",
      b.block_rows, times(style), b.block_cols));
  std::vector<std::vector<std::string>> chars(static_cast<std::size_t>(b.view_rows));
  std::vector<int> count(1u << kBits);  // cells of the block per arrow set
  for (int br = 0; br < b.view_rows; ++br) {
    for (int bc = 0; bc < b.view_cols; ++bc) {
      std::fill(count.begin(), count.end(), 0);
      bool only_walls = true;
      bool terminal = false;
      for_each_cell_of_block(shape, b, br, bc, [&](int cell) {
        const CellKind kind = kind_of(shape, cell);
        if (kind == CellKind::Wall) return;
        only_walls = false;
        terminal = terminal || kind == CellKind::Terminal;
        if (has_arrows(cell)) ++count[arrows[static_cast<std::size_t>(cell)] & ((1u << kBits) - 1)];
      });
      std::size_t best = 1;  // the most common non-empty arrow set (equal counts: the first)
      for (std::size_t mask = 2; mask < count.size(); ++mask) {
        if (count[mask] > count[best]) best = mask;
      }
      std::string ch;
      if (count[best] > 0) {
        ch = std::popcount(best) == 1 ? arrow_glyphs(static_cast<std::uint16_t>(best), style) : "*";
      } else if (terminal) {
        ch = style.unicode ? "■" : "T";
      } else {
        ch = only_walls ? "#" : " ";
      }
      chars[static_cast<std::size_t>(br)].push_back(std::move(ch));
    }
  }
  for (std::string& line : boxed_view(chars, b.view_cols, style)) lines.push_back(std::move(line));
  return join_lines(lines);
}

std::string render_value_grid(const GridShape& shape, const std::vector<double>& values,
                              const ValueGridOptions& options, const Style& style) {
  check_shape(shape);
  check_size("values", values.size(), shape, true);
  if (!grid_may_fit(shape, options.limits)) {
    return render_value_summary(shape, values, options.title, options.limits, style);
  }
  const int n = cell_count(shape);
  std::vector<CellText> texts;
  int widest = 0;
  for (int cell = 0; cell < n; ++cell) {
    texts.push_back(
        {cell_prefix(shape, cell, style), value_body(shape, values, cell, options.precision)});
    if (kind_of(shape, cell) != CellKind::Wall) widest = std::max(widest, text_width(texts.back()));
  }
  const int width = inner_width(widest, options.cell_width);
  if (too_large(shape, width, 1, !options.title.empty(), options.limits)) {
    return render_value_summary(shape, values, options.title, options.limits, style);
  }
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
                               const std::string& title, const Style& style,
                               const GridLimits& limits) {
  check_shape(shape);
  check_size("arrows", arrows.size(), shape, true);
  if (!grid_may_fit(shape, limits)) {
    return render_policy_summary(shape, arrows, title, limits, style);
  }
  const int n = cell_count(shape);
  std::vector<CellText> texts;
  int widest = 0;
  for (int cell = 0; cell < n; ++cell) {
    texts.push_back({cell_prefix(shape, cell, style), arrow_body(shape, arrows, cell, style)});
    if (kind_of(shape, cell) != CellKind::Wall) widest = std::max(widest, text_width(texts.back()));
  }
  const int width = inner_width(widest, 0);
  if (too_large(shape, width, 1, !title.empty(), limits)) {
    return render_policy_summary(shape, arrows, title, limits, style);
  }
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
  if (!grid_may_fit(shape, options.limits, 2)) {
    return render_value_summary(shape, values, options.title, options.limits, style);
  }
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
  if (too_large(shape, width, 2, !options.title.empty(), options.limits)) {
    return render_value_summary(shape, values, options.title, options.limits, style);
  }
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
