#include "exercises/support/exercise.hpp"

#include <exception>
#include <iostream>

#include <fmt/format.h>

namespace rl::exercises {

NotImplemented::NotImplemented(const std::string& exercise, const std::string& function)
    : std::logic_error(
          fmt::format("{} is {} (exercises/{}/student.cpp)", function, kNotImplemented, exercise)),
      exercise_(exercise),
      function_(function) {}

void throw_not_implemented(const char* exercise, const char* function) {
  throw NotImplemented(exercise, function);
}

int run_section(const std::function<int()>& section) {
  try {
    return section();
  } catch (const NotImplemented& e) {
    std::cerr << e.what() << ": write it first (exercise check " << e.exercise() << ")\n";
  } catch (const std::exception& e) {
    std::cerr << "your code threw: " << e.what() << '\n';
  }
  return 1;
}

std::string hint(const std::string& text) {
  return "\nhint: " + text;
}

}  // namespace rl::exercises
