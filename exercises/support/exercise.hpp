// What every exercise shares: the error a stub throws, and the hint a failing check prints.
//
// A stub is the function an exercise asks for, with its body replaced by
//
//   RL_EXERCISE_TODO("02-ucb", "ucb_bound", q, n, t, c);
//
// (after the exercise and the function come the parameters, so that a stub compiles without
// warnings about parameters it does not use yet)
// which throws rl::exercises::NotImplemented: "ucb_bound is not implemented yet (exercise
// 02-ucb: exercises/02-ucb/student.cpp)". The exercise's checks report it once, with the first
// hint, instead of one failure per check.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace rl::exercises {

// The phrase every not-implemented message holds; the stub checks of the suite look for it.
inline constexpr const char* kNotImplemented = "not implemented yet";

class NotImplemented : public std::logic_error {
 public:
  NotImplemented(const std::string& exercise, const std::string& function);
  const std::string& exercise() const { return exercise_; }
  const std::string& function() const { return function_; }

 private:
  std::string exercise_;
  std::string function_;
};

[[noreturn]] void throw_not_implemented(const char* exercise, const char* function);

template <class... Unused>
[[noreturn]] void todo(const char* exercise, const char* function, const Unused&...) {
  throw_not_implemented(exercise, function);
}

// Runs a lesson section of `exercise run`: NotImplemented, or any other exception out of the
// student's code, becomes one line on stderr and exit status 1 (rather than an abort).
int run_section(const std::function<int()>& section);

// "\nhint: <text>", to stream after a check: EXPECT_EQ(a, b) << hint("...").
std::string hint(const std::string& text);

}  // namespace rl::exercises

// The body of a stub: throws NotImplemented naming the exercise and the function.
#define RL_EXERCISE_TODO(exercise, function, ...) \
  ::rl::exercises::todo(exercise, function __VA_OPT__(, ) __VA_ARGS__)
