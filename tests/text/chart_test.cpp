#include "lessons/text/chart.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/errors.hpp"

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

LineChartOptions chart_options(int width, int height) {
  LineChartOptions options;
  options.width = width;
  options.height = height;
  return options;
}

// The y tick labels from top to bottom (ASCII charts: a label, a space, then '+').
std::vector<std::string> y_tick_labels(const std::string& chart) {
  std::vector<std::string> labels;
  for (const std::string& line : split_lines(chart)) {
    const std::size_t axis = line.find(" +");
    if (axis == std::string::npos) continue;
    const std::string label = line.substr(0, axis);
    const std::size_t start = label.find_first_not_of(' ');
    if (start != std::string::npos) labels.push_back(label.substr(start));
  }
  return labels;
}

TEST(LineChart, AsciiGolden) {
  // y = 0, 2, 4, 2 at x = 1..4 on a 17 × 5 plot: y ticks 0, 2, 4 (at most 3 ticks for 5 rows),
  // x at columns 0, 5.33, 10.67, 16 joined by Bresenham lines.
  const std::string chart =
      render_line_chart({{.name = "s", .y = {0, 2, 4, 2}, .x = {}}}, chart_options(20, 5), kAscii);
  EXPECT_EQ(chart,
            "4 +          ***\n"
            "  |       ***   **\n"
            "2 +    ***        **\n"
            "  |  **\n"
            "0 +**\n"
            "  ++----+-----+----+\n"
            "   1    2     3    4\n"
            "   * s");
}

TEST(LineChart, UnicodeBrailleGolden) {
  // x = 0, 7, 33 land exactly on dot columns 0, 7, 33 of a 17-character (34-dot) plot, and
  // y = 0, 1 on dot rows 7 and 0 of 2 rows × 4 dots: a 45° rise, then a flat line on the top
  // dot row. ⡠ = dots 6+7, ⠊ = dots 2+4, ⠉ = dots 1+4.
  const std::string chart = render_line_chart({{.name = "s", .y = {0, 1, 1}, .x = {0, 7, 33}}},
                                              chart_options(20, 2), kUnicode);
  EXPECT_EQ(chart,
            "1 ┤  ⡠⠊⠉⠉⠉⠉⠉⠉⠉⠉⠉⠉⠉⠉⠉\n"
            "0 ┤⡠⠊\n"
            "  └┬────┬────┬────┬┬\n"
            "   0   10   20    33\n"
            "   ── s");
}

TEST(LineChart, SeveralSeriesAreNamedAtTheirLineEnds) {
  // Two crossing lines; the later series is drawn on top. Names at the line ends tell the
  // series apart even without colour.
  const std::string chart = render_line_chart(
      {{.name = "up", .y = {0, 1}, .x = {}}, {.name = "down", .y = {1, 0}, .x = {}}},
      chart_options(20, 2), kAscii);
  EXPECT_EQ(chart,
            "1 +++++++****** up\n"
            "0 +******++++++ down\n"
            "  ++----------+\n"
            "   1          2\n"
            "   * up   + down");
}

TEST(LineChart, EndLabelsDoNotCollide) {
  const std::string chart =
      render_line_chart({{.name = "a", .y = {0, 1}, .x = {}}, {.name = "b", .y = {0, 1}, .x = {}}},
                        chart_options(30, 4), kUnicode);
  const std::vector<std::string> lines = split_lines(chart);
  // Both end on the top row: the first series keeps it, the second moves one row down.
  EXPECT_EQ(lines[0].substr(lines[0].size() - 2), " a") << chart;
  EXPECT_EQ(lines[1].substr(lines[1].size() - 2), " b") << chart;
}

TEST(LineChart, NiceYTicks) {
  auto labels = [](std::vector<double> y, int height) {
    return y_tick_labels(render_line_chart({{.name = "s", .y = std::move(y), .x = {}}},
                                           chart_options(60, height), kAscii));
  };
  // Steps of 1, 2 or 5 × 10^k, at most 6 ticks, the data range rounded out to the ticks.
  EXPECT_EQ(labels({0, 1.5}, 16), (std::vector<std::string>{"1.5", "1.0", "0.5", "0.0"}));
  EXPECT_EQ(labels({0, 1}, 16),
            (std::vector<std::string>{"1.0", "0.8", "0.6", "0.4", "0.2", "0.0"}));
  EXPECT_EQ(labels({-3, 7}, 16), (std::vector<std::string>{"10", "5", "0", "-5"}));
  EXPECT_EQ(labels({120, 980}, 16),
            (std::vector<std::string>{"1000", "800", "600", "400", "200", "0"}));
  EXPECT_EQ(labels({0.0012, 0.0031}, 16),
            (std::vector<std::string>{"0.0035", "0.0030", "0.0025", "0.0020", "0.0015", "0.0010"}));
  // Fewer rows, fewer ticks (at most one every other row).
  EXPECT_EQ(labels({0, 4}, 5), (std::vector<std::string>{"4", "2", "0"}));
}

TEST(LineChart, ConstantSeriesGetsARange) {
  EXPECT_EQ(y_tick_labels(render_line_chart({{.name = "c", .y = {5, 5, 5}, .x = {}}},
                                            chart_options(30, 5), kAscii)),
            (std::vector<std::string>{"5.5", "5.0", "4.5"}));
  EXPECT_EQ(y_tick_labels(render_line_chart({{.name = "z", .y = {0, 0}, .x = {}}},
                                            chart_options(30, 5), kAscii)),
            (std::vector<std::string>{"1", "0", "-1"}));
}

TEST(LineChart, FixedYRange) {
  LineChartOptions options = chart_options(30, 5);
  options.y_min = 0;
  options.y_max = 4;
  // Points outside the range (1e300) are clipped, not a crash; the ticks stay inside.
  const std::string chart =
      render_line_chart({{.name = "s", .y = {0, 1e300, 3}, .x = {}}}, options, kAscii);
  EXPECT_EQ(y_tick_labels(chart), (std::vector<std::string>{"4", "2", "0"}));
}

TEST(LineChart, LogXLabelsAreDecades) {
  std::vector<double> x, y;
  for (int k = 1; k <= 1000; ++k) {
    x.push_back(k);
    y.push_back(std::sqrt(k));
  }
  LineChartOptions options = chart_options(60, 6);
  options.log_x = true;
  const std::vector<std::string> lines =
      split_lines(render_line_chart({{.name = "regret", .y = y, .x = x}}, options, kAscii));
  // The line under the x axis: 1 at the left end, 1000 at the right, decades in between,
  // evenly spaced. y ticks 0, 20, 40 make a 2-column gutter, so the plot has 56 columns
  // starting at column 4; log10 x = 0, 1, 2, 3 fall on plot columns 0, 18.3, 36.7, 55, and
  // each label is centred on its column (1000 pulled left to stay inside the 60 columns).
  const std::string& labels = lines[lines.size() - 2];
  EXPECT_EQ(labels, "    1                10                 100             1000");
  // Non-positive x cannot be drawn on a log axis: skipped, not a crash.
  EXPECT_NO_THROW(
      render_line_chart({{.name = "s", .y = {1, 2, 3}, .x = {0, 1, 10}}}, options, kAscii));
}

TEST(LineChart, EmptyAndAllNaNSeriesSayNoData) {
  LineChartOptions options = chart_options(40, 5);
  options.title = "T";
  EXPECT_EQ(render_line_chart({}, options, kAscii), "T\n  no data");
  EXPECT_EQ(render_line_chart(
                {{.name = "a", .y = {}, .x = {}}, {.name = "b", .y = {kNaN, kInf}, .x = {}}},
                options, kAscii),
            "T\n"
            "  no data\n"
            "  * a (no data)   + b (no data)");
}

TEST(LineChart, NaNBreaksTheLineAndEmptySeriesIsOnlyInTheLegend) {
  const std::string chart = render_line_chart(
      {{.name = "gap", .y = {1, kNaN, 1}, .x = {}}, {.name = "none", .y = {}, .x = {}}},
      chart_options(20, 2), kAscii);
  // y = 1 everywhere: widened to 0.9..1.1, rounded out to the 2 ticks 0 and 2; 1 lands on the
  // lower row (dot row 0.5 rounds to 1). The NaN leaves the two points unconnected. The legend
  // wraps at 20 columns.
  EXPECT_EQ(chart,
            "2 +\n"
            "0 +*               *\n"
            "  ++-------+-------+\n"
            "   1       2       3\n"
            "   * gap\n"
            "   + none (no data)");
}

TEST(LineChart, FitsTheWidth) {
  std::vector<Series> series;
  for (int s = 0; s < 5; ++s) {
    Series one{.name = "a rather long series name number " + std::to_string(s), .y = {}, .x = {}};
    for (int k = 0; k < 300; ++k) one.y.push_back(std::sin(k * 0.05 + s) * (s + 1));
    series.push_back(one);
  }
  for (const int width : {20, 40, 96, 100}) {
    LineChartOptions options = chart_options(width, 10);
    options.title = "t";
    options.x_label = "episodes";
    options.y_label = "return";
    for (const Style& style : {kAscii, kUnicode}) {
      for (const std::string& line : split_lines(render_line_chart(series, options, style))) {
        EXPECT_LE(display_width(line), width) << line;
      }
    }
  }
}

TEST(LineChart, ColourAndAsciiModes) {
  const std::vector<Series> series = {{.name = "ε = 0.1", .y = {0, 1, 0.5}, .x = {}},
                                      {.name = "greedy", .y = {1, 0, 0.2}, .x = {}}};
  const LineChartOptions options = chart_options(40, 6);
  EXPECT_EQ(render_line_chart(series, options, kUnicode).find('\x1b'), std::string::npos);
  const std::string ascii = render_line_chart(series, options, kAscii);
  EXPECT_TRUE(all_ascii(ascii)) << ascii;
  EXPECT_NE(ascii.find("* eps = 0.1"), std::string::npos) << ascii;
  const std::string coloured = render_line_chart(series, options, kColour);
  EXPECT_NE(coloured.find("\x1b[34m"), std::string::npos);  // first series blue
  EXPECT_NE(coloured.find("\x1b[31m"), std::string::npos);  // second red
}

TEST(LineChart, BadInputIsAnError) {
  EXPECT_THROW(render_line_chart({}, chart_options(10, 5), kAscii), InvalidOption);
  EXPECT_THROW(render_line_chart({}, chart_options(40, 1), kAscii), InvalidOption);
  EXPECT_THROW(
      render_line_chart({{.name = "s", .y = {1, 2}, .x = {1}}}, chart_options(40, 5), kAscii),
      std::invalid_argument);
}

TEST(BarChart, AsciiGolden) {
  // The longest bar (1.00) fills the 20 columns; 0.53 → 10.6 → 11 cells, 0.12 → 2.4 → 2.
  EXPECT_EQ(
      render_bar_chart({"a", "bb", "c"}, {0.53, 0.12, 1.0}, {.title = "bars", .width = 20}, kAscii),
      "bars\n"
      "a   ########### 0.53\n"
      "bb  ## 0.12\n"
      "c   #################### 1.00");
}

TEST(BarChart, UnicodeEighthsGolden) {
  // 0.53 → 10.6 cells = 85 eighths = 10 full + ▋ (5/8); 0.12 → 19 eighths = 2 full + ▍ (3/8).
  EXPECT_EQ(
      render_bar_chart({"a", "bb", "c"}, {0.53, 0.12, 1.0}, {.title = "", .width = 20}, kUnicode),
      "a   ██████████▋ 0.53\n"
      "bb  ██▍ 0.12\n"
      "c   ████████████████████ 1.00");
}

TEST(BarChart, NegativeValuesGrowLeftFromAnAxis) {
  // Range -0.5..1 over 20 columns: 13.3 columns a unit, 7 columns left of the axis.
  EXPECT_EQ(render_bar_chart({"a", "bb", "c"}, {-0.5, 0.25, 1.0}, {.title = "mixed", .width = 20},
                             kAscii),
            "mixed\n"
            "a   #######| -0.50\n"
            "bb         |### 0.25\n"
            "c          |############# 1.00");
  // Range -0.5..0.3 over 3 columns: 3.75 columns a unit; -0.5 → 1.875 → 2 whole cells left of
  // the axis, 0.3 → 1.125 cells = 9 eighths = █▏ on the right.
  EXPECT_EQ(render_bar_chart({"a", "b"}, {-0.5, 0.3}, {.title = "", .width = 3, .precision = 1},
                             kUnicode),
            "a  ██│ -0.5\n"
            "b    │█▏ 0.3");
}

TEST(BarChart, NonFiniteValuesHaveNoBar) {
  EXPECT_EQ(render_bar_chart({"x", "y", "z"}, {kNaN, kInf, 2},
                             {.title = "", .width = 4, .precision = 0}, kAscii),
            "x  nan\n"
            "y  inf\n"
            "z  #### 2");
  EXPECT_THROW(render_bar_chart({"x"}, {1, 2}, {}, kAscii), std::invalid_argument);
  EXPECT_THROW(render_bar_chart({"x"}, {1}, {.title = "", .width = 0}, kAscii), InvalidOption);
}

TEST(BarChart, ModesAreClean) {
  const std::vector<std::string> labels = {"ε = 0", "γ → 1"};
  const std::vector<double> values = {-1.5, 2.25};
  const BarChartOptions options{.title = "Σ rewards", .width = 30, .precision = 2};
  const std::string ascii =
      render_bar_chart(labels, values, options, kAscii) + "\n" +
      render_histogram(values, {.title = "α", .bins = 3, .width = 10, .precision = 1}, kAscii) +
      "\n" + sparkline(values, kAscii);
  EXPECT_TRUE(all_ascii(ascii)) << ascii;
  EXPECT_NE(ascii.find("eps = 0"), std::string::npos) << ascii;
  const std::string plain =
      render_bar_chart(labels, values, options, kUnicode) + render_histogram(values, {}, kUnicode);
  EXPECT_EQ(plain.find('\x1b'), std::string::npos);
  const std::string coloured = render_bar_chart(labels, values, options, kColour);
  EXPECT_NE(coloured.find("\x1b[1mΣ rewards\x1b[0m"), std::string::npos) << coloured;
}

TEST(Sparkline, EightLevels) {
  const std::vector<double> ramp = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(sparkline(ramp, kUnicode), "▁▂▃▄▅▆▇█");
  EXPECT_EQ(sparkline(ramp, kAscii), " .:-=+*#");
  EXPECT_EQ(sparkline({0, kNaN, 10}, kUnicode), "▁ █");
  EXPECT_EQ(sparkline({2, 2}, kAscii), "--");  // constant: the middle level
  EXPECT_EQ(sparkline({}, kUnicode), "");
}

TEST(Histogram, AsciiGolden) {
  // min 1, max 4, 4 bins of 0.75: counts 1, 2, 3, 4; the NaN is left out and said so.
  EXPECT_EQ(render_histogram({1, 2, 2, 3, 3, 3, 4, 4, 4, 4, kNaN},
                             {.title = "hist", .bins = 4, .width = 20, .precision = 2}, kAscii),
            "hist\n"
            "[1.00, 1.75)  ##### 1\n"
            "[1.75, 2.50)  ########## 2\n"
            "[2.50, 3.25)  ############### 3\n"
            "[3.25, 4.00]  #################### 4\n"
            "(non-finite values left out: 1)");
}

TEST(Histogram, UnicodeGoldenWithNegativeEdges) {
  // -1 .. 1 in 2 bins: [-1, 0) holds -1 and -0.5; [0, 1] holds 0.5 and 1 and 1.
  EXPECT_EQ(render_histogram({-1, -0.5, 0.5, 1, 1},
                             {.title = "", .bins = 2, .width = 6, .precision = 1}, kUnicode),
            "[-1.0,  0.0)  ████ 2\n"
            "[ 0.0,  1.0]  ██████ 3");
}

TEST(Histogram, EmptyAndBadBins) {
  EXPECT_EQ(
      render_histogram({kNaN}, {.title = "h", .bins = 3, .width = 10, .precision = 2}, kAscii),
      "h\n  no data");
  EXPECT_THROW(render_histogram({1}, {.title = "", .bins = 0}, kAscii), InvalidOption);
  // All values equal: one unit wide around them, no division by zero.
  EXPECT_EQ(render_histogram({3, 3}, {.title = "", .bins = 1, .width = 4, .precision = 1}, kAscii),
            "[2.5, 3.5]  #### 2");
}

}  // namespace
}  // namespace rl::text
