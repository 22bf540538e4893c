// The command line and output channel every lesson shares.
//
//   int run(int argc, char** argv) {
//     rl::cli::LessonApp app("lesson-td", "TD(0) on the random walk (S&B Example 6.2)");
//     double alpha = 0.1;
//     app.add_probability("--alpha", alpha, "step size α");
//     if (auto exit_code = app.parse(argc, argv)) return *exit_code;  // --help, or a bad flag
//     rl::cli::Output& out = app.out();
//     out.heading("...", "...");
//     out.table(table);   // printed, and written as CSV with --csv DIR
//     out.value_grid(shape, values_on_grid(mdp, v), {.title = "v*"}, value_cells(mdp, v));
//     ...
//   }
//
// Shared flags: --help, --seed N, --quick, --csv DIR, --color auto|always|never, --ascii, --step,
// --trace. A bad flag or value prints one line naming the flag and what is allowed, then the
// usage, and parse() returns 2.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lessons/text/chart.hpp"
#include "lessons/text/csv.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace rl::cli {

enum class ColorMode { Auto, Always, Never };

struct CommonOptions {
  std::uint64_t seed = 1;
  bool quick = false;
  std::string csv_dir;
  ColorMode color = ColorMode::Auto;
  bool ascii = false;
  bool step = false;
  bool trace = false;
};

// Colour for ColorMode::Auto: only when stdout is a terminal and NO_COLOR is unset or empty.
bool auto_color(bool stdout_is_tty, const char* no_color_env);

// Where a lesson prints: stdout, in the chosen style, with CSV copies and --step pauses.
class Output {
 public:
  Output(const CommonOptions& options, std::ostream& out, std::istream& in);
  ~Output();
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  const text::Style& style() const { return style_; }
  const CommonOptions& options() const { return options_; }
  bool quick() const { return options_.quick; }
  bool trace() const { return options_.trace; }
  std::uint64_t seed() const { return options_.seed; }

  void print(const std::string& text);      // as is
  void line(const std::string& text = "");  // text and a newline
  // A section title (bold with colour, underlined with ─ / -), then an optional subtitle line.
  // Heading, formula and notice print plain ASCII with --ascii (text::styled_text).
  void heading(const std::string& title, const std::string& subtitle = "");
  // An indented formula line, e.g. "Q(s,a) ← Q(s,a) + α [ r + γ max Q(s',·) − Q(s,a) ]  (6.8)".
  void formula(const std::string& text);
  // "What to notice: ..." wrapped at 100 columns.
  void notice(const std::string& text);
  // Renders and prints; with --csv DIR also writes the data as <title>.csv.
  void table(const text::Table& table);
  void chart(const std::vector<text::Series>& series, const text::LineChartOptions& options);
  // A chart drawn smoothed: the CSV holds both, columns "<name>" (raw[i], unsmoothed) and
  // "<name> (smoothed)" (series[i]) for each i < raw.size() (text::with_unsmoothed).
  void chart(const std::vector<text::Series>& series, const text::LineChartOptions& options,
             const std::vector<text::Series>& raw);
  // Writes a CSV file under --csv DIR (no-op without --csv).
  void csv(const std::string& title, const std::string& content);

  // Value and policy grids. Each renders as text::render_value_grid / render_policy_grid /
  // render_value_policy_grid and, with --csv DIR, writes `cells` (text::to_csv(GridCsv): one row
  // per cell that holds a state, full precision) as <title>.csv. `cells` come from
  // lessons/cli/grid_csv.hpp for an MDP; left empty (rows = 0) they are made from the picture
  // (text::grid_csv: a cell's state is its index). The *_block forms return the picture instead
  // of printing it, for side-by-side views (one CSV per grid all the same).
  void value_grid(const text::GridShape& shape, const std::vector<double>& values,
                  const text::ValueGridOptions& options, const text::GridCsv& cells = {});
  std::string value_grid_block(const text::GridShape& shape, const std::vector<double>& values,
                               const text::ValueGridOptions& options,
                               const text::GridCsv& cells = {});
  void policy_grid(const text::GridShape& shape, const std::vector<std::uint16_t>& arrows,
                   const std::string& title, const text::GridCsv& cells = {});
  std::string policy_grid_block(const text::GridShape& shape,
                                const std::vector<std::uint16_t>& arrows, const std::string& title,
                                const text::GridCsv& cells = {});
  std::string value_policy_grid_block(const text::GridShape& shape,
                                      const std::vector<double>& values,
                                      const std::vector<std::uint16_t>& arrows,
                                      const text::ValueGridOptions& options,
                                      const text::GridCsv& cells = {});
  // Only the CSV of a grid (for a picture drawn some other way): <title>.csv with --csv DIR.
  void grid_csv(const std::string& title, const text::GridCsv& cells);
  bool writes_csv() const { return csv_ != nullptr; }
  // With --step: prints "-- <what>: press Enter to continue --" and waits for a line on stdin.
  // At EOF it stops pausing for the rest of the run. Without --step: nothing.
  void pause(const std::string& what);

  // Picks "↑" or "^" etc.: the Unicode form unless --ascii.
  const char* glyph(const char* unicode, const char* ascii) const {
    return style_.unicode ? unicode : ascii;
  }

 private:
  CommonOptions options_;
  text::Style style_;
  std::ostream& out_;
  std::istream& in_;
  std::unique_ptr<text::CsvWriter> csv_;
  bool pausing_;
};

class LessonApp {
 public:
  LessonApp(std::string name, std::string description);
  ~LessonApp();

  CLI::App& app() { return *app_; }

  // Lesson-specific flags with their allowed ranges (inclusive).
  void add_real(const std::string& flag, double& value, const std::string& help, double min,
                double max);
  void add_probability(const std::string& flag, double& value, const std::string& help) {
    add_real(flag, value, help, 0.0, 1.0);
  }
  void add_count(const std::string& flag, int& value, const std::string& help, int min = 1,
                 int max = 1'000'000'000);
  void add_choice(const std::string& flag, std::string& value, const std::string& help,
                  const std::vector<std::string>& allowed);
  void add_text(const std::string& flag, std::string& value, const std::string& help);
  void add_flag(const std::string& flag, bool& value, const std::string& help);

  // Parses argv. Returns nothing when the lesson should run; 0 after --help; 2 after a usage error
  // (one line on stderr naming the flag and what is allowed, then the usage).
  std::optional<int> parse(int argc, char** argv);
  // Like parse, with explicit streams (for tests).
  std::optional<int> parse(int argc, char** argv, std::ostream& out, std::ostream& err);

  const CommonOptions& options() const { return options_; }
  const std::string& name() const { return name_; }
  Output& out();  // valid after a successful parse

 private:
  std::string name_;
  std::unique_ptr<CLI::App> app_;
  CommonOptions options_;
  std::string color_text_ = "auto";
  std::unique_ptr<Output> output_;
};

}  // namespace rl::cli
