// Helpers for the control-environment tests: display width of rendered text.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rl::deep::testing {

// The rendered lines (split at '\n'; the final empty piece after the last '\n' is dropped).
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (char ch : text) {
    if (ch == '\n') {
      lines.push_back(line);
      line.clear();
    } else {
      line += ch;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// Columns a line takes: its UTF-8 code points (every glyph used in render() is one column wide).
inline int columns(const std::string& line) {
  int n = 0;
  for (unsigned char ch : line) n += (ch & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

inline int max_columns(const std::string& text) {
  int widest = 0;
  for (const std::string& line : lines_of(text)) widest = std::max(widest, columns(line));
  return widest;
}

inline bool is_ascii(const std::string& text) {
  for (unsigned char ch : text) {
    if (ch >= 0x80) return false;
  }
  return true;
}

}  // namespace rl::deep::testing
