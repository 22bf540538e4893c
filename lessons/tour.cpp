// tour: a short guided walk through the lessons (one picture each), every lesson's demo with
// --full, or one lesson's demo with `tour LESSON`.
//
// The list comes from the lesson registry (every lessons/*.cpp registers itself), so a new lesson
// appears here without editing this file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>

#include <CLI/CLI.hpp>

#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/table.hpp"

namespace {

using rl::cli::LessonInfo;

std::vector<LessonInfo> other_lessons() {
  std::vector<LessonInfo> lessons;
  for (const LessonInfo& info : rl::cli::registered_lessons()) {
    if (info.name != "tour") lessons.push_back(info);
  }
  return lessons;
}

void print_catalogue(rl::cli::Output& out, const std::vector<LessonInfo>& lessons) {
  // Two lines a lesson (what it shows; what it reproduces), so the list fits 100 columns.
  out.line("Lessons (each is a binary in build/<preset>/bin; run one with --help for its flags)");
  out.line();
  std::string csv = "lesson,what it shows,reproduces\n";
  for (const LessonInfo& info : lessons) {
    out.line(fmt::format("  {:<16} {}", info.name, info.summary));
    if (!info.figure.empty()) out.line(fmt::format("  {:<16} reproduces: {}", "", info.figure));
    csv += fmt::format("\"{}\",\"{}\",\"{}\"\n", info.name, info.summary, info.figure);
  }
  out.line();
  out.csv("Lessons", csv);
}

// The README's catalogue table; a test checks that README.md holds exactly this.
void print_markdown(rl::cli::Output& out) {
  out.line("| lesson | what it shows | reproduces |");
  out.line("|---|---|---|");
  for (const LessonInfo& info : rl::cli::registered_lessons()) {
    out.line(fmt::format("| `{}` | {} | {} |", info.name, info.summary, info.figure));
  }
}

// The renderers on a small example, shown until lessons of their own exist: the 4×4 gridworld of
// S&B Example 4.1 with its exact values under the random policy (as printed in the book).
void text_demo(rl::cli::Output& out) {
  using namespace rl::text;
  out.heading("The text renderers, on S&B's 4x4 gridworld (Example 4.1)",
              "v_pi of the equiprobable random policy, and the greedy policy with respect to it");
  GridShape shape{
      .rows = 4, .cols = 4, .kinds = std::vector<CellKind>(16, CellKind::Free), .labels = {}};
  shape.kinds[0] = CellKind::Terminal;
  shape.kinds[15] = CellKind::Terminal;
  const std::vector<double> v = {0,   -14, -20, -22, -14, -18, -20, -20,
                                 -20, -20, -18, -14, -22, -20, -14, 0};
  // Greedy arrows with respect to v: every neighbour with the highest value.
  std::vector<std::uint16_t> arrows(16, 0);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const int cell = r * 4 + c;
      if (shape.kinds[cell] == CellKind::Terminal) continue;
      const int nr[4] = {r > 0 ? r - 1 : r, r < 3 ? r + 1 : r, r, r};
      const int nc[4] = {c, c, c > 0 ? c - 1 : c, c < 3 ? c + 1 : c};
      const std::uint16_t bits[4] = {kUp, kDown, kLeft, kRight};
      double best = -1e300;
      for (int k = 0; k < 4; ++k) best = std::max(best, v[nr[k] * 4 + nc[k]]);
      for (int k = 0; k < 4; ++k) {
        if (v[nr[k] * 4 + nc[k]] == best) arrows[cell] |= bits[k];
      }
    }
  }
  ValueGridOptions options{.title = "v_pi", .precision = 0, .heat = true, .cell_width = 0};
  out.print(side_by_side({render_value_grid(shape, v, options, out.style()),
                          render_policy_grid(shape, arrows, "greedy", out.style())},
                         4));
  out.line();
  // A chart: how fast the error of the first sweeps of iterative policy evaluation falls, here
  // simply the geometric curves 0.9^k and 0.7^k as an example of several series.
  std::vector<double> a, b;
  for (int k = 0; k < 40; ++k) {
    a.push_back(std::pow(0.9, k));
    b.push_back(std::pow(0.7, k));
  }
  out.chart({{.name = "0.9^k", .y = a, .x = {}}, {.name = "0.7^k", .y = b, .x = {}}},
            {.title = "Geometric decay", .x_label = "k", .y_label = "", .width = 80, .height = 10});
}

// Where the lesson binaries are, as a path to type from the current directory
// ("build/dev/bin/lesson-dp"); the bare name when that cannot be told.
std::string command_for(const std::string& lesson) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return lesson;
  std::filesystem::path dir = exe.parent_path();
  const std::filesystem::path relative = std::filesystem::relative(dir, ec);
  if (!ec && !relative.empty() && relative.native().rfind("..", 0) != 0) dir = relative;
  return (dir / lesson).string();
}

// One lesson's --quick demo, in the tour's seed and style.
int run_demo(rl::cli::Output& out, const rl::cli::CommonOptions& opts, const LessonInfo& info) {
  std::vector<std::string> args = {info.name, "--quick", "--seed", std::to_string(opts.seed)};
  if (opts.ascii) args.push_back("--ascii");
  args.push_back("--color");
  args.push_back(out.style().color ? "always" : "never");
  if (!opts.csv_dir.empty()) {
    args.push_back("--csv");
    args.push_back(opts.csv_dir + "/" + info.name);
  }
  std::vector<char*> argv_lesson;
  for (std::string& a : args) argv_lesson.push_back(a.data());
  argv_lesson.push_back(nullptr);
  std::fflush(stdout);
  return rl::cli::run_lesson(info.name, static_cast<int>(args.size()), argv_lesson.data());
}

// The short tour: for each lesson one line on what it teaches, its signature picture, and the
// command that runs it in full.
void guided_walk(rl::cli::Output& out, const std::vector<LessonInfo>& lessons) {
  out.heading("RL Toolkit tour",
              "One lesson per topic, in course order. Each shows one picture here; run it for the rest.");
  bool first = true;
  for (const LessonInfo& info : lessons) {
    if (!first) out.line();
    first = false;
    out.line(rl::text::paint(fmt::format("{}  {}", info.name, info.summary), "1", out.style()));
    if (info.preview != nullptr) info.preview(out);
    std::string run = fmt::format("  run: {}", command_for(info.name));
    const std::string figure = fmt::format("   (reproduces {})", info.figure);
    if (!info.figure.empty() && rl::text::display_width(run + figure) <= 100) run += figure;
    out.line(rl::text::paint(run, "2", out.style()));
    out.pause(info.name);
  }
  out.line();
  out.line("Every lesson takes --help, --seed N, --quick, --csv DIR, --color, --ascii, --step, --trace.");
  out.line("tour --full runs every lesson's --quick demo; tour LESSON runs one of them.");
}

int run_tour(int argc, char** argv) {
  rl::cli::LessonApp app("tour", "A walk through the toolkit's lessons, and a list of them");
  bool list_only = false;
  bool markdown = false;
  bool full = false;
  std::string only;
  app.add_flag("--list", list_only, "Only list the lessons");
  app.add_flag("--markdown", markdown, "Print the lesson catalogue as the README's Markdown table");
  app.add_flag("--full", full, "Run every lesson's --quick demo in turn (a long read)");
  app.app().add_option("lesson", only, "Run this lesson's --quick demo only")->type_name("LESSON");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  const std::vector<LessonInfo> lessons = other_lessons();
  if (markdown) {
    print_markdown(out);
    return 0;
  }
  const rl::cli::CommonOptions& opts = app.options();
  if (!only.empty()) {
    std::string allowed;
    for (const LessonInfo& info : lessons) {
      if (info.name == only) return run_demo(out, opts, info);
      allowed += (allowed.empty() ? "" : ", ") + info.name;
    }
    fmt::print(stderr, "tour: LESSON '{}' is not a lesson; allowed: {}\n", only, allowed);
    fmt::print(stderr, "Usage: tour [OPTIONS] [LESSON]   (tour --help lists them)\n");
    return 2;
  }
  if (list_only) {
    out.heading("RL Toolkit tour", "Reinforcement learning and planning, one small lesson per topic");
    print_catalogue(out, lessons);
    return 0;
  }
  if (!full) {
    if (lessons.empty()) {
      text_demo(out);
      return 0;
    }
    guided_walk(out, lessons);
    return 0;
  }

  out.heading("RL Toolkit tour", "Reinforcement learning and planning, one small lesson per topic");
  print_catalogue(out, lessons);
  if (lessons.empty()) text_demo(out);
  for (const LessonInfo& info : lessons) {
    out.heading(fmt::format("tour: {} --quick", info.name), info.summary);
    const int rc = run_demo(out, opts, info);
    if (rc != 0) return rc;
    out.pause(info.name);
  }

  out.heading("Where to go next");
  if (lessons.empty()) {
    out.line("No lesson binaries are built yet; the renderers above are what they will use.");
  }
  for (const LessonInfo& info : lessons) {
    out.line(fmt::format("  {:<18} run it in full: {}", info.name, command_for(info.name)));
  }
  out.line(
      "  Every lesson takes --help, --seed N, --quick, --csv DIR, --color, --ascii, --step, "
      "--trace.");
  return 0;
}

const rl::cli::Registrar registrar{{.name = "tour",
                                    .summary = "a short guided walk: one picture per lesson (--full runs every demo)",
                                    .figure = "",
                                    .run = run_tour,
                                    .order = 0}};

}  // namespace
