#include "lessons/cli/lesson_app.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

namespace rl::cli {

bool auto_color(bool stdout_is_tty, const char* no_color_env) {
  const bool no_color = no_color_env != nullptr && no_color_env[0] != '\0';
  return stdout_is_tty && !no_color;
}

// ---------------------------------------------------------------------------------------------
// Output

Output::Output(const CommonOptions& options, std::ostream& out, std::istream& in)
    : options_(options), out_(out), in_(in), pausing_(options.step) {
  style_.unicode = !options.ascii;
  switch (options.color) {
    case ColorMode::Always:
      style_.color = true;
      break;
    case ColorMode::Never:
      style_.color = false;
      break;
    case ColorMode::Auto:
      style_.color =
          &out == &std::cout && auto_color(isatty(STDOUT_FILENO) == 1, std::getenv("NO_COLOR"));
      break;
  }
  if (!options.csv_dir.empty()) csv_ = std::make_unique<text::CsvWriter>(options.csv_dir);
}

Output::~Output() {
  out_.flush();
}

void Output::print(const std::string& text) {
  out_ << text;
}

void Output::line(const std::string& text) {
  out_ << text << '\n';
}

namespace {

// Greedy word wrap at 100 columns: `lead` before the first line, continuation lines indented by
// its width. Each line ends with a newline.
std::string wrap_words(const std::string& text, const std::string& lead) {
  const int width = 100;
  const std::string indent(static_cast<std::size_t>(text::display_width(lead)), ' ');
  std::istringstream words(text);
  std::string word;
  std::string wrapped;
  std::string current = lead;
  bool line_empty = true;
  while (words >> word) {
    if (!line_empty && text::display_width(current) + 1 + text::display_width(word) > width) {
      wrapped += current + '\n';
      current = indent;
      line_empty = true;
    }
    if (!line_empty) current += ' ';
    current += word;
    line_empty = false;
  }
  return wrapped + current + '\n';
}

}  // namespace

void Output::heading(const std::string& raw_title, const std::string& raw_subtitle) {
  // With --ascii every byte printed is ASCII, whatever the lesson wrote (ε -> eps, − -> -).
  const std::string title = text::styled_text(raw_title, style_);
  const std::string subtitle = text::styled_text(raw_subtitle, style_);
  out_ << '\n';
  if (style_.color) {
    out_ << "\x1b[1m" << title << "\x1b[0m\n";
  } else {
    out_ << title << '\n';
  }
  std::string rule;
  const char* piece = style_.unicode ? "─" : "-";
  for (int i = 0; i < text::display_width(title); ++i) rule += piece;
  out_ << rule << '\n';
  // Each line of the subtitle that is longer than 100 columns is wrapped; the others are printed
  // as written.
  std::istringstream lines(subtitle);
  std::string line;
  while (std::getline(lines, line)) {
    out_ << (text::display_width(line) > 100 ? wrap_words(line, "") : line + '\n');
  }
  out_ << '\n';
}

void Output::formula(const std::string& formula_text) {
  out_ << "    " << text::styled_text(formula_text, style_) << "\n\n";
}

void Output::notice(const std::string& notice_text) {
  out_ << wrap_words(text::styled_text(notice_text, style_), "What to notice: ");
}

void Output::table(const text::Table& table) {
  out_ << text::render(table, style_) << "\n\n";
  if (csv_) csv_->write(table.title, text::to_csv(table));
}

void Output::chart(const std::vector<text::Series>& series, const text::LineChartOptions& options) {
  out_ << text::render_line_chart(series, options, style_) << "\n\n";
  if (csv_) csv_->write(options.title, text::to_csv(series));
}

void Output::csv(const std::string& title, const std::string& content) {
  if (csv_) csv_->write(title, content);
}

void Output::chart(const std::vector<text::Series>& series, const text::LineChartOptions& options,
                   const std::vector<text::Series>& raw) {
  out_ << text::render_line_chart(series, options, style_) << "\n\n";
  if (csv_) csv_->write(options.title, text::to_csv(text::with_unsmoothed(series, raw)));
}

void Output::grid_csv(const std::string& title, const text::GridCsv& cells) {
  if (csv_) csv_->write(title, text::to_csv(cells));
}

std::string Output::value_grid_block(const text::GridShape& shape,
                                     const std::vector<double>& values,
                                     const text::ValueGridOptions& options,
                                     const text::GridCsv& cells) {
  std::string picture = text::render_value_grid(shape, values, options, style_);
  if (csv_) grid_csv(options.title, cells.rows > 0 ? cells : text::grid_csv(shape, values, {}));
  return picture;
}

void Output::value_grid(const text::GridShape& shape, const std::vector<double>& values,
                        const text::ValueGridOptions& options, const text::GridCsv& cells) {
  out_ << value_grid_block(shape, values, options, cells);
}

std::string Output::policy_grid_block(const text::GridShape& shape,
                                      const std::vector<std::uint16_t>& arrows,
                                      const std::string& title, const text::GridCsv& cells) {
  std::string picture = text::render_policy_grid(shape, arrows, title, style_);
  if (csv_) grid_csv(title, cells.rows > 0 ? cells : text::grid_csv(shape, {}, arrows));
  return picture;
}

void Output::policy_grid(const text::GridShape& shape, const std::vector<std::uint16_t>& arrows,
                         const std::string& title, const text::GridCsv& cells) {
  out_ << policy_grid_block(shape, arrows, title, cells);
}

std::string Output::value_policy_grid_block(const text::GridShape& shape,
                                            const std::vector<double>& values,
                                            const std::vector<std::uint16_t>& arrows,
                                            const text::ValueGridOptions& options,
                                            const text::GridCsv& cells) {
  std::string picture = text::render_value_policy_grid(shape, values, arrows, options, style_);
  if (csv_) grid_csv(options.title, cells.rows > 0 ? cells : text::grid_csv(shape, values, arrows));
  return picture;
}

void Output::pause(const std::string& what) {
  if (!pausing_) return;
  out_ << "-- " << what << ": press Enter to continue --" << std::flush;
  std::string ignored;
  if (!std::getline(in_, ignored)) {
    pausing_ = false;  // EOF: run to the end without pausing
    out_ << '\n';
  }
}

// ---------------------------------------------------------------------------------------------
// LessonApp

namespace {

std::string format_limit(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:g}", x);
}

CLI::Validator real_in(double min, double max) {
  const std::string allowed =
      fmt::format("a real number in [{}, {}]", format_limit(min), format_limit(max));
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
            !std::isfinite(value)) {
          return fmt::format("'{}' is not a number; allowed: {}", text, allowed);
        }
        if (value < min || value > max) {
          return fmt::format("{} is out of range; allowed: {}", text, allowed);
        }
        return "";
      },
      "in [" + format_limit(min) + ", " + format_limit(max) + "]");
}

CLI::Validator integer_in(long long min, long long max) {
  const std::string allowed = fmt::format("a whole number in [{}, {}]", min, max);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const long long value = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
          return fmt::format("'{}' is not a whole number; allowed: {}", text, allowed);
        }
        if (value < min || value > max) {
          return fmt::format("{} is out of range; allowed: {}", text, allowed);
        }
        return "";
      },
      fmt::format("in [{}, {}]", min, max));
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        if (text.empty() || text[0] == '-') {
          return fmt::format("'{}' is not allowed; allowed: a whole number in [0, 2^64-1]", text);
        }
        std::strtoull(text.c_str(), &end, 10);
        if (end != text.c_str() + text.size() || errno == ERANGE) {
          return fmt::format("'{}' is not allowed; allowed: a whole number in [0, 2^64-1]", text);
        }
        return "";
      },
      "in [0, 2^64-1]");
}

CLI::Validator one_of(const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        for (const std::string& a : allowed) {
          if (text == a) return "";
        }
        return fmt::format("'{}' is not allowed; allowed: {}", text, list);
      },
      "one of " + list);
}

}  // namespace

LessonApp::LessonApp(std::string name, std::string description)
    : name_(std::move(name)), app_(std::make_unique<CLI::App>(std::move(description), name_)) {
  app_->option_defaults()->always_capture_default();
  app_->add_option("--seed", options_.seed, "Random seed; the same seed gives the same output")
      ->check(seed_value());
  app_->add_flag("--quick", options_.quick, "Small budget: finishes in about a second");
  app_->add_option("--csv", options_.csv_dir,
                   "Also write every table, chart and grid as DIR/<title>.csv")
      ->type_name("DIR");
  app_->add_option("--color", color_text_,
                   "Colour: auto (a terminal and NO_COLOR unset), always, never")
      ->check(one_of({"auto", "always", "never"}));
  app_->add_flag("--ascii", options_.ascii, "Plain ASCII: no Unicode box drawing or arrows");
  app_->add_flag("--step", options_.step, "Pause after each sweep or episode until Enter");
  app_->add_flag("--trace", options_.trace, "Print every update with its numbers");
}

LessonApp::~LessonApp() = default;

void LessonApp::add_real(const std::string& flag, double& value, const std::string& help,
                         double min, double max) {
  CLI::Option* option =
      app_->add_option(flag, value, help)->check(real_in(min, max))->type_name("X");
  // A value outside the range (NaN: "the problem's own") is a placeholder, not a default to show.
  if (!(value >= min && value <= max)) option->default_str("");
}

void LessonApp::add_count(const std::string& flag, int& value, const std::string& help, int min,
                          int max) {
  CLI::Option* option =
      app_->add_option(flag, value, help)->check(integer_in(min, max))->type_name("N");
  if (value < min || value > max) option->default_str("");  // a placeholder, as in add_real
}

void LessonApp::add_choice(const std::string& flag, std::string& value, const std::string& help,
                           const std::vector<std::string>& allowed) {
  app_->add_option(flag, value, help)->check(one_of(allowed))->type_name("NAME");
}

void LessonApp::add_text(const std::string& flag, std::string& value, const std::string& help) {
  app_->add_option(flag, value, help)->type_name("TEXT");
}

void LessonApp::add_flag(const std::string& flag, bool& value, const std::string& help) {
  app_->add_flag(flag, value, help);
}

std::optional<int> LessonApp::parse(int argc, char** argv) {
  return parse(argc, argv, std::cout, std::cerr);
}

std::optional<int> LessonApp::parse(int argc, char** argv, std::ostream& out, std::ostream& err) {
  try {
    app_->parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app_->help();
    return 0;
  } catch (const CLI::ParseError& e) {
    err << name_ << ": " << e.what() << '\n'
        << "Usage: " << name_ << " [OPTIONS]   (" << name_ << " --help lists them)\n";
    return 2;
  }
  options_.color = color_text_ == "always"  ? ColorMode::Always
                   : color_text_ == "never" ? ColorMode::Never
                                            : ColorMode::Auto;
  try {
    output_ = std::make_unique<Output>(options_, std::cout, std::cin);
  } catch (const std::exception& e) {
    err << name_ << ": " << e.what() << '\n';  // the message names --csv
    return 2;
  }
  return std::nullopt;
}

Output& LessonApp::out() {
  if (!output_) throw std::logic_error("LessonApp::out() before a successful parse()");
  return *output_;
}

}  // namespace rl::cli
