#include "lessons/cli/registry.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include <fmt/core.h>

#include "core/errors.hpp"

namespace rl::cli {
namespace {
std::vector<LessonInfo>& registry() {
  static std::vector<LessonInfo> lessons;
  return lessons;
}
}  // namespace

Registrar::Registrar(LessonInfo info) {
  registry().push_back(std::move(info));
}

std::vector<LessonInfo> registered_lessons() {
  std::vector<LessonInfo> lessons = registry();
  std::sort(lessons.begin(), lessons.end(), [](const LessonInfo& a, const LessonInfo& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  return lessons;
}

int run_lesson(const std::string& name, int argc, char** argv) {
  for (const LessonInfo& info : registry()) {
    if (info.name != name) continue;
    try {
      return info.run(argc, argv);
    } catch (const rl::ParseError& e) {
      fmt::print(stderr, "{}: error: {}\n", name, e.what());
      return 2;
    } catch (const std::invalid_argument& e) {  // InvalidModel, InvalidOption
      fmt::print(stderr, "{}: error: {}\n", name, e.what());
      return 2;
    } catch (const std::exception& e) {
      fmt::print(stderr, "{}: error: {}\n", name, e.what());
      return 1;
    }
  }
  fmt::print(stderr, "no lesson named '{}' is built into this binary\n", name);
  return 2;
}

}  // namespace rl::cli
