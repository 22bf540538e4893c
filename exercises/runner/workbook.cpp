#include "exercises/runner/workbook.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace rl::exercises {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// "3. text" -> 3 and the offset of "text"; 0 when the line is not a numbered item.
int item_number(const std::string& line, std::size_t& text_at) {
  std::size_t i = 0;
  while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
  if (i == 0 || i + 1 >= line.size() || line[i] != '.' || line[i + 1] != ' ') return 0;
  text_at = i + 2;
  return std::stoi(line.substr(0, i));
}

}  // namespace

std::string readme_title(const std::string& readme) {
  std::istringstream in(readme);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) != 0) continue;
    std::string title = trim(line.substr(2));
    // "# 02 · UCB" -> "UCB": the list prints the number already.
    std::size_t digits = 0;
    while (digits < title.size() && std::isdigit(static_cast<unsigned char>(title[digits]))) {
      ++digits;
    }
    if (digits > 0) {
      for (const std::string sep : {" · ", " - ", ". ", " "}) {
        if (title.compare(digits, sep.size(), sep) == 0)
          return trim(title.substr(digits + sep.size()));
      }
    }
    return title;
  }
  return "";
}

std::vector<std::string> readme_hints(const std::string& readme) {
  std::istringstream in(readme);
  std::vector<std::string> hints;
  bool in_hints = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) {
      in_hints = trim(line.substr(3)) == "Hints";
      continue;
    }
    if (!in_hints) continue;
    std::size_t text_at = 0;
    if (item_number(line, text_at) > 0) {
      hints.push_back(trim(line.substr(text_at)));
    } else if (!hints.empty() && !trim(line).empty()) {
      hints.back() += " " + trim(line);  // a hint wrapped over several lines
    }
  }
  return hints;
}

std::vector<ExerciseInfo> discover(const fs::path& exercises_dir) {
  std::vector<ExerciseInfo> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(exercises_dir, ec)) {
    const std::string id = e.path().filename().string();
    if (!e.is_directory() || id.size() < 4 || !std::isdigit(static_cast<unsigned char>(id[0])) ||
        !std::isdigit(static_cast<unsigned char>(id[1])) || id[2] != '-' ||
        !fs::exists(e.path() / "test.cpp")) {
      continue;
    }
    const std::string readme = read_file(e.path() / "README.md");
    out.push_back({.id = id,
                   .number = std::stoi(id.substr(0, 2)),
                   .title = readme_title(readme),
                   .dir = e.path(),
                   .hints = readme_hints(readme),
                   .has_run = fs::exists(e.path() / "run.cpp")});
  }
  std::sort(out.begin(), out.end(),
            [](const ExerciseInfo& a, const ExerciseInfo& b) { return a.id < b.id; });
  return out;
}

std::optional<ExerciseInfo> find_exercise(const std::vector<ExerciseInfo>& exercises,
                                          const std::string& name) {
  const bool is_number =
      !name.empty() && name.size() <= 3 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
  for (const ExerciseInfo& e : exercises) {
    if (e.id == name || e.id.substr(3) == name || (is_number && e.number == std::stoi(name))) {
      return e;
    }
  }
  return std::nullopt;
}

std::optional<CheckStatus> read_status(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  CheckStatus s;
  std::string key;
  int value = 0;
  int seen = 0;
  while (in >> key >> value) {
    if (key == "tests") s.tests = value, ++seen;
    if (key == "failed") s.failed = value, ++seen;
    if (key == "not_implemented") s.not_implemented = value, ++seen;
  }
  if (seen != 3) return std::nullopt;
  return s;
}

}  // namespace rl::exercises
