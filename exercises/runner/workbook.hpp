// The workbook as the `exercise` runner sees it: the exercises found under exercises/, their
// titles and hints (from each README.md), and where their binaries and state live.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rl::exercises {

struct ExerciseInfo {
  std::string id;     // the folder name, "02-ucb"
  int number = 0;     // 2
  std::string title;  // README.md's first heading
  std::filesystem::path dir;
  std::vector<std::string> hints;  // README.md's "## Hints", in order
  bool has_run = false;            // run.cpp: `exercise run` shows a lesson section
};

// Every exercises/NN-name folder that holds a test.cpp, in course order.
std::vector<ExerciseInfo> discover(const std::filesystem::path& exercises_dir);

// The first "# " line of a README, without the '#'.
std::string readme_title(const std::string& readme);
// The numbered items ("1. ...", continued on the lines after) under "## Hints".
std::vector<std::string> readme_hints(const std::string& readme);

// The exercise `name` means: its id ("02-ucb"), its number ("2", "02") or its name ("ucb").
// Nothing when no exercise matches.
std::optional<ExerciseInfo> find_exercise(const std::vector<ExerciseInfo>& exercises,
                                          const std::string& name);

// What a run of an exercise's checks wrote with --status FILE.
struct CheckStatus {
  int tests = 0;
  int failed = 0;
  int not_implemented = 0;
  bool passed() const { return tests > 0 && failed == 0; }
  bool not_started() const { return tests > 0 && not_implemented == tests; }
};
std::optional<CheckStatus> read_status(const std::filesystem::path& file);

}  // namespace rl::exercises
