// Reading a whole input file (a gridworld map, a .POMDP file) with the toolkit's error shape.
#pragma once

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "core/errors.hpp"

namespace rl {

// A file that cannot be opened or read has no line or column: its message is "PATH: what", not
// "PATH:0:0: what". It is still a ParseError at line 0, column 0.
class UnreadableFile final : public ParseError {
 public:
  UnreadableFile(const std::string& path, const std::string& what)
      : ParseError(path, 0, 0, what), message_(path + ": " + what) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

// The contents of `path`. `kind` names the file in the errors ("map file"): a directory is
// "this is a directory, not a <kind>", and a file that cannot be opened or read says so, with
// errno's reason (" (No such file or directory)").
inline std::string read_text_file(const std::string& path, const std::string& kind) {
  const auto reason = [](int error) {
    return error == 0 ? std::string() : " (" + std::generic_category().message(error) + ")";
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw UnreadableFile(path, "this is a directory, not a " + kind);
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UnreadableFile(path, "cannot open the " + kind + reason(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UnreadableFile(path, "cannot read the " + kind + reason(errno));
  return text.str();
}

}  // namespace rl
