// The toolkit's exceptions. Each message names what is wrong and what is allowed.
#pragma once

#include <stdexcept>
#include <string>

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
