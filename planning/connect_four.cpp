#include "planning/connect_four.hpp"

#include <bit>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::planning {

ConnectFour::ConnectFour(ConnectFourOptions options)
    : rows_(options.rows),
      cols_(options.cols),
      height_(options.rows + 1),
      cells_(options.rows * options.cols) {
  if (rows_ < 4 || rows_ > 15) {
    throw InvalidOption(fmt::format(
        "ConnectFourOptions.rows = {}: allowed: 4 to 15 (and (rows + 1) * cols <= 64)", rows_));
  }
  if (cols_ < 4 || (rows_ + 1) * cols_ > 64) {
    throw InvalidOption(
        fmt::format("ConnectFourOptions.cols = {} with rows = {}: allowed: cols >= 4 "
                    "and (rows + 1) * cols <= 64 (bitboards of 64 bits)",
                    cols_, rows_));
  }
  // Every line of four: start cell (r, c) and direction (dr, dc).
  const int dirs[4][2] = {{0, 1}, {1, 0}, {1, 1}, {1, -1}};
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      for (const auto& d : dirs) {
        const int r_end = r + 3 * d[0];
        const int c_end = c + 3 * d[1];
        if (r_end < 0 || r_end >= rows_ || c_end < 0 || c_end >= cols_) continue;
        std::uint64_t w = 0;
        for (int k = 0; k < 4; ++k) {
          w |= std::uint64_t{1} << ((c + k * d[1]) * height_ + r + k * d[0]);
        }
        windows_.push_back(w);
      }
    }
  }
}

std::string ConnectFour::name() const {
  return fmt::format("connect-four {}x{}", rows_, cols_);
}

void ConnectFour::throw_illegal(const State& s, Action col) const {
  std::string legal;
  std::vector<Action> actions;
  legal_actions(s, actions);
  for (Action a : actions) legal += (legal.empty() ? "" : " ") + std::to_string(a);
  throw IllegalMove(fmt::format("connect-four: column {} is illegal here (legal: {})", col,
                                legal.empty() ? "none, the game is over" : legal));
}

double ConnectFour::heuristic(const State& s, int player) const {
  static constexpr double kWeight[4] = {0.0, 1.0, 4.0, 16.0};
  double score = 0.0;
  for (std::uint64_t w : windows_) {
    const int nx = std::popcount(s.x & w);
    const int no = std::popcount(s.o & w);
    if (no == 0 && nx < 4) score += kWeight[nx];
    if (nx == 0 && no < 4) score -= kWeight[no];
  }
  const double v = 0.9 * std::tanh(score / 32.0);
  return player == 0 ? v : -v;
}

int ConnectFour::cell(const State& s, int row, int col) const {
  const std::uint64_t bit = std::uint64_t{1} << (col * height_ + row);
  return (s.x & bit) ? 1 : (s.o & bit) ? 2 : 0;
}

std::string ConnectFour::to_string(const State& s) const {
  std::string out;
  for (int r = rows_ - 1; r >= 0; --r) {
    for (int c = 0; c < cols_; ++c) {
      const int v = cell(s, r, c);
      out += v == 1 ? 'X' : v == 2 ? 'O' : '.';
      if (c + 1 < cols_) out += ' ';
    }
    out += '\n';
  }
  return out;
}

std::string ConnectFour::render(const State& s, const BoardStyle& style) const {
  // The highlighted move is the top stone of column style.highlight.
  int highlight_row = -1;
  if (style.highlight >= 0 && style.highlight < cols_) {
    for (int r = rows_ - 1; r >= 0; --r) {
      if (cell(s, r, style.highlight) != 0) {
        highlight_row = r;
        break;
      }
    }
  }
  const char* side = style.unicode ? "│" : "|";
  std::string out;
  if (style.show_moves) {
    out += " ";
    for (int c = 0; c < cols_; ++c) out += fmt::format("{:^3}", c);
    out += "\n";
  }
  for (int r = rows_ - 1; r >= 0; --r) {
    out += side;
    for (int c = 0; c < cols_; ++c) {
      const int v = cell(s, r, c);
      std::string mark = v == 1 ? "X" : v == 2 ? "O" : style.unicode ? "·" : ".";
      if (style.color && v == 1) mark = "\x1b[1;31mX\x1b[0m";
      if (style.color && v == 2) mark = "\x1b[1;33mO\x1b[0m";
      const bool hl = c == style.highlight && r == highlight_row;
      out += hl ? "[" + mark + "]" : " " + mark + " ";
    }
    out += side;
    out += "\n";
  }
  std::string bottom;
  for (int i = 0; i < 3 * cols_; ++i) bottom += style.unicode ? "─" : "-";
  out += style.unicode ? "└" + bottom + "┘\n" : "+" + bottom + "+\n";
  return out;
}

}  // namespace rl::planning
