// The lesson registry: every lesson source registers itself here, and `tour` lists what it finds.
//
//   int run_my_lesson(int argc, char** argv);
//   const rl::cli::Registrar registrar{{.name = "lesson-mine", .summary = "...", .figure = "...",
//                                       .run = run_my_lesson, .preview = preview_my_lesson}};
#pragma once

#include <string>
#include <vector>

namespace rl::cli {

class Output;

struct LessonInfo {
  std::string name;     // the binary's name, e.g. "lesson-dp"
  std::string summary;  // one line: what it shows
  std::string figure;   // the textbook figures it reproduces ("S&B Fig 4.1, 4.2")
  int (*run)(int argc, char** argv) = nullptr;
  int order = 100;  // position in tour's list (course order); ties by name
  // Optional: the lesson's signature picture for the short tour (a value grid, a curve, a tree),
  // at most about 8 lines, computed in well under a second. `tour` prints it under the summary.
  void (*preview)(Output& out) = nullptr;
};

class Registrar {
 public:
  explicit Registrar(LessonInfo info);
};

// All registered lessons in course order.
std::vector<LessonInfo> registered_lessons();

// Runs lesson `name` with the given arguments (argv[0] is replaced by the name). Exceptions that
// escape the lesson become one line on stderr: exit 2 for bad input (ParseError, InvalidModel,
// InvalidOption), 1 otherwise.
int run_lesson(const std::string& name, int argc, char** argv);

}  // namespace rl::cli
