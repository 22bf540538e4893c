#include "lessons/text/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "core/errors.hpp"

namespace rl::text {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kSeriesColours[] = {"34", "31", "32", "33", "35", "36"};  // ANSI foregrounds
constexpr const char* kAsciiGlyphs[] = {"*", "+", "o", "x", "#", "@", "%", "&"};

const char* series_colour(std::size_t s) {
  return kSeriesColours[s % std::size(kSeriesColours)];
}
const char* ascii_glyph(std::size_t s) {
  return kAsciiGlyphs[s % std::size(kAsciiGlyphs)];
}

// --- nice ticks -------------------------------------------------------------------------------

// Index of the first / last multiple of `step` in [lo, hi] (outward: the multiples just outside).
double first_multiple(double lo, double step, bool outward) {
  return outward ? std::floor(lo / step + 1e-9) : std::ceil(lo / step - 1e-9);
}
double last_multiple(double hi, double step, bool outward) {
  return outward ? std::ceil(hi / step - 1e-9) : std::floor(hi / step + 1e-9);
}

// The smallest step 1, 2 or 5 × 10^k (and >= min_step) that gives at most `max_ticks` ticks
// over [lo, hi].
double nice_step(double lo, double hi, int max_ticks, bool outward, double min_step = 0.0) {
  double magnitude = std::pow(10.0, std::floor(std::log10((hi - lo) / max_ticks)) - 1);
  for (int decade = 0; decade < 40; ++decade, magnitude *= 10) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double step = m * magnitude;
      const double count = last_multiple(hi, step, outward) - first_multiple(lo, step, outward) + 1;
      if (step >= min_step && count <= max_ticks) return step;
    }
  }
  return hi - lo;
}

// Decimals that show a multiple of `step` exactly: 0.5 -> 1, 0.05 -> 2, 20 -> 0.
int decimals_for(double step) {
  return std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 10);
}

// A tick label: fixed decimals that show multiples of `step`, or the shortest scientific form
// that tells neighbouring ticks apart when the numbers are very large or the step very small.
std::string tick_label(double value, double step) {
  if (step >= 1e-4 && std::abs(value) < 1e6) return format_number(value, decimals_for(step));
  if (std::abs(value) < step * 1e-6) return "0";  // rounding noise around zero
  const int digits = static_cast<int>(std::floor(std::log10(std::max(std::abs(value), step))) -
                                      std::floor(std::log10(step))) +
                     1;
  return fmt::format("{:.{}g}", value, std::clamp(digits, 1, 17));
}

// The multiples of `step` from index `first` to `last` (at most a few; nice_step saw to that).
std::vector<double> multiples(double first, double last, double step) {
  std::vector<double> values;
  const int count = std::clamp(static_cast<int>(last - first) + 1, 0, 12);
  for (int k = 0; k < count; ++k) values.push_back((first + k) * step);
  return values;
}

// A range with no width ([3, 3]) widened to a sensible one around the value.
void widen_if_flat(double& lo, double& hi) {
  if (hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi))) return;
  const double mid = (lo + hi) / 2;
  const double pad = mid == 0 ? 1.0 : std::abs(mid) * 0.1;
  lo = mid - pad;
  hi = mid + pad;
}

struct Axis {
  double lo = 0.0;  // the value at the bottom / left edge
  double hi = 0.0;  // the value at the top / right edge
  std::vector<double> ticks;
  std::vector<std::string> labels;
};

// The y axis: the data range rounded out to nice ticks, or a fixed range with the nice ticks
// inside it. At most 6 ticks, and at most one every other row.
Axis y_axis(double data_lo, double data_hi, const LineChartOptions& options) {
  Axis axis;
  const bool fixed = options.y_min < options.y_max;
  axis.lo = fixed ? options.y_min : data_lo;
  axis.hi = fixed ? options.y_max : data_hi;
  widen_if_flat(axis.lo, axis.hi);
  if (!std::isfinite(axis.hi - axis.lo)) return axis;  // no ticks for absurd ranges
  const int max_ticks = std::clamp(options.height / 2 + 1, 2, 6);
  const double step = nice_step(axis.lo, axis.hi, max_ticks, !fixed);
  const double first = first_multiple(axis.lo, step, !fixed);
  const double last = last_multiple(axis.hi, step, !fixed);
  if (!fixed) {
    axis.lo = first * step;
    axis.hi = last * step;
  }
  for (const double tick : multiples(first, last, step)) {
    axis.ticks.push_back(tick);
    axis.labels.push_back(tick_label(tick, step));
  }
  return axis;
}

// "2.50" -> "2.5", "1.00" -> "1".
std::string strip_zeros(std::string s) {
  if (s.find('.') == std::string::npos) return s;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

// The x axis spans the data exactly: labels at both ends, and nice ticks (linear; whole numbers
// when every x is) or powers of ten (log_x) in between. With log_x the axis values are log10(x).
Axis x_axis(double data_lo, double data_hi, bool log_x, bool integer_x) {
  Axis axis{data_lo, data_hi, {}, {}};
  if (axis.hi - axis.lo <= 0) {  // a single x: one unit (one decade with log_x) each side
    axis.lo -= 1;
    axis.hi += 1;
  }
  widen_if_flat(axis.lo, axis.hi);
  if (!std::isfinite(axis.hi - axis.lo)) return axis;
  std::vector<double> inner;
  double step = 1.0;
  if (log_x) {
    for (double k = std::floor(axis.lo) + 1; k < axis.hi; ++k) inner.push_back(k);
  } else {
    step = nice_step(axis.lo, axis.hi, 6, false, integer_x ? 1.0 : 0.0);
    inner =
        multiples(first_multiple(axis.lo, step, false), last_multiple(axis.hi, step, false), step);
  }
  const double tolerance = 1e-9 * (axis.hi - axis.lo);
  auto label = [&](double u) {
    if (!log_x) return tick_label(u, step);
    const double x = std::pow(10.0, u);
    if (x < 1e-4 || x >= 1e6) return fmt::format("{:.2g}", x);
    return strip_zeros(format_number(x, std::clamp(1 - static_cast<int>(std::floor(u)), 0, 10)));
  };
  axis.ticks = {axis.lo, axis.hi};
  axis.labels = {label(axis.lo), label(axis.hi)};
  for (const double u : inner) {
    if (u - axis.lo <= tolerance || axis.hi - u <= tolerance) continue;
    axis.ticks.push_back(u);
    axis.labels.push_back(label(u));
  }
  return axis;
}

// --- the canvas -------------------------------------------------------------------------------

// A plot area of cols × rows characters. In braille mode each character holds 2 × 4 dots;
// otherwise one dot per character, drawn with the series' ASCII glyph.
class Canvas {
 public:
  Canvas(int cols, int rows, bool braille)
      : cols_(cols),
        rows_(rows),
        braille_(braille),
        bits_(static_cast<std::size_t>(cols * rows), 0),
        owner_(static_cast<std::size_t>(cols * rows), -1) {}

  int dot_cols() const { return cols_ * (braille_ ? 2 : 1); }
  int dot_rows() const { return rows_ * (braille_ ? 4 : 1); }

  void dot(int x, int y, int series) {
    if (x < 0 || y < 0 || x >= dot_cols() || y >= dot_rows()) return;
    const int sx = braille_ ? 2 : 1;
    const int sy = braille_ ? 4 : 1;
    const auto cell = static_cast<std::size_t>((y / sy) * cols_ + x / sx);
    // Braille dot numbering: left column 1,2,3,7 and right column 4,5,6,8 from the top.
    static const std::uint8_t kBit[2][4] = {{0x01, 0x02, 0x04, 0x40}, {0x08, 0x10, 0x20, 0x80}};
    bits_[cell] |= braille_ ? kBit[x % 2][y % 4] : 1;
    owner_[cell] = series;  // the last series drawn is on top
  }

  // A straight line between two points in dot coordinates, clipped to the canvas.
  void line(double x0, double y0, double x1, double y1, int series) {
    if (!clip(x0, y0, x1, y1)) return;
    int ax = static_cast<int>(std::lround(x0)), ay = static_cast<int>(std::lround(y0));
    const int bx = static_cast<int>(std::lround(x1)), by = static_cast<int>(std::lround(y1));
    // Bresenham's line algorithm.
    const int dx = std::abs(bx - ax), dy = -std::abs(by - ay);
    const int step_x = ax < bx ? 1 : -1, step_y = ay < by ? 1 : -1;
    int error = dx + dy;
    while (true) {
      dot(ax, ay, series);
      if (ax == bx && ay == by) break;
      const int e2 = 2 * error;
      if (e2 >= dy) {
        error += dy;
        ax += step_x;
      }
      if (e2 <= dx) {
        error += dx;
        ay += step_y;
      }
    }
  }

  // Row r as text; runs of cells of one series share one colour escape.
  std::string row(int r, const Style& style) const {
    std::string out;
    std::string run;
    int run_owner = -1;
    for (int c = 0; c < cols_; ++c) {
      const auto cell = static_cast<std::size_t>(r * cols_ + c);
      const int owner = owner_[cell];
      if (owner != run_owner) {
        out += run_owner < 0
                   ? run
                   : paint(run, series_colour(static_cast<std::size_t>(run_owner)), style);
        run.clear();
        run_owner = owner;
      }
      if (owner < 0) {
        run += ' ';
      } else {
        run += braille_ ? braille_char(bits_[cell]) : ascii_glyph(static_cast<std::size_t>(owner));
      }
    }
    out +=
        run_owner < 0 ? run : paint(run, series_colour(static_cast<std::size_t>(run_owner)), style);
    return out;
  }

 private:
  static std::string braille_char(std::uint8_t bits) {
    // U+2800 + bits in UTF-8.
    return {static_cast<char>(0xE2), static_cast<char>(0xA0 + (bits >> 6)),
            static_cast<char>(0x80 + (bits & 0x3F))};
  }

  // Liang–Barsky clipping of the segment to the canvas (half a dot of margin).
  bool clip(double& x0, double& y0, double& x1, double& y1) const {
    for (const double v : {x0, y0, x1, y1}) {
      if (!std::isfinite(v)) return false;
    }
    // Far-away points (a fixed y range) are pulled in; the visible part keeps its slope.
    const double far = 1e6;
    y0 = std::clamp(y0, -far, far);
    y1 = std::clamp(y1, -far, far);
    const double dx = x1 - x0, dy = y1 - y0;
    double t0 = 0.0, t1 = 1.0;
    auto inside = [&](double p, double q) {  // keeps the part where p * t <= q
      if (p == 0) return q >= 0;
      const double t = q / p;
      if (p < 0) {
        if (t > t1) return false;
        t0 = std::max(t0, t);
      } else {
        if (t < t0) return false;
        t1 = std::min(t1, t);
      }
      return true;
    };
    const double lo = -0.5, right = dot_cols() - 0.5, bottom = dot_rows() - 0.5;
    if (!inside(-dx, x0 - lo) || !inside(dx, right - x0) || !inside(-dy, y0 - lo) ||
        !inside(dy, bottom - y0)) {
      return false;
    }
    x1 = x0 + t1 * dx;
    y1 = y0 + t1 * dy;
    x0 += t0 * dx;
    y0 += t0 * dy;
    return true;
  }

  int cols_;
  int rows_;
  bool braille_;
  std::vector<std::uint8_t> bits_;
  std::vector<int> owner_;
};

// --- the data ---------------------------------------------------------------------------------

// A series as points on the axis scales (u = log10 x with log_x); NaN marks a point not drawn.
struct Points {
  std::vector<double> u;
  std::vector<double> y;
  int valid = 0;
  int last_valid = -1;
};

Points axis_points(const Series& series, bool log_x) {
  if (!series.x.empty() && series.x.size() != series.y.size()) {
    throw std::invalid_argument(fmt::format(
        "line chart: series '{}' has {} y values but {} x values (x must be empty or match)",
        series.name, series.y.size(), series.x.size()));
  }
  Points points;
  for (std::size_t i = 0; i < series.y.size(); ++i) {
    const double x = series.x.empty() ? static_cast<double>(i + 1) : series.x[i];
    const double u = log_x ? (x > 0 ? std::log10(x) : kNaN) : x;
    const bool ok = std::isfinite(u) && std::isfinite(series.y[i]);
    points.u.push_back(ok ? u : kNaN);
    points.y.push_back(ok ? series.y[i] : kNaN);
    if (ok) {
      ++points.valid;
      points.last_valid = static_cast<int>(i);
    }
  }
  return points;
}

struct Bounds {
  double u_lo = std::numeric_limits<double>::infinity();
  double u_hi = -std::numeric_limits<double>::infinity();
  double y_lo = std::numeric_limits<double>::infinity();
  double y_hi = -std::numeric_limits<double>::infinity();
  bool integer_u = true;  // every drawn x is a whole number
};

Bounds data_bounds(const std::vector<Points>& all) {
  Bounds b;
  for (const Points& points : all) {
    for (std::size_t i = 0; i < points.u.size(); ++i) {
      if (std::isnan(points.u[i])) continue;
      b.u_lo = std::min(b.u_lo, points.u[i]);
      b.u_hi = std::max(b.u_hi, points.u[i]);
      b.y_lo = std::min(b.y_lo, points.y[i]);
      b.y_hi = std::max(b.y_hi, points.y[i]);
      if (points.u[i] != std::round(points.u[i])) b.integer_u = false;
    }
  }
  return b;
}

// --- layout -----------------------------------------------------------------------------------

// Where axis values land on the canvas, in dots (x from the left, y from the top).
struct Scale {
  Axis x;
  Axis y;
  int dot_cols = 0;
  int dot_rows = 0;
  int dots_per_col = 1;  // 2 × 4 with braille
  int dots_per_row = 1;

  double col(double u) const { return (u - x.lo) / (x.hi - x.lo) * (dot_cols - 1); }
  double row(double v) const { return (y.hi - v) / (y.hi - y.lo) * (dot_rows - 1); }
  // The character row of value v, or -1 when it is off the canvas.
  int char_row(double v) const {
    const double dot = row(v);
    if (!(dot > -0.5 && dot < dot_rows - 0.5)) return -1;
    return static_cast<int>(std::lround(dot)) / dots_per_row;
  }
  int char_col(double u) const {
    const double dot = col(u);
    if (!(dot > -0.5 && dot < dot_cols - 0.5)) return -1;
    return static_cast<int>(std::lround(dot)) / dots_per_col;
  }
};

struct Layout {
  int gutter = 0;      // width of the y tick labels
  int plot_cols = 0;   // plot width in characters
  int label_cols = 0;  // width of the series names at the line ends (0: none)
};

// Columns for the y tick labels, the plot and (with two or more series) the names at the right.
Layout layout(const Axis& y, const std::vector<Series>& series, int series_with_data, int width,
              const Style& style) {
  Layout l;
  for (const std::string& label : y.labels) l.gutter = std::max(l.gutter, display_width(label));
  if (series_with_data >= 2) {
    int longest = 0;
    for (const Series& s : series) {
      longest = std::max(longest, display_width(styled_text(s.name, style)));
    }
    l.label_cols = std::min(longest, 20);
  }
  l.plot_cols = width - l.gutter - 2 - (l.label_cols > 0 ? l.label_cols + 1 : 0);
  if (l.plot_cols < 10) {  // too narrow for names at the line ends: the legend has them
    l.label_cols = 0;
    l.plot_cols = std::max(1, width - l.gutter - 2);
  }
  return l;
}

// Rows for the names at the line ends: the row of each series' last point, moved to the nearest
// free row when two would collide. -1: no row (more series than rows, or no data).
std::vector<int> end_label_rows(const std::vector<int>& wanted, int rows) {
  std::vector<int> assigned(wanted.size(), -1);
  std::vector<bool> taken(static_cast<std::size_t>(rows), false);
  for (std::size_t s = 0; s < wanted.size(); ++s) {
    if (wanted[s] < 0) continue;
    for (int distance = 0; distance < rows && assigned[s] < 0; ++distance) {
      for (const int r : {wanted[s] + distance, wanted[s] - distance}) {
        if (r >= 0 && r < rows && !taken[static_cast<std::size_t>(r)]) {
          taken[static_cast<std::size_t>(r)] = true;
          assigned[s] = r;
          break;
        }
      }
    }
  }
  return assigned;
}

std::string trim_right(std::string line) {
  line.erase(line.find_last_not_of(' ') + 1);
  return line;
}

// The x tick labels, each centred under its tick and kept inside the line; the ends first, then
// the inner ticks that do not touch a label already placed.
std::string x_label_line(const Axis& x, const std::vector<int>& columns, int origin, int total) {
  std::string line(static_cast<std::size_t>(total), ' ');
  std::vector<bool> used(static_cast<std::size_t>(total), false);
  for (std::size_t t = 0; t < x.ticks.size(); ++t) {
    const std::string& label = x.labels[t];
    const int length = static_cast<int>(label.size());
    const int start = std::clamp(origin + columns[t] - length / 2, 0, std::max(0, total - length));
    bool free = true;
    for (int k = start - 1; k <= start + length; ++k) {
      if (k >= 0 && k < total && used[static_cast<std::size_t>(k)]) free = false;
    }
    if (!free || start + length > total) continue;
    for (int k = 0; k < length; ++k) {
      line[static_cast<std::size_t>(start + k)] = label[static_cast<std::size_t>(k)];
      used[static_cast<std::size_t>(start + k)] = true;
    }
  }
  return trim_right(line);
}

// "── name   ── other" (or "* name   + other"), coloured, wrapped at `width`.
std::vector<std::string> legend(const std::vector<Series>& series,
                                const std::vector<Points>& points, int indent, int width,
                                const Style& style) {
  std::vector<std::string> lines;
  if (width - indent < 16) indent = 0;  // a wide y axis on a narrow chart
  std::string line = repeat(" ", indent);
  bool line_has_entry = false;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const std::string sample = style.unicode ? "──" : std::string(ascii_glyph(s));
    const std::string note = points[s].valid == 0 ? " (no data)" : "";
    // A name too long for one line is cut.
    const int room = width - indent - display_width(sample) - 1;
    const std::string text = truncate_to_width(styled_text(series[s].name, style) + note, room);
    const std::string entry = paint(sample, series_colour(s), style) + " " + text;
    if (line_has_entry && display_width(line) + 3 + display_width(entry) > width) {
      lines.push_back(line);
      line = repeat(" ", indent);
      line_has_entry = false;
    }
    line += (line_has_entry ? "   " : "") + entry;
    line_has_entry = true;
  }
  if (line_has_entry) lines.push_back(line);
  return lines;
}

// Draws each series as straight segments between consecutive finite points (a non-finite
// point breaks the line). Returns the character row of each series' last point (-1: none).
std::vector<int> draw_series(Canvas& canvas, const std::vector<Points>& all, const Scale& scale) {
  std::vector<int> end_rows;
  for (std::size_t s = 0; s < all.size(); ++s) {
    const Points& p = all[s];
    for (std::size_t i = 0; i < p.u.size(); ++i) {
      if (std::isnan(p.u[i])) continue;
      const std::size_t from = i > 0 && !std::isnan(p.u[i - 1]) ? i - 1 : i;
      canvas.line(scale.col(p.u[from]), scale.row(p.y[from]), scale.col(p.u[i]), scale.row(p.y[i]),
                  static_cast<int>(s));
    }
    end_rows.push_back(
        p.last_valid < 0 ? -1 : scale.char_row(p.y[static_cast<std::size_t>(p.last_valid)]));
  }
  return end_rows;
}

// The plot rows: y tick label, axis, canvas, and the series names at their line ends.
std::vector<std::string> plot_rows(const Canvas& canvas, const Scale& scale,
                                   const std::vector<Series>& series,
                                   const std::vector<int>& end_rows, const Layout& l,
                                   const Style& style) {
  const int height = scale.dot_rows / scale.dots_per_row;
  // The y tick labels by row; the first tick wins when two share a row.
  std::vector<std::string> tick_label(static_cast<std::size_t>(height));
  std::vector<bool> has_tick(static_cast<std::size_t>(height), false);
  for (std::size_t t = 0; t < scale.y.ticks.size(); ++t) {
    const int row = scale.char_row(scale.y.ticks[t]);
    if (row < 0 || has_tick[static_cast<std::size_t>(row)]) continue;
    has_tick[static_cast<std::size_t>(row)] = true;
    tick_label[static_cast<std::size_t>(row)] = scale.y.labels[t];
  }
  const std::vector<int> name_rows =
      l.label_cols > 0 ? end_label_rows(end_rows, height) : std::vector<int>(series.size(), -1);
  std::vector<std::string> lines;
  for (int r = 0; r < height; ++r) {
    const auto ri = static_cast<std::size_t>(r);
    const char* axis = has_tick[ri] ? (style.unicode ? "┤" : "+") : (style.unicode ? "│" : "|");
    std::string line = pad_left(tick_label[ri], l.gutter) + " " + axis + canvas.row(r, style);
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (name_rows[s] != r) continue;
      const std::string name = truncate_to_width(styled_text(series[s].name, style), l.label_cols);
      line += " " + paint(name, series_colour(s), style);
    }
    lines.push_back(trim_right(line));
  }
  return lines;
}

// The x axis: a rule with a mark under each tick, then the tick labels and the axis label.
std::vector<std::string> x_axis_lines(const Scale& scale, const Layout& l,
                                      const LineChartOptions& options, const Style& style) {
  std::vector<int> tick_columns;
  std::vector<bool> marked(static_cast<std::size_t>(l.plot_cols), false);
  for (const double u : scale.x.ticks) {
    const int column = std::max(0, scale.char_col(u));
    tick_columns.push_back(column);
    marked[static_cast<std::size_t>(column)] = true;
  }
  std::string rule = repeat(" ", l.gutter + 1) + (style.unicode ? "└" : "+");
  for (int c = 0; c < l.plot_cols; ++c) {
    const bool tick = marked[static_cast<std::size_t>(c)];
    rule += tick ? (style.unicode ? "┬" : "+") : (style.unicode ? "─" : "-");
  }
  const int origin = l.gutter + 2;
  std::string labels = x_label_line(scale.x, tick_columns, origin, options.width);
  const std::string x_label = styled_text(options.x_label, style);
  if (x_label.empty()) return {rule, labels};
  if (display_width(labels) + 2 + display_width(x_label) <= options.width) {
    return {rule, labels + "  " + x_label};
  }
  return {rule, labels, pad_left(x_label, origin + l.plot_cols)};
}

void validate(const LineChartOptions& options) {
  if (options.width < 20 || options.width > 1000) {
    throw InvalidOption(
        fmt::format("line chart: width = {} is out of range; allowed: 20..1000", options.width));
  }
  if (options.height < 2 || options.height > 200) {
    throw InvalidOption(
        fmt::format("line chart: height = {} is out of range; allowed: 2..200", options.height));
  }
}

}  // namespace

std::string render_line_chart(const std::vector<Series>& series, const LineChartOptions& options,
                              const Style& style) {
  validate(options);
  std::vector<Points> points;
  int series_with_data = 0;
  for (const Series& s : series) {
    points.push_back(axis_points(s, options.log_x));
    if (points.back().valid > 0) ++series_with_data;
  }
  std::vector<std::string> lines;
  if (!options.title.empty()) lines.push_back(paint(styled_text(options.title, style), "1", style));
  if (series_with_data == 0) {
    lines.push_back("  no data");
    for (const std::string& l : legend(series, points, 2, options.width, style)) lines.push_back(l);
    return join_lines(lines);
  }

  const Bounds bounds = data_bounds(points);
  const Axis y = y_axis(bounds.y_lo, bounds.y_hi, options);
  const Axis x = x_axis(bounds.u_lo, bounds.u_hi, options.log_x, bounds.integer_u);
  const Layout l = layout(y, series, series_with_data, options.width, style);

  Canvas canvas(l.plot_cols, options.height, style.unicode);
  const int per_col = style.unicode ? 2 : 1, per_row = style.unicode ? 4 : 1;
  const Scale scale{x, y, canvas.dot_cols(), canvas.dot_rows(), per_col, per_row};
  const std::vector<int> end_rows = draw_series(canvas, points, scale);

  if (!options.y_label.empty()) lines.push_back(styled_text(options.y_label, style));
  for (std::string& line : plot_rows(canvas, scale, series, end_rows, l, style)) {
    lines.push_back(std::move(line));
  }
  for (std::string& line : x_axis_lines(scale, l, options, style)) lines.push_back(std::move(line));
  for (std::string& line : legend(series, points, l.gutter + 2, options.width, style)) {
    lines.push_back(std::move(line));
  }
  return join_lines(lines);
}

// --- bar charts, sparklines, histograms -------------------------------------------------------

namespace {

// floor(t · count) as an index in 0..count-1 (t outside [0, 1] or NaN is clamped).
int bucket(double t, int count) {
  const double scaled = t * count;
  if (!(scaled >= 0)) return 0;
  return scaled >= count ? count - 1 : static_cast<int>(scaled);
}

// round(t · top) as a level in 0..top (t outside [0, 1] or NaN is clamped).
int nearest_level(double t, int top) {
  if (!(t >= 0)) return 0;
  return t >= 1 ? top : static_cast<int>(std::lround(t * top));
}

// A bar of `eighths` / 8 cells: full blocks and one partial block (▏▎▍▌▋▊▉).
std::string eighth_bar(long eighths) {
  static const char* const kPartial[] = {"", "▏", "▎", "▍", "▌", "▋", "▊", "▉"};
  return repeat("█", static_cast<int>(eighths / 8)) + kPartial[eighths % 8];
}

// How many cells (in eighths with Unicode) a bar of |value| takes at `cells_per_unit`.
long bar_eighths(double magnitude, double cells_per_unit) {
  return std::lround(magnitude * cells_per_unit * 8);
}

void validate_bars(const std::vector<std::string>& labels, const std::vector<double>& values,
                   int width) {
  if (labels.size() != values.size()) {
    throw std::invalid_argument(fmt::format("bar chart: {} labels for {} values (need one each)",
                                            labels.size(), values.size()));
  }
  if (width < 1 || width > 1000) {
    throw InvalidOption(
        fmt::format("bar chart: width = {} is out of range; allowed: 1..1000", width));
  }
}

}  // namespace

std::string render_bar_chart(const std::vector<std::string>& labels,
                             const std::vector<double>& values, const BarChartOptions& options,
                             const Style& style) {
  validate_bars(labels, values, options.width);
  // Positive bars grow right from zero; when there are negative values they grow left from an
  // axis, on the same scale. Negative bars use whole cells (there are no right-aligned eighths).
  double max_pos = 0.0, max_neg = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    max_pos = std::max(max_pos, v);
    max_neg = std::max(max_neg, -v);
  }
  const double span = max_pos + max_neg;
  const double cells_per_unit = span > 0 ? options.width / span : 0.0;
  const int left = max_neg > 0 ? static_cast<int>(std::lround(max_neg * cells_per_unit)) : 0;
  int label_width = 0;
  for (const std::string& label : labels) {
    label_width = std::max(label_width, display_width(styled_text(label, style)));
  }

  std::vector<std::string> lines;
  if (!options.title.empty()) lines.push_back(paint(styled_text(options.title, style), "1", style));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    const bool finite = std::isfinite(v);
    std::string positive, negative;
    if (finite && v > 0) {
      const long eighths = bar_eighths(v, cells_per_unit);
      positive =
          style.unicode ? eighth_bar(eighths) : repeat("#", static_cast<int>((eighths + 4) / 8));
    } else if (finite && v < 0) {
      const int cells = static_cast<int>((bar_eighths(-v, cells_per_unit) + 4) / 8);
      negative = repeat(style.unicode ? "█" : "#", cells);
    }
    std::string line = pad_right(styled_text(labels[i], style), label_width) + "  ";
    if (left > 0) {
      line += pad_left(paint(negative, "31", style), left) + (style.unicode ? "│" : "|");
    }
    line += paint(positive, "34", style);
    if (!positive.empty() || left > 0) line += " ";
    line += format_number(v, options.precision);
    lines.push_back(line);
  }
  return join_lines(lines);
}

std::string sparkline(const std::vector<double>& values, const Style& style) {
  static const char* const kUnicode[] = {"▁", "▂", "▃", "▄", "▅", "▆", "▇", "█"};
  static const char* const kAscii[] = {" ", ".", ":", "-", "=", "+", "*", "#"};
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  std::string out;
  for (const double v : values) {
    if (!std::isfinite(v)) {
      out += ' ';  // a gap
      continue;
    }
    // Eight levels from the smallest to the largest value; a constant series sits in the middle.
    const int level = hi > lo ? nearest_level((v - lo) / (hi - lo), 7) : 3;
    out += style.unicode ? kUnicode[level] : kAscii[level];
  }
  return out;
}

std::string render_histogram(const std::vector<double>& values, const HistogramOptions& options,
                             const Style& style) {
  if (options.bins < 1 || options.bins > 1000) {
    throw InvalidOption(
        fmt::format("histogram: bins = {} is out of range; allowed: 1..1000", options.bins));
  }
  std::vector<double> finite;
  for (const double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) {
    std::vector<std::string> lines;
    if (!options.title.empty())
      lines.push_back(paint(styled_text(options.title, style), "1", style));
    lines.push_back("  no data");
    return join_lines(lines);
  }
  double lo = *std::min_element(finite.begin(), finite.end());
  double hi = *std::max_element(finite.begin(), finite.end());
  if (hi == lo) {
    lo -= 0.5;
    hi += 0.5;
  }
  // Bin b holds [lo + b·w, lo + (b+1)·w); the last bin also holds hi.
  const double bin_width = (hi - lo) / options.bins;
  std::vector<double> counts(static_cast<std::size_t>(options.bins), 0.0);
  for (const double v : finite) {
    const int b = bucket((v - lo) / (hi - lo), options.bins);
    counts[static_cast<std::size_t>(b)] += 1;
  }
  std::vector<std::string> edges;
  int edge_width = 0;
  for (int b = 0; b <= options.bins; ++b) {
    edges.push_back(format_number(b == options.bins ? hi : lo + b * bin_width, options.precision));
    edge_width = std::max(edge_width, display_width(edges.back()));
  }
  std::vector<std::string> labels;
  for (int b = 0; b < options.bins; ++b) {
    const auto i = static_cast<std::size_t>(b);
    labels.push_back("[" + pad_left(edges[i], edge_width) + ", " +
                     pad_left(edges[i + 1], edge_width) + (b + 1 == options.bins ? "]" : ")"));
  }
  std::string out = render_bar_chart(
      labels, counts, {.title = options.title, .width = options.width, .precision = 0}, style);
  const std::size_t left_out = values.size() - finite.size();
  if (left_out > 0) out += fmt::format("\n(non-finite values left out: {})", left_out);
  return out;
}

}  // namespace rl::text
