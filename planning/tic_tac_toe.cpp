#include "planning/tic_tac_toe.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::planning {

void TicTacToe::throw_illegal(const State& s, Action cell) const {
  throw IllegalMove(
      fmt::format("tic-tac-toe: move {} is illegal in\n{}(legal: an empty cell 0..8 "
                  "while the game is on)",
                  cell, to_string(s)));
}

std::array<int, TicTacToe::kCells> TicTacToe::cells(const State& s) const {
  std::array<int, kCells> c{};
  for (int i = 0; i < kCells; ++i) {
    if (s.x & (1u << i)) c[static_cast<std::size_t>(i)] = 1;
    if (s.o & (1u << i)) c[static_cast<std::size_t>(i)] = 2;
  }
  return c;
}

int TicTacToe::encode(const State& s) const {
  const std::array<int, kCells> c = cells(s);
  int code = 0;
  for (int i = kCells - 1; i >= 0; --i) code = 3 * code + c[static_cast<std::size_t>(i)];
  return code;
}

TicTacToe::State TicTacToe::from_cells(const std::array<int, kCells>& c) const {
  State s;
  int nx = 0;
  int no = 0;
  for (int i = 0; i < kCells; ++i) {
    const int v = c[static_cast<std::size_t>(i)];
    if (v < 0 || v > 2) {
      throw InvalidModel(
          fmt::format("tic-tac-toe: cell {} holds {}, allowed 0 (empty), 1 (X), 2 (O)", i, v));
    }
    if (v == 1) {
      s.x = static_cast<std::uint16_t>(s.x | (1u << i));
      s.hash ^= kKeys[static_cast<std::size_t>(2 * i)];
      ++nx;
      ++s.moves;
    } else if (v == 2) {
      s.o = static_cast<std::uint16_t>(s.o | (1u << i));
      s.hash ^= kKeys[static_cast<std::size_t>(2 * i + 1)];
      ++no;
      ++s.moves;
    }
  }
  if (nx != no && nx != no + 1) {
    throw InvalidModel(fmt::format(
        "tic-tac-toe: {} X and {} O cannot arise in play (X moves first: #X = #O or #O + 1)", nx,
        no));
  }
  return s;
}

TicTacToe::State TicTacToe::decode(int code) const {
  if (code < 0 || code >= kNumCodes) {
    throw InvalidModel(fmt::format("tic-tac-toe: state index {} is out of range [0, 19683)", code));
  }
  std::array<int, kCells> c{};
  for (int i = 0; i < kCells; ++i) {
    c[static_cast<std::size_t>(i)] = code % 3;
    code /= 3;
  }
  return from_cells(c);
}

std::string TicTacToe::to_string(const State& s) const {
  std::string out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int i = 3 * r + c;
      out += (s.x & (1u << i)) ? 'X' : (s.o & (1u << i)) ? 'O' : '.';
      if (c < 2) out += ' ';
    }
    out += '\n';
  }
  return out;
}

std::string TicTacToe::render(const State& s, const BoardStyle& style) const {
  const char* vbar = style.unicode ? "│" : "|";
  const std::string rule = style.unicode ? "───┼───┼───" : "---+---+---";
  std::string out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int i = 3 * r + c;
      std::string mark;
      if (s.x & (1u << i)) {
        mark = style.color ? "\x1b[1;31mX\x1b[0m" : "X";
      } else if (s.o & (1u << i)) {
        mark = style.color ? "\x1b[1;34mO\x1b[0m" : "O";
      } else if (style.show_moves) {
        mark = style.color ? "\x1b[2m" + std::to_string(i) + "\x1b[0m" : std::to_string(i);
      } else {
        mark = " ";
      }
      out += (i == style.highlight) ? "[" + mark + "]" : " " + mark + " ";
      if (c < 2) out += vbar;
    }
    out += '\n';
    if (r < 2) out += rule + '\n';
  }
  return out;
}

}  // namespace rl::planning
