// exercise: the workbook's runner.
//
//   exercise list              every exercise with its status (builds what changed first)
//   exercise check NAME        builds that exercise's checks and runs them: each failing check
//                              with its hint, and the first hint while it is not started
//   exercise run NAME          once it passes, its lesson section with your function in place
//   exercise hint NAME [K]     the next hint (or hint K)
//   exercise reset NAME        puts the stub back in student.cpp, after asking
//
// NAME is an exercise's folder name (02-ucb), its number (2) or its name (ucb). Shared flags as in
// the lessons: --color, --ascii, --seed, --quick (passed on to `run`). Usage errors exit with 2.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "exercises/runner/workbook.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"

namespace {

namespace fs = std::filesystem;
using rl::exercises::CheckStatus;
using rl::exercises::ExerciseInfo;
using rl::text::paint;

const fs::path kSource = RL_SOURCE_DIR;
const fs::path kBinary = RL_BINARY_DIR;

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path state_dir(const ExerciseInfo& e) {
  return kBinary / "exercises" / e.id;
}
fs::path tests_binary(const ExerciseInfo& e) {
  return state_dir(e) / ("exercise-" + e.id + "-tests");
}
fs::path run_binary(const ExerciseInfo& e) {
  return state_dir(e) / ("exercise-" + e.id + "-run");
}

int exit_status(int system_result) {
  if (system_result == -1) return 127;
  return WIFEXITED(system_result) ? WEXITSTATUS(system_result) : 128;
}

// The compiler's messages from a build log, without the build tool's progress and commands.
std::string compiler_messages(const fs::path& log) {
  std::ifstream in(log);
  std::string out;
  int lines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '[' || line.rfind("FAILED:", 0) == 0 ||
        line.rfind("ninja:", 0) == 0 || line.rfind("gmake", 0) == 0 || line.rfind("make", 0) == 0 ||
        line.find(" -o ") != std::string::npos) {
      continue;
    }
    if (++lines > 60) {
      out += fmt::format("... (the whole log: {})\n", log.string());
      break;
    }
    out += line + '\n';
  }
  return out;
}

// Words of `text` in lines of at most `width` columns (a longer word gets a line of its own).
std::vector<std::string> wrap(const std::string& text, int width) {
  std::vector<std::string> lines(1);
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    std::string& line = lines.back();
    if (!line.empty() &&
        rl::text::display_width(line) + 1 + rl::text::display_width(word) > width) {
      lines.push_back(word);
    } else {
      line += (line.empty() ? "" : " ") + word;
    }
  }
  return lines;
}

bool log_mentions(const fs::path& log, const std::string& what) {
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.find(what) != std::string::npos) return true;
  }
  return false;
}

class Runner {
 public:
  explicit Runner(rl::cli::Output& out) : out_(out) {}

  const rl::text::Style& style() const { return out_.style(); }

  // Builds the targets; on failure prints the compiler's messages (unless quiet) and returns
  // false.
  bool build(const ExerciseInfo& e, const std::vector<std::string>& targets, bool quiet) {
    fs::create_directories(state_dir(e));
    const fs::path log = state_dir(e) / "build.log";
    std::string command = fmt::format("{} --build {}", quoted(RL_CMAKE_COMMAND), quoted(kBinary));
    for (const std::string& t : targets) command += " --target " + quoted(t);
    command += " > " + quoted(log.string()) + " 2>&1";
    std::cout.flush();
    if (exit_status(std::system(command.c_str())) == 0) return true;
    if (log_mentions(log, "unknown target")) {
      // A folder added since the build was configured: configure again, then build.
      const std::string configure = fmt::format("{} {} > {} 2>&1", quoted(RL_CMAKE_COMMAND),
                                                quoted(kBinary), quoted(log.string()));
      if (exit_status(std::system(configure.c_str())) == 0 &&
          exit_status(std::system(command.c_str())) == 0) {
        return true;
      }
    }
    if (!quiet) {
      out_.line(paint(fmt::format("{} does not compile:", e.id), "31;1", style()));
      out_.print(compiler_messages(log));
    }
    return false;
  }

  // Runs the checks (their report on stdout unless quiet) and reads what they counted.
  std::optional<CheckStatus> run_checks(const ExerciseInfo& e, bool quiet) {
    const fs::path status = state_dir(e) / "status";
    fs::remove(status);
    std::string command = fmt::format("{} --color {} --status {}", quoted(tests_binary(e).string()),
                                      style().color ? "always" : "never", quoted(status.string()));
    if (!style().unicode) command += " --ascii";
    if (quiet) command += " > /dev/null 2>&1";
    std::cout.flush();
    std::system(command.c_str());
    return rl::exercises::read_status(status);
  }

  int hints_shown(const ExerciseInfo& e) const {
    std::ifstream in(state_dir(e) / "hints-shown");
    int n = 0;
    in >> n;
    return n;
  }

  void print_hint(const ExerciseInfo& e, int k) {
    if (e.hints.empty()) {
      out_.line(fmt::format("{} has no hints", e.id));
      return;
    }
    const std::string lead = fmt::format("hint {} of {}: ", k, e.hints.size());
    const std::vector<std::string> lines =
        wrap(rl::text::styled_text(e.hints[static_cast<std::size_t>(k - 1)], style()),
             100 - static_cast<int>(lead.size()));
    for (std::size_t i = 0; i < lines.size(); ++i) {
      out_.line((i == 0 ? paint(lead, "33;1", style()) : std::string(lead.size(), ' ')) + lines[i]);
    }
    if (k > hints_shown(e)) {
      fs::create_directories(state_dir(e));
      std::ofstream(state_dir(e) / "hints-shown") << k << '\n';
    }
  }

  int check(const ExerciseInfo& e) {
    if (!build(e, {"exercise-" + e.id + "-tests"}, false)) return 1;
    const std::optional<CheckStatus> s = run_checks(e, false);
    if (!s) {
      out_.line(paint(fmt::format("{}: the checks stopped before the end (a crash?)", e.id), "31",
                      style()));
      return 1;
    }
    if (s->not_started()) {
      print_hint(e, 1);
      out_.line(fmt::format("Edit {}, then: exercise check {}",
                            (fs::path("exercises") / e.id / "student.cpp").string(), e.id));
    } else if (!s->passed()) {
      if (hints_shown(e) < static_cast<int>(e.hints.size())) {
        out_.line(fmt::format("Stuck? exercise hint {}", e.id));
      }
    } else if (e.has_run) {
      out_.line(fmt::format("See it at work: exercise run {}", e.id));
    }
    return s->passed() ? 0 : 1;
  }

  int run(const ExerciseInfo& e, bool anyway, const std::string& forwarded) {
    if (!e.has_run) {
      out_.line(fmt::format("{} has no lesson section to run", e.id));
      return 1;
    }
    if (!anyway) {
      if (!build(e, {"exercise-" + e.id + "-tests"}, false)) return 1;
      const std::optional<CheckStatus> s = run_checks(e, true);
      if (!s || !s->passed()) {
        out_.line(
            fmt::format("{} does not pass yet ({}): exercise check {}   "
                        "(or exercise run {} --anyway)",
                        e.id,
                        s ? fmt::format("{} of {} checks fail", s->failed, s->tests)
                          : std::string("its checks stopped early"),
                        e.id, e.id));
        return 1;
      }
    }
    if (!build(e, {"exercise-" + e.id + "-run"}, false)) return 1;
    std::cout.flush();
    return exit_status(std::system((quoted(run_binary(e).string()) + forwarded).c_str()));
  }

  int hint(const ExerciseInfo& e, int k) {
    const int n = static_cast<int>(e.hints.size());
    if (k > n) {
      std::cerr << fmt::format("exercise: hint {} of {}: allowed: 1 .. {}\n", k, e.id, n);
      return 2;
    }
    if (k == 0) k = std::min(hints_shown(e) + 1, n);
    print_hint(e, k);
    if (k == n && n > 0) out_.line("That was the last hint.");
    return 0;
  }

  int reset(const ExerciseInfo& e, bool yes) {
    const fs::path stub = state_dir(e) / "stub.cpp";
    const fs::path student = e.dir / "student.cpp";
    if (!fs::exists(stub)) {
      out_.line(
          fmt::format("no copy of the stub of {} in {} (it is taken when CMake first "
                      "configures the build)",
                      e.id, stub.string()));
      return 1;
    }
    if (!yes) {
      out_.print(fmt::format("Put the stub back in {}? Your code in it is lost. [y/N] ",
                             student.string()));
      std::cout.flush();
      std::string answer;
      std::getline(std::cin, answer);
      if (answer != "y" && answer != "Y" && answer != "yes") {
        out_.line("Nothing changed.");
        return 0;
      }
    }
    fs::copy_file(stub, student, fs::copy_options::overwrite_existing);
    fs::remove(state_dir(e) / "hints-shown");
    out_.line(fmt::format("{} is the stub again.", student.string()));
    return 0;
  }

  int list(const std::vector<ExerciseInfo>& exercises) {
    // One build of everything (keeping going past an exercise that does not compile), then
    // each exercise's checks, quietly.
    const std::string generator = RL_CMAKE_GENERATOR;
    const std::string keep_going = generator == "Ninja"                               ? " -- -k 0"
                                   : generator.find("Makefiles") != std::string::npos ? " -- -k"
                                                                                      : "";
    std::string command = fmt::format("{} --build {} --target exercises{} > {} 2>&1",
                                      quoted(RL_CMAKE_COMMAND), quoted(kBinary), keep_going,
                                      quoted((kBinary / "exercises" / "build.log").string()));
    std::cout.flush();
    std::system(command.c_str());
    rl::text::Table t{.title = "The workbook",
                      .columns = {"exercise", "status"},
                      .row_label_header = "",
                      .row_labels = {},
                      .rows = {},
                      .precision = {},
                      .default_precision = 0};
    int passed = 0;
    for (const ExerciseInfo& e : exercises) {
      std::string status = "does not compile";
      std::error_code ec;
      const auto built = fs::last_write_time(tests_binary(e), ec);
      if (!ec && built >= fs::last_write_time(e.dir / "student.cpp")) {
        const std::optional<CheckStatus> s = run_checks(e, true);
        if (!s) {
          status = "its checks stop early";
        } else if (s->passed()) {
          status = fmt::format("passed ({} checks)", s->tests);
          ++passed;
        } else if (s->not_started()) {
          status = "not started";
        } else {
          status = fmt::format("failing {} of {}", s->failed, s->tests);
        }
      }
      t.add_row(e.id, {e.title, status});
    }
    t.row_label_header = "";
    t.columns = {"title", "status"};
    out_.table(t);
    out_.line(fmt::format("{} of {} passed. Start one with: exercise check NAME", passed,
                          exercises.size()));
    return 0;
  }

 private:
  rl::cli::Output& out_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::vector<ExerciseInfo> exercises = rl::exercises::discover(kSource / "exercises");
  std::vector<std::string> names;
  for (const ExerciseInfo& e : exercises) names.push_back(e.id);

  rl::cli::LessonApp app("exercise", "The workbook: graded exercises on the toolkit");
  CLI::App& cli = app.app();
  cli.require_subcommand(1);
  cli.fallthrough();
  std::string name;
  int k = 0;
  bool yes = false;
  bool anyway = false;
  auto exercise_name = [&](CLI::App* sub) {
    sub->add_option("NAME", name, "an exercise: its folder (02-ucb), number (2) or name (ucb)")
        ->required();
  };
  CLI::App* list = cli.add_subcommand("list", "every exercise with its status");
  CLI::App* check = cli.add_subcommand("check", "build one exercise and run its checks");
  exercise_name(check);
  CLI::App* run = cli.add_subcommand("run", "its lesson section, with your function in place");
  exercise_name(run);
  run->add_flag("--anyway", anyway, "run even if the checks do not pass yet");
  CLI::App* hint = cli.add_subcommand("hint", "the next hint, or hint K");
  exercise_name(hint);
  hint->add_option("K", k, "which hint (1, 2, ...)")->check(CLI::PositiveNumber);
  CLI::App* reset = cli.add_subcommand("reset", "put the stub back in student.cpp");
  exercise_name(reset);
  reset->add_flag("--yes", yes, "do not ask");
  // An unknown command gets its own message (CLI11 would only say that one is required).
  const std::vector<std::string> commands = {"list", "check", "run", "hint", "reset"};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg[0] == '-') {
      if (arg == "--seed" || arg == "--csv" || arg == "--color") ++i;  // flags with a value
      continue;
    }
    if (std::find(commands.begin(), commands.end(), arg) == commands.end()) {
      std::cerr << fmt::format("exercise: no command '{}'; allowed: {}\n", arg,
                               fmt::join(commands, ", "))
                << "Usage: exercise list | check NAME | run NAME | hint NAME [K] | reset NAME\n";
      return 2;
    }
    break;
  }
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;

  std::optional<ExerciseInfo> e;
  if (!list->parsed()) {
    e = rl::exercises::find_exercise(exercises, name);
    if (!e) {
      std::cerr << fmt::format("exercise: no exercise '{}'; allowed: {}\n", name,
                               fmt::join(names, ", "));
      return 2;
    }
  }
  const rl::cli::CommonOptions& o = app.options();
  Runner runner(app.out());
  if (list->parsed()) return runner.list(exercises);
  if (check->parsed()) return runner.check(*e);
  if (hint->parsed()) return runner.hint(*e, k);
  if (reset->parsed()) return runner.reset(*e, yes);
  std::string forwarded =
      fmt::format(" --seed {} --color {}", o.seed, app.out().style().color ? "always" : "never");
  if (o.ascii) forwarded += " --ascii";
  if (o.quick) forwarded += " --quick";
  return runner.run(*e, anyway, forwarded);
}
