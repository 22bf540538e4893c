// The toolkit's exceptions. Each message names what is wrong and what is allowed.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace rl {

// A model (MDP, policy, game) that violates its definition: bad probabilities, indices, rewards.
class InvalidModel : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// An option outside its allowed range (alpha < 0, epsilon > 1, ...).
class InvalidOption : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The one shape of an option error, "<field> = <value>: allowed: <what is allowed>":
//   throw_invalid_option("QLearningOptions.gamma", "1.5", "[0, 1]");
//   → QLearningOptions.gamma = 1.5: allowed: [0, 1]
[[noreturn]] inline void throw_invalid_option(std::string_view field, std::string_view value,
                                              std::string_view allowed) {
  throw InvalidOption(std::string(field) + " = " + std::string(value) +
                      ": allowed: " + std::string(allowed));
}

// A malformed text input (a gridworld map). The message starts with "file:line:column: ".
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string file, int line, int column, const std::string& what)
      : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                           what),
        file_(std::move(file)),
        line_(line),
        column_(column) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::string file_;
  int line_;
  int column_;
};

}  // namespace rl
