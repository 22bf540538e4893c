// The main of every exercise's checks: GoogleTest, reporting the way a student needs it.
//
// Each failing check is printed once, with where it failed and its message (which ends with the
// check's hint); checks that fail only because a stub is not implemented yet are reported in one
// line. Nothing is printed for a check that passes. The last line counts the failures.
//
// Flags (besides GoogleTest's own):
//   --color auto|always|never, --ascii     as in the lessons
//   --status FILE                          writes "tests N / failed K / not_implemented M"
//   --verify stub|bug                      the suite's checks of the exercise itself: "stub"
//       exits 0 when every check fails on NotImplemented (no check passes on a stub); "bug"
//       exits 0 when at least one check fails, none on NotImplemented (the planted bug is caught)
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/text/style.hpp"

namespace {

using rl::text::paint;
using rl::text::Style;

struct Failure {
  std::string where;    // file:line
  std::string message;  // GoogleTest's summary, with the hint streamed after the check
};

struct Counts {
  int tests = 0;
  int failed = 0;
  int not_implemented = 0;  // failed with NotImplemented and nothing else
  // Each distinct NotImplemented message, with the number of checks that failed on it.
  std::vector<std::pair<std::string, int>> todo;
};

bool is_not_implemented(const std::string& message) {
  return message.find(rl::exercises::kNotImplemented) != std::string::npos;
}

// Strips GoogleTest's wrapping of an exception's message: C++ exception with description "..."
// thrown in the test body.
std::string exception_text(const std::string& message) {
  const std::string open = "with description \"";
  const auto b = message.find(open);
  const auto e = message.rfind("\" thrown");
  if (b == std::string::npos || e == std::string::npos || e <= b) return message;
  return message.substr(b + open.size(), e - b - open.size());
}

class StudentPrinter : public testing::EmptyTestEventListener {
 public:
  StudentPrinter(Style style, Counts& counts) : style_(style), counts_(counts) {}

  void OnTestStart(const testing::TestInfo&) override { failures_.clear(); }

  void OnTestPartResult(const testing::TestPartResult& r) override {
    if (!r.failed()) return;
    std::string where = r.file_name() ? r.file_name() : "";
    if (const auto slash = where.find("exercises/"); slash != std::string::npos) {
      where = where.substr(slash);  // the path a student sees in the repository
    }
    if (r.line_number() >= 0) where += fmt::format(":{}", r.line_number());
    failures_.push_back({where, r.summary()});
  }

  void OnTestEnd(const testing::TestInfo& info) override {
    ++counts_.tests;
    if (!info.result()->Failed()) return;
    ++counts_.failed;
    bool todo = !failures_.empty();
    for (const Failure& f : failures_) todo = todo && is_not_implemented(f.message);
    if (todo) {
      ++counts_.not_implemented;
      const std::string message = exception_text(failures_[0].message);
      auto it = std::find_if(counts_.todo.begin(), counts_.todo.end(),
                             [&](const auto& t) { return t.first == message; });
      if (it == counts_.todo.end()) {
        counts_.todo.emplace_back(message, 1);
      } else {
        ++it->second;
      }
      return;
    }
    const std::string name = fmt::format("{}.{}", info.test_suite_name(), info.name());
    std::cout << paint(style_.unicode ? "✗ " : "x ", "31", style_)
              << paint(rl::text::styled_text(name, style_), "1", style_) << '\n';
    for (const Failure& f : failures_) {
      std::cout << "    " << paint(f.where, "2", style_) << '\n';
      for (const std::string& line : rl::text::split_lines(f.message)) {
        if (line.find_first_not_of(' ') == std::string::npos) continue;  // GoogleTest's spacing
        const bool is_hint = line.rfind("hint:", 0) == 0;
        std::cout << "    "
                  << (is_hint ? paint(rl::text::styled_text(line, style_), "33", style_)
                              : rl::text::styled_text(line, style_))
                  << '\n';
      }
    }
    std::cout << '\n';
  }

  void OnTestProgramEnd(const testing::UnitTest&) override {
    const Counts& c = counts_;
    for (const auto& [message, checks] : c.todo) {
      std::cout << paint(style_.unicode ? "… " : "... ", "33", style_)
                << rl::text::styled_text(message, style_) << ": "
                << fmt::format("{} {} wait{} for it", checks, checks == 1 ? "check" : "checks",
                               checks == 1 ? "s" : "")
                << '\n';
    }
    if (c.failed == 0) {
      std::cout << paint(style_.unicode ? "✓ " : "ok ", "32", style_)
                << fmt::format("all {} checks pass", c.tests) << '\n';
    } else {
      std::cout << fmt::format("{} of {} checks fail", c.failed, c.tests) << '\n';
    }
  }

 private:
  Style style_;
  Counts& counts_;
  std::vector<Failure> failures_;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << what
            << "\nflags: --color auto|always|never, --ascii, --status FILE, --verify stub|bug "
            << "(and GoogleTest's --gtest_*)\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  std::string color = "auto";
  std::string status_file;
  std::string verify;
  bool ascii = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= argc) usage_error(fmt::format("{} needs a value", flag));
      return argv[++i];
    };
    if (arg == "--color") {
      color = value("--color");
      if (color != "auto" && color != "always" && color != "never") {
        usage_error(fmt::format("--color {}: allowed: auto, always, never", color));
      }
    } else if (arg == "--ascii") {
      ascii = true;
    } else if (arg == "--status") {
      status_file = value("--status");
    } else if (arg == "--verify") {
      verify = value("--verify");
      if (verify != "stub" && verify != "bug") {
        usage_error(fmt::format("--verify {}: allowed: stub, bug", verify));
      }
    } else {
      usage_error(fmt::format("unknown flag {}", arg));
    }
  }
  Style style;
  style.unicode = !ascii;
  style.color =
      color == "always" ||
      (color == "auto" && rl::cli::auto_color(isatty(STDOUT_FILENO) == 1, std::getenv("NO_COLOR")));

  Counts counts;
  testing::TestEventListeners& listeners = testing::UnitTest::GetInstance()->listeners();
  delete listeners.Release(listeners.default_result_printer());
  listeners.Append(new StudentPrinter(style, counts));  // owned by GoogleTest
  const int result = RUN_ALL_TESTS();

  if (!status_file.empty()) {
    std::ofstream(status_file) << fmt::format("tests {}\nfailed {}\nnot_implemented {}\n",
                                              counts.tests, counts.failed, counts.not_implemented);
  }
  if (verify == "stub") {
    const bool ok = counts.tests > 0 && counts.not_implemented == counts.tests;
    std::cout << (ok ? "stub check: every check fails on the stub, as it should\n"
                     : fmt::format("stub check FAILED: {} of {} checks do not fail with \"{}\"\n",
                                   counts.tests - counts.not_implemented, counts.tests,
                                   rl::exercises::kNotImplemented));
    return ok ? 0 : 1;
  }
  if (verify == "bug") {
    const bool ok = counts.failed > 0 && counts.not_implemented == 0;
    std::cout << (ok ? fmt::format("bug check: {} of {} checks catch the planted bug\n",
                                   counts.failed, counts.tests)
                     : std::string("bug check FAILED: no check catches the planted bug\n"));
    return ok ? 0 : 1;
  }
  return result;
}
