#include "mdp/gridworld_map.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "core/text_file.hpp"

namespace rl::mdp {

// ---------------------------------------------------------------------------------------------
// Moves

MoveDelta move_delta(Move m) {
  switch (m) {
    case Move::up:
      return {-1, 0};
    case Move::down:
      return {1, 0};
    case Move::left:
      return {0, -1};
    case Move::right:
      return {0, 1};
    case Move::up_left:
      return {-1, -1};
    case Move::up_right:
      return {-1, 1};
    case Move::down_left:
      return {1, -1};
    case Move::down_right:
      return {1, 1};
    case Move::stay:
      return {0, 0};
  }
  return {0, 0};
}

const char* move_name(Move m) {
  switch (m) {
    case Move::up:
      return "up";
    case Move::down:
      return "down";
    case Move::left:
      return "left";
    case Move::right:
      return "right";
    case Move::up_left:
      return "up_left";
    case Move::up_right:
      return "up_right";
    case Move::down_left:
      return "down_left";
    case Move::down_right:
      return "down_right";
    case Move::stay:
      return "stay";
  }
  return "?";
}

namespace {

constexpr std::array<Move, 9> kAllMoves = {Move::up,        Move::down,       Move::left,
                                           Move::right,     Move::up_left,    Move::up_right,
                                           Move::down_left, Move::down_right, Move::stay};

}  // namespace

std::optional<Move> move_from_name(std::string_view name) {
  for (Move m : kAllMoves) {
    if (name == move_name(m)) return m;
  }
  return std::nullopt;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Characters

constexpr std::string_view kReservedLetters = "SGHCF";

bool is_letter(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z');
}
bool is_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\v' || ch == '\f';
}
bool is_wall(char ch) {
  return ch == '#';
}
bool is_terminal_cell(char ch) {
  return ch == 'G' || ch == 'H';
}
bool is_builtin_cell(char ch) {
  return ch == '.' || ch == 'F' || ch == '#' || ch == 'S' || ch == 'G' || ch == 'H' || ch == 'C';
}

// 'x' for a printable character, "byte 0xE2" otherwise (so the message stays one clean line).
std::string quote_char(char ch) {
  const auto byte = static_cast<unsigned char>(ch);
  if (byte >= 0x21 && byte <= 0x7E) return fmt::format("'{}'", ch);
  if (ch == ' ') return "a space";
  if (ch == '\t') return "a tab";
  return fmt::format("byte 0x{:02X}", static_cast<unsigned>(byte));
}

// A token for messages: quoted, shortened when very long, non-printable bytes shown as '?'.
std::string quote_text(std::string_view text) {
  std::string out;
  const std::size_t limit = 40;
  for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    out += (byte >= 0x20 && byte <= 0x7E) ? text[i] : '?';
  }
  if (text.size() > limit) out += "...";
  return "'" + out + "'";
}

// Why a teleport letter is not allowed, or "" when it is.
std::string teleport_letter_problem(char ch) {
  if (!is_letter(ch)) return fmt::format("{} is not a letter", quote_char(ch));
  if (kReservedLetters.find(ch) != std::string_view::npos) {
    return fmt::format("'{}' is a built-in cell (S start, G goal, H hole, C cliff, F free)", ch);
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Checks shared by the parser (which adds line and column) and build_gridworld (for maps built
// in code): everything about the grid's contents and how the directives fit the grid.

struct MapProblem {
  enum class Where { map, cell, teleport, wind_columns, wind_cell };
  Where where = Where::map;
  int row = 0;    // Where::cell
  int col = 0;    // Where::cell
  int index = 0;  // Where::teleport, Where::wind_cell
  std::string what;
};

MapProblem at_cell(int row, int col, std::string what) {
  return {MapProblem::Where::cell, row, col, 0, std::move(what)};
}

std::optional<MapProblem> find_grid_problem(const GridworldMap& m) {
  using Where = MapProblem::Where;
  const int rows = m.rows();
  const int cols = m.cols();
  if (rows == 0) return MapProblem{Where::map, 0, 0, 0, "the grid has no rows"};
  if (cols == 0) return at_cell(0, 0, "the first row of the grid is empty");
  if (static_cast<long>(rows) * cols > kMaxMapCells) {
    return MapProblem{Where::map, 0, 0, 0,
                      fmt::format("the grid has {}x{} cells, more than the {} allowed", rows, cols,
                                  kMaxMapCells)};
  }
  for (int r = 0; r < rows; ++r) {
    const int width = static_cast<int>(m.grid[r].size());
    if (width != cols) {
      return at_cell(r, std::min(width, cols),
                     fmt::format("this row has {} cells but the first row has {}; every row must "
                                 "have the same width",
                                 width, cols));
    }
  }

  // The letters of the teleports.
  std::array<int, 256> source_of{};  // char -> teleport index + 1 where it is a source
  std::array<bool, 256> is_target{};
  for (std::size_t t = 0; t < m.teleports.size(); ++t) {
    const Teleport& tp = m.teleports[t];
    const auto problem = [&](std::string what) {
      return MapProblem{Where::teleport, 0, 0, static_cast<int>(t), std::move(what)};
    };
    if (std::string why = teleport_letter_problem(tp.source); !why.empty()) {
      return problem("teleport source " + why);
    }
    if (std::string why = teleport_letter_problem(tp.target); !why.empty()) {
      return problem("teleport target " + why);
    }
    if (tp.source == tp.target) {
      return problem(
          fmt::format("teleport {} leads to itself; the target must be another letter", tp.source));
    }
    if (!std::isfinite(tp.reward)) return problem("the teleport reward must be a finite number");
    const auto s = static_cast<unsigned char>(tp.source);
    if (source_of[s] != 0) {
      return problem(fmt::format("teleport {} is declared twice", tp.source));
    }
    source_of[s] = static_cast<int>(t) + 1;
    is_target[static_cast<unsigned char>(tp.target)] = true;
  }

  // Every cell character, the start, terminals in a continuing map.
  int start_row = -1;
  int start_col = -1;
  int first_cliff_row = -1;
  int first_cliff_col = -1;
  bool can_start = false;
  std::string letters;
  for (const Teleport& tp : m.teleports) {
    letters += fmt::format(" {} {}", tp.source, tp.target);
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const char ch = m.grid[r][c];
      const auto u = static_cast<unsigned char>(ch);
      if (!is_builtin_cell(ch) && source_of[u] == 0 && !is_target[u]) {
        std::string allowed = "allowed: . F (free) # (wall) S (start) G (goal) H (hole) C (cliff)";
        if (letters.empty()) {
          allowed += is_letter(ch) ? fmt::format(", and letters declared by `teleport {} ...`", ch)
                                   : ", and letters declared by `teleport`";
        } else {
          allowed += ", and the teleport letters" + letters;
        }
        return at_cell(r, c, fmt::format("unknown cell character {}; {}", quote_char(ch), allowed));
      }
      if (ch == 'S') {
        if (m.uniform_start) {
          return at_cell(r, c, "a start 'S' and `uniform_start` contradict each other; use one");
        }
        if (start_row >= 0) {
          return at_cell(r, c,
                         fmt::format("a second start 'S' (the first is at row {}, column {}); a "
                                     "map has exactly one start",
                                     start_row, start_col));
        }
        start_row = r;
        start_col = c;
      }
      if (is_terminal_cell(ch) && m.continuing) {
        return at_cell(r, c,
                       fmt::format("{} is terminal, but the map says `continuing` (no terminal "
                                   "cells); remove one of them",
                                   ch == 'G' ? "a goal 'G'" : "a hole 'H'"));
      }
      if (ch == 'C' && first_cliff_row < 0) {
        first_cliff_row = r;
        first_cliff_col = c;
      }
      if (!is_wall(ch) && !is_terminal_cell(ch) && ch != 'C') can_start = true;
    }
  }
  if (start_row < 0 && !m.uniform_start) {
    return MapProblem{Where::map, 0, 0, 0,
                      "no start cell 'S' in the grid; mark one, or write `uniform_start` to "
                      "start anywhere"};
  }
  if (first_cliff_row >= 0 && start_row < 0) {
    return at_cell(first_cliff_row, first_cliff_col,
                   "a cliff 'C' sends the agent back to the start, so the map needs an 'S' (not "
                   "`uniform_start`)");
  }
  if (m.uniform_start && !can_start) {
    return MapProblem{Where::map, 0, 0, 0,
                      "`uniform_start`, but every cell is a wall, goal, hole or cliff: there is no "
                      "cell to start from"};
  }

  // Each teleport has its source cells and exactly one target cell.
  for (std::size_t t = 0; t < m.teleports.size(); ++t) {
    const Teleport& tp = m.teleports[t];
    int sources = 0;
    int target_row = -1;
    int target_col = -1;
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const char ch = m.grid[r][c];
        if (ch == tp.source) ++sources;
        if (ch != tp.target) continue;
        if (target_row >= 0) {
          return at_cell(r, c,
                         fmt::format("teleport target '{}' appears twice (first at row {}, column "
                                     "{}); a target must be a single cell",
                                     tp.target, target_row, target_col));
        }
        target_row = r;
        target_col = c;
      }
    }
    const auto problem = [&](std::string what) {
      return MapProblem{Where::teleport, 0, 0, static_cast<int>(t), std::move(what)};
    };
    if (sources == 0) {
      return problem(fmt::format("teleport {}: the grid has no '{}' cell", tp.source, tp.source));
    }
    if (target_row < 0) {
      return problem(fmt::format("teleport {} leads to '{}', but the grid has no '{}' cell",
                                 tp.source, tp.target, tp.target));
    }
  }

  // Wind.
  if (!m.wind_columns.empty() && static_cast<int>(m.wind_columns.size()) != cols) {
    return MapProblem{Where::wind_columns, 0, 0, 0,
                      fmt::format("wind_columns has {} values but the grid has {} columns",
                                  m.wind_columns.size(), cols)};
  }
  for (int w : m.wind_columns) {
    if (w < -kMaxWind || w > kMaxWind) {
      return MapProblem{Where::wind_columns, 0, 0, 0,
                        fmt::format("wind {} is outside [-{}, {}]", w, kMaxWind, kMaxWind)};
    }
  }
  for (std::size_t k = 0; k < m.wind_cells.size(); ++k) {
    const WindCell& w = m.wind_cells[k];
    const auto problem = [&](std::string what) {
      return MapProblem{Where::wind_cell, 0, 0, static_cast<int>(k), std::move(what)};
    };
    if (w.row < 0 || w.row >= rows || w.col < 0 || w.col >= cols) {
      return problem(
          fmt::format("wind_cell ({}, {}) is outside the {}x{} grid (rows 0..{}, "
                      "columns 0..{})",
                      w.row, w.col, rows, cols, rows - 1, cols - 1));
    }
    if (std::abs(w.up) > kMaxWind || std::abs(w.right) > kMaxWind) {
      return problem(
          fmt::format("wind ({}, {}) is outside [-{}, {}]", w.up, w.right, kMaxWind, kMaxWind));
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (m.wind_cells[j].row == w.row && m.wind_cells[j].col == w.col) {
        return problem(fmt::format("wind_cell ({}, {}) is given twice", w.row, w.col));
      }
    }
  }
  return std::nullopt;
}

// The scalar settings of a map built in code (the parser checks them where they are written).
std::optional<std::string> find_setting_problem(const GridworldMap& m) {
  if (!(m.gamma >= 0.0 && m.gamma <= 1.0))
    return fmt::format("gamma {} is outside [0, 1]", m.gamma);
  if (!(m.slip >= 0.0 && m.slip <= 1.0)) return fmt::format("slip {} is outside [0, 1]", m.slip);
  const std::array<std::pair<const char*, double>, 6> rewards = {
      {{"step_reward", m.step_reward},
       {"goal_reward", m.goal_reward},
       {"hole_reward", m.hole_reward},
       {"cliff_reward", m.cliff_reward},
       {"off_grid_reward", m.off_grid_reward},
       {"wall_reward", m.wall_reward}}};
  for (const auto& [name, value] : rewards) {
    if (!std::isfinite(value)) return fmt::format("{} {} is not a finite number", name, value);
  }
  if (m.actions.empty()) return std::string("the map has no actions");
  for (std::size_t i = 0; i < m.actions.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (m.actions[i] == m.actions[j]) {
        return fmt::format("action {} is listed twice", move_name(m.actions[i]));
      }
    }
  }
  if (m.time_limit < 0) return fmt::format("time_limit {} is negative", m.time_limit);
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Numbers: "-1", "0.5", "1e-3", "+2", or a fraction "2/3". Locale-independent (std::from_chars).

enum class NumberError { none, malformed, out_of_range, divide_by_zero };

NumberError parse_decimal(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return NumberError::malformed;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) return NumberError::out_of_range;
  if (ec != std::errc() || end != s.data() + s.size()) return NumberError::malformed;
  if (!std::isfinite(v)) return NumberError::malformed;  // "inf", "nan"
  out = v;
  return NumberError::none;
}

NumberError parse_real(std::string_view s, double& out) {
  const auto slash = s.find('/');
  if (slash == std::string_view::npos) return parse_decimal(s, out);
  double num = 0.0;
  double den = 0.0;
  if (const NumberError e = parse_decimal(s.substr(0, slash), num); e != NumberError::none) {
    return e;
  }
  if (const NumberError e = parse_decimal(s.substr(slash + 1), den); e != NumberError::none) {
    return e;
  }
  if (den == 0.0) return NumberError::divide_by_zero;
  const double v = num / den;
  if (!std::isfinite(v)) return NumberError::out_of_range;
  out = v;
  return NumberError::none;
}

NumberError parse_whole(std::string_view s, long& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return NumberError::malformed;
  long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) return NumberError::out_of_range;
  if (ec != std::errc() || end != s.data() + s.size()) return NumberError::malformed;
  out = v;
  return NumberError::none;
}

// ---------------------------------------------------------------------------------------------
// The parser

constexpr std::array<std::string_view, 18> kDirectives = {
    "name",          "gamma",           "step_reward", "goal_reward",     "hole_reward",
    "cliff_reward",  "off_grid_reward", "wall_reward", "teleport",        "actions",
    "slip",          "wind_columns",    "wind_cell",   "stochastic_wind", "continuing",
    "uniform_start", "wall_states",     "time_limit"};

bool is_directive(std::string_view word) {
  return std::find(kDirectives.begin(), kDirectives.end(), word) != kDirectives.end();
}

std::string known_directives() {
  std::string out = "grid";
  for (std::string_view d : kDirectives) {
    out += ", ";
    out += d;
  }
  return out;
}

// A word that looks like a (misspelt) directive: two or more lower-case letters or '_'.
bool looks_like_keyword(std::string_view word) {
  if (word.size() < 2) return false;
  return std::all_of(word.begin(), word.end(),
                     [](char ch) { return (ch >= 'a' && ch <= 'z') || ch == '_'; });
}

// A word that looks like a grid row: it has '.' or '#', or only built-in cell letters.
bool looks_like_row(std::string_view word) {
  if (word.find_first_of(".#") != std::string_view::npos) return true;
  return std::all_of(word.begin(), word.end(), [](char ch) { return is_builtin_cell(ch); });
}

struct Token {
  std::string_view text;
  int column;  // 1-based
};

struct Position {
  int line = 0;
  int column = 0;
};

class MapParser {
 public:
  MapParser(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  GridworldMap parse() {
    map_.name = std::string(source_);
    std::size_t pos = 0;
    int line_number = 0;
    while (pos <= text_.size()) {
      std::size_t end = text_.find('\n', pos);
      if (end == std::string_view::npos) end = text_.size();
      ++line_number;
      handle_line(line_number, text_.substr(pos, end - pos));
      if (end == text_.size()) break;
      pos = end + 1;
    }
    last_line_ = line_number;
    finish();
    return std::move(map_);
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& what) const {
    throw ParseError(std::string(source_), line, column, what);
  }
  [[noreturn]] void fail(const Token& token, const std::string& what) const {
    fail(line_, token.column, what);
  }

  void handle_line(int number, std::string_view raw) {
    line_ = number;
    // Cut the comment.
    bool has_comment = false;
    std::size_t cut = raw.size();
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == ';' || (raw[i] == '/' && i + 1 < raw.size() && raw[i + 1] == '/')) {
        cut = i;
        has_comment = true;
        break;
      }
    }
    std::string_view content = raw.substr(0, cut);
    std::size_t first = 0;
    while (first < content.size() && is_space(content[first])) ++first;
    std::size_t last = content.size();
    while (last > first && is_space(content[last - 1])) --last;
    content = content.substr(first, last - first);
    line_end_column_ = static_cast<int>(first + content.size()) + 1;

    if (content.empty()) {
      if (grid_state_ == GridState::inside && !has_comment) {
        grid_state_ = GridState::after;
        grid_end_line_ = line_;
      }
      return;
    }
    any_content_ = true;
    const int first_column = static_cast<int>(first) + 1;
    tokens_.clear();
    for (std::size_t i = 0; i < content.size();) {
      while (i < content.size() && is_space(content[i])) ++i;
      std::size_t j = i;
      while (j < content.size() && !is_space(content[j])) ++j;
      if (j > i) tokens_.push_back({content.substr(i, j - i), first_column + static_cast<int>(i)});
      i = j;
    }
    const std::string_view word = tokens_.front().text;

    if (grid_state_ == GridState::inside) {
      if (word != "grid" && !is_directive(word)) {
        add_row(content, first_column);
        return;
      }
      grid_state_ = GridState::after;  // a directive ends the grid
      grid_end_line_ = line_;
    }
    if (word == "grid") {
      if (grid_state_ != GridState::before) {
        fail(line_, first_column,
             fmt::format("a second grid (the first starts on line {}); a map has one grid",
                         grid_line_));
      }
      if (tokens_.size() > 1) {
        fail(tokens_[1], "`grid` takes no values; write the rows on the lines after it");
      }
      grid_state_ = GridState::inside;
      grid_line_ = line_;
      return;
    }
    if (is_directive(word)) {
      handle_directive(word, content);
      return;
    }
    if (looks_like_row(word)) {
      if (grid_state_ == GridState::after) {
        fail(line_, first_column,
             fmt::format("a grid row after the grid ended (on line {}); the rows of a grid are "
                         "consecutive lines, with no blank line or directive between them",
                         grid_end_line_));
      }
      fail(line_, first_column,
           "a grid row before the grid started; put a line `grid` before the rows");
    }
    fail(tokens_.front(),
         fmt::format("unknown directive {}; known: {}", quote_text(word), known_directives()));
  }

  void add_row(std::string_view content, int first_column) {
    if (tokens_.size() > 1) {
      if (looks_like_keyword(tokens_.front().text)) {
        fail(tokens_.front(), fmt::format("unknown directive {} inside the grid; known: {}",
                                          quote_text(tokens_.front().text), known_directives()));
      }
      const std::size_t space = content.find_first_of(" \t\r\v\f");
      fail(line_, first_column + static_cast<int>(space),
           "a space inside a grid row; write the cells of a row without spaces");
    }
    const long width = static_cast<long>(content.size());
    if (!map_.grid.empty()) {
      const long expected = static_cast<long>(map_.grid.front().size());
      if (width != expected) {
        fail(line_, first_column + static_cast<int>(std::min(width, expected)),
             fmt::format("this row has {} cells but the first row has {}; every row must have "
                         "the same width",
                         width, expected));
      }
    }
    if ((static_cast<long>(map_.grid.size()) + 1) * width > kMaxMapCells) {
      fail(line_, first_column,
           fmt::format("the grid is too large: more than {} cells", kMaxMapCells));
    }
    map_.grid.emplace_back(content);
    row_position_.push_back({line_, first_column});
  }

  // --- directives -----------------------------------------------------------------------------

  void expect_values(std::string_view directive, std::size_t n, std::string_view what) {
    const std::size_t got = tokens_.size() - 1;
    if (got < n) {
      fail(line_, line_end_column_,
           fmt::format("{} needs {}; got {} value{}", directive, what, got, got == 1 ? "" : "s"));
    }
    if (got > n) {
      fail(tokens_[n + 1], fmt::format("{} takes {}; unexpected {}", directive, what,
                                       quote_text(tokens_[n + 1].text)));
    }
  }

  [[noreturn]] void fail_number(const Token& t, std::string_view directive, NumberError e,
                                bool whole) {
    switch (e) {
      case NumberError::out_of_range:
        fail(t, fmt::format("number {} for {} is out of range", quote_text(t.text), directive));
      case NumberError::divide_by_zero:
        fail(t, fmt::format("fraction {} for {} divides by zero", quote_text(t.text), directive));
      case NumberError::none:
      case NumberError::malformed:
        break;
    }
    if (whole) {
      fail(t, fmt::format("bad number {} for {}; expected a whole number like 3 or -1",
                          quote_text(t.text), directive));
    }
    fail(t, fmt::format("bad number {} for {}; expected a number like -1, 0.5, 1e-3 or 2/3",
                        quote_text(t.text), directive));
  }

  double real_value(const Token& t, std::string_view directive) {
    double v = 0.0;
    if (const NumberError e = parse_real(t.text, v); e != NumberError::none) {
      fail_number(t, directive, e, false);
    }
    return v;
  }

  long whole_value(const Token& t, std::string_view directive, long lo, long hi) {
    long v = 0;
    if (const NumberError e = parse_whole(t.text, v); e != NumberError::none) {
      // "1e400" or "3.5" as a whole number: say which.
      double d = 0.0;
      if (e == NumberError::malformed && parse_real(t.text, d) == NumberError::none) {
        fail(t, fmt::format("{} for {} is not a whole number", quote_text(t.text), directive));
      }
      fail_number(t, directive, e, true);
    }
    if (v < lo || v > hi) {
      fail(t, fmt::format("{} {} is outside [{}, {}]", directive, v, lo, hi));
    }
    return v;
  }

  double unit_value(const Token& t, std::string_view directive) {
    const double v = real_value(t, directive);
    if (v < 0.0 || v > 1.0) {
      fail(t, fmt::format("{} {} is outside [0, 1]", directive, quote_text(t.text)));
    }
    return v;
  }

  char letter_value(const Token& t, std::string_view role) {
    if (t.text.size() != 1) {
      fail(t, fmt::format("the teleport {} must be one letter, got {}", role, quote_text(t.text)));
    }
    if (std::string why = teleport_letter_problem(t.text[0]); !why.empty()) {
      fail(t, fmt::format("the teleport {} must be a letter other than S G H C F: {}", role, why));
    }
    return t.text[0];
  }

  void handle_directive(std::string_view word, std::string_view content) {
    const bool repeatable = word == "teleport" || word == "wind_cell";
    if (!repeatable) {
      for (const auto& [seen, line] : seen_) {
        if (seen == word) {
          fail(tokens_.front(),
               fmt::format("{} is given twice (first on line {}); give it once", word, line));
        }
      }
      seen_.emplace_back(word, line_);
    }

    if (word == "name") {
      if (tokens_.size() < 2) fail(line_, line_end_column_, "name needs a text after it");
      const std::size_t offset = static_cast<std::size_t>(tokens_[1].column - tokens_[0].column);
      map_.name = std::string(content.substr(offset));
    } else if (word == "gamma") {
      expect_values(word, 1, "one number in [0, 1]");
      map_.gamma = unit_value(tokens_[1], word);
    } else if (word == "step_reward") {
      expect_values(word, 1, "one number");
      map_.step_reward = real_value(tokens_[1], word);
    } else if (word == "goal_reward") {
      expect_values(word, 1, "one number");
      goal_reward_ = real_value(tokens_[1], word);
    } else if (word == "hole_reward") {
      expect_values(word, 1, "one number");
      hole_reward_ = real_value(tokens_[1], word);
    } else if (word == "cliff_reward") {
      expect_values(word, 1, "one number");
      cliff_reward_ = real_value(tokens_[1], word);
    } else if (word == "off_grid_reward") {
      expect_values(word, 1, "one number");
      off_grid_reward_ = real_value(tokens_[1], word);
    } else if (word == "wall_reward") {
      expect_values(word, 1, "one number");
      wall_reward_ = real_value(tokens_[1], word);
    } else if (word == "teleport") {
      expect_values(word, 3,
                    "a source letter, a target letter and a reward, like `teleport A a 10`");
      Teleport tp{letter_value(tokens_[1], "source"), letter_value(tokens_[2], "target"),
                  real_value(tokens_[3], word)};
      if (tp.source == tp.target) {
        fail(tokens_[2], fmt::format("teleport {} leads to itself; the target must be another "
                                     "letter",
                                     tp.source));
      }
      for (std::size_t t = 0; t < map_.teleports.size(); ++t) {
        if (map_.teleports[t].source == tp.source) {
          fail(tokens_[1], fmt::format("teleport {} is declared twice (first on line {})",
                                       tp.source, teleport_position_[t].line));
        }
      }
      map_.teleports.push_back(tp);
      teleport_position_.push_back({line_, tokens_[1].column});
    } else if (word == "actions") {
      handle_actions();
    } else if (word == "slip") {
      expect_values(word, 1, "one number in [0, 1]");
      map_.slip = unit_value(tokens_[1], word);
    } else if (word == "wind_columns") {
      if (tokens_.size() < 2) {
        fail(line_, line_end_column_, "wind_columns needs one whole number per column");
      }
      map_.wind_columns.clear();
      for (std::size_t i = 1; i < tokens_.size(); ++i) {
        map_.wind_columns.push_back(
            static_cast<int>(whole_value(tokens_[i], word, -kMaxWind, kMaxWind)));
      }
      wind_columns_position_ = {line_, tokens_[1].column};
    } else if (word == "wind_cell") {
      expect_values(word, 4, "ROW COL UP RIGHT (four whole numbers)");
      const long max_index = std::numeric_limits<int>::max();
      WindCell w{
          static_cast<int>(whole_value(tokens_[1], "the wind_cell row", 0, max_index)),
          static_cast<int>(whole_value(tokens_[2], "the wind_cell column", 0, max_index)),
          static_cast<int>(whole_value(tokens_[3], "the wind_cell push up", -kMaxWind, kMaxWind)),
          static_cast<int>(
              whole_value(tokens_[4], "the wind_cell push right", -kMaxWind, kMaxWind))};
      for (std::size_t k = 0; k < map_.wind_cells.size(); ++k) {
        if (map_.wind_cells[k].row == w.row && map_.wind_cells[k].col == w.col) {
          fail(tokens_[1], fmt::format("wind_cell ({}, {}) is given twice (first on line {})",
                                       w.row, w.col, wind_cell_position_[k].line));
        }
      }
      map_.wind_cells.push_back(w);
      wind_cell_position_.push_back({line_, tokens_[1].column});
    } else if (word == "stochastic_wind") {
      expect_values(word, 0, "no values");
      map_.stochastic_wind = true;
    } else if (word == "continuing") {
      expect_values(word, 0, "no values");
      map_.continuing = true;
    } else if (word == "uniform_start") {
      expect_values(word, 0, "no values");
      map_.uniform_start = true;
    } else if (word == "wall_states") {
      expect_values(word, 0, "no values");
      map_.wall_states = true;
    } else if (word == "time_limit") {
      expect_values(word, 1, "one whole number of steps");
      map_.time_limit =
          static_cast<int>(whole_value(tokens_[1], word, 1, std::numeric_limits<int>::max()));
    }
  }

  void handle_actions() {
    if (tokens_.size() < 2) {
      fail(line_, line_end_column_,
           "actions needs a preset (4, 4+stay, king, king+stay) or a list of moves");
    }
    const std::string_view preset = tokens_[1].text;
    const std::vector<Move> four = {Move::up, Move::down, Move::left, Move::right};
    std::vector<Move> king = four;
    king.insert(king.end(), {Move::up_left, Move::up_right, Move::down_left, Move::down_right});
    std::vector<Move> four_stay = four;
    four_stay.push_back(Move::stay);
    std::vector<Move> king_stay = king;
    king_stay.push_back(Move::stay);
    std::optional<std::vector<Move>> chosen;
    if (preset == "4") chosen = four;
    if (preset == "4+stay") chosen = four_stay;
    if (preset == "king") chosen = king;
    if (preset == "king+stay") chosen = king_stay;
    if (chosen) {
      if (tokens_.size() > 2) {
        fail(tokens_[2], fmt::format("actions {} is a preset and takes nothing after it; "
                                     "unexpected {}",
                                     preset, quote_text(tokens_[2].text)));
      }
      map_.actions = std::move(*chosen);
      return;
    }
    map_.actions.clear();
    for (std::size_t i = 1; i < tokens_.size(); ++i) {
      const std::optional<Move> m = move_from_name(tokens_[i].text);
      if (!m) {
        fail(tokens_[i], fmt::format("unknown action {}; use a preset 4, 4+stay, king, king+stay, "
                                     "or the moves up down left right up_left up_right down_left "
                                     "down_right stay",
                                     quote_text(tokens_[i].text)));
      }
      if (std::find(map_.actions.begin(), map_.actions.end(), *m) != map_.actions.end()) {
        fail(tokens_[i], fmt::format("action {} is listed twice", move_name(*m)));
      }
      map_.actions.push_back(*m);
    }
  }

  // --- after the last line --------------------------------------------------------------------

  void finish() {
    if (!any_content_) {
      fail(1, 1,
           "empty map: no grid and no directives; a map needs a line `grid` followed by its rows");
    }
    if (grid_state_ == GridState::before) {
      fail(last_line_, 1, "no grid: add a line `grid` followed by the rows of the map");
    }
    if (map_.grid.empty()) {
      fail(grid_line_, 1, "the grid has no rows; write them on the lines after `grid`");
    }
    map_.goal_reward = goal_reward_.value_or(map_.step_reward);
    map_.hole_reward = hole_reward_.value_or(map_.step_reward);
    map_.cliff_reward = cliff_reward_.value_or(map_.step_reward);
    map_.off_grid_reward = off_grid_reward_.value_or(map_.step_reward);
    map_.wall_reward = wall_reward_.value_or(map_.step_reward);

    const std::optional<MapProblem> problem = find_grid_problem(map_);
    if (!problem) return;
    using Where = MapProblem::Where;
    switch (problem->where) {
      case Where::cell: {
        const Position p = row_position_[static_cast<std::size_t>(problem->row)];
        fail(p.line, p.column + problem->col, problem->what);
      }
      case Where::teleport: {
        const Position p = teleport_position_[static_cast<std::size_t>(problem->index)];
        fail(p.line, p.column, problem->what);
      }
      case Where::wind_columns:
        fail(wind_columns_position_.line, wind_columns_position_.column, problem->what);
      case Where::wind_cell: {
        const Position p = wind_cell_position_[static_cast<std::size_t>(problem->index)];
        fail(p.line, p.column, problem->what);
      }
      case Where::map:
        break;
    }
    fail(grid_line_, 1, problem->what);
  }

  enum class GridState { before, inside, after };

  std::string_view text_;
  std::string_view source_;
  GridworldMap map_;
  int line_ = 0;
  int line_end_column_ = 1;
  int last_line_ = 1;
  bool any_content_ = false;
  GridState grid_state_ = GridState::before;
  int grid_line_ = 0;
  int grid_end_line_ = 0;
  std::vector<Token> tokens_;
  std::vector<Position> row_position_;
  std::vector<std::pair<std::string_view, int>> seen_;
  std::vector<Position> teleport_position_;
  std::vector<Position> wind_cell_position_;
  Position wind_columns_position_;
  std::optional<double> goal_reward_, hole_reward_, cliff_reward_, off_grid_reward_, wall_reward_;
};

}  // namespace

GridworldMap parse_gridworld_map(std::string_view text, std::string_view source_name) {
  return MapParser(text, source_name).parse();
}

GridworldMap load_gridworld_map(const std::string& path) {
  return parse_gridworld_map(read_text_file(path, "map file"), path);
}

// ---------------------------------------------------------------------------------------------
// Building the model

namespace {

struct Branch {
  double prob;
  State next;
  double reward;
};

// Adds a branch, merging it with an earlier one that has the same next state and reward.
void add_branch(std::vector<Branch>& branches, double prob, State next, double reward) {
  if (prob <= 0.0) return;
  for (Branch& b : branches) {
    if (b.next == next && b.reward == reward) {
      b.prob += prob;
      return;
    }
  }
  branches.push_back({prob, next, reward});
}

}  // namespace

FiniteMdp build_gridworld(const GridworldMap& map) {
  if (const std::optional<MapProblem> p = find_grid_problem(map)) {
    if (p->where == MapProblem::Where::cell) {
      throw InvalidModel(
          fmt::format("gridworld map '{}', cell ({}, {}): {}", map.name, p->row, p->col, p->what));
    }
    throw InvalidModel(fmt::format("gridworld map '{}': {}", map.name, p->what));
  }
  if (const std::optional<std::string> p = find_setting_problem(map)) {
    throw InvalidModel(fmt::format("gridworld map '{}': {}", map.name, *p));
  }
  const int rows = map.rows();
  const int cols = map.cols();
  const int cells = rows * cols;
  const auto cell_char = [&](int cell) { return map.grid[cell / cols][cell % cols]; };

  // States: the non-wall cells in row-major order (every cell with wall_states).
  GridLayout layout;
  layout.rows = rows;
  layout.cols = cols;
  layout.cell_state.assign(static_cast<std::size_t>(cells), -1);
  layout.wall.assign(static_cast<std::size_t>(cells), false);
  layout.cell_label.assign(static_cast<std::size_t>(cells), std::string());
  int num_states = 0;
  int start_cell = -1;
  for (int cell = 0; cell < cells; ++cell) {
    const char ch = cell_char(cell);
    layout.wall[cell] = is_wall(ch);
    if (!is_wall(ch) || map.wall_states) {
      layout.cell_state[cell] = num_states++;
      layout.state_cell.push_back(cell);
    }
    if (ch == 'S' || ch == 'G' || ch == 'H' || ch == 'C')
      layout.cell_label[cell] = std::string(1, ch);
    if (ch == 'S') start_cell = cell;
  }

  // Teleports: per letter, the target cell and the reward.
  std::array<int, 256> teleport_of{};  // char -> teleport index + 1
  std::vector<int> target_cell(map.teleports.size(), -1);
  for (std::size_t t = 0; t < map.teleports.size(); ++t) {
    teleport_of[static_cast<unsigned char>(map.teleports[t].source)] = static_cast<int>(t) + 1;
    for (int cell = 0; cell < cells; ++cell) {
      if (cell_char(cell) == map.teleports[t].target) target_cell[t] = cell;
    }
  }
  for (int cell = 0; cell < cells; ++cell) {  // labels: "A" on a source, "A'" on its target
    for (std::size_t t = map.teleports.size(); t-- > 0;) {
      if (cell_char(cell) == map.teleports[t].target) {
        layout.cell_label[cell] = std::string(1, map.teleports[t].source) + "'";
      }
    }
  }
  for (int cell = 0; cell < cells; ++cell) {
    if (teleport_of[static_cast<unsigned char>(cell_char(cell))] != 0) {
      layout.cell_label[cell] = std::string(1, cell_char(cell));
    }
  }

  // The push of the wind when leaving each cell.
  std::vector<int> wind_up(static_cast<std::size_t>(cells), 0);
  std::vector<int> wind_right(static_cast<std::size_t>(cells), 0);
  if (!map.wind_columns.empty()) {
    for (int cell = 0; cell < cells; ++cell) wind_up[cell] = map.wind_columns[cell % cols];
  }
  for (const WindCell& w : map.wind_cells) {
    wind_up[w.row * cols + w.col] += w.up;
    wind_right[w.row * cols + w.col] += w.right;
  }

  const int num_actions = static_cast<int>(map.actions.size());
  MdpBuilder builder(num_states, num_actions);
  builder.set_name(map.name).set_gamma(map.gamma);
  for (int a = 0; a < num_actions; ++a) builder.set_action_name(a, move_name(map.actions[a]));
  for (State s = 0; s < num_states; ++s) {
    const int cell = layout.state_cell[s];
    builder.set_state_name(s, fmt::format("({},{})", cell / cols, cell % cols));
    const char ch = cell_char(cell);
    if (is_terminal_cell(ch) || is_wall(ch)) builder.set_terminal(s);
  }

  // One landing: from (r, c) by (dr, dc) with the wind (up, right); see the header, steps 4-6.
  const auto land = [&](std::vector<Branch>& branches, double prob, int r, int c, int dr, int dc,
                        int up, int right) {
    int tr = r + dr - up;
    int tc = c + dc + right;
    const bool off_grid = tr < 0 || tr >= rows || tc < 0 || tc >= cols;
    tr = std::clamp(tr, 0, rows - 1);
    tc = std::clamp(tc, 0, cols - 1);
    const bool hit_wall = is_wall(map.grid[tr][tc]);
    if (hit_wall) {
      tr = r;
      tc = c;
    }
    const int to = tr * cols + tc;
    const char there = cell_char(to);
    if (there == 'G') {
      add_branch(branches, prob, layout.cell_state[to], map.goal_reward);
    } else if (there == 'H') {
      add_branch(branches, prob, layout.cell_state[to], map.hole_reward);
    } else if (there == 'C') {
      add_branch(branches, prob, layout.cell_state[start_cell], map.cliff_reward);
    } else if (hit_wall) {
      add_branch(branches, prob, layout.cell_state[to], map.wall_reward);
    } else if (off_grid) {
      add_branch(branches, prob, layout.cell_state[to], map.off_grid_reward);
    } else {
      add_branch(branches, prob, layout.cell_state[to], map.step_reward);
    }
  };

  std::vector<Branch> branches;
  for (State s = 0; s < num_states; ++s) {
    const int cell = layout.state_cell[s];
    const char ch = cell_char(cell);
    if (is_terminal_cell(ch) || is_wall(ch)) continue;
    const int r = cell / cols;
    const int c = cell % cols;
    for (int a = 0; a < num_actions; ++a) {
      branches.clear();
      if (const int t = teleport_of[static_cast<unsigned char>(ch)]; t != 0) {
        // S&B Example 3.5: from A every action gives the reward and moves to A'.
        const std::size_t k = static_cast<std::size_t>(t - 1);
        add_branch(branches, 1.0, layout.cell_state[target_cell[k]], map.teleports[k].reward);
      } else {
        const MoveDelta d = move_delta(map.actions[a]);
        // The intended move and, with slip, the two perpendicular ones (d rotated by ±90°).
        struct Direction {
          int dr;
          int dc;
          double prob;
        };
        std::array<Direction, 3> directions = {{{d.drow, d.dcol, 1.0}, {0, 0, 0.0}, {0, 0, 0.0}}};
        const bool slips = map.slip > 0.0 && map.actions[a] != Move::stay;
        if (slips) {
          directions[0].prob = 1.0 - map.slip;
          directions[1] = {-d.dcol, d.drow, map.slip / 2.0};
          directions[2] = {d.dcol, -d.drow, map.slip / 2.0};
        }
        const int up = wind_up[cell];
        const int right = wind_right[cell];
        for (const Direction& dir : directions) {
          if (dir.prob <= 0.0) continue;
          if (map.stochastic_wind && up != 0) {
            // S&B Exercise 6.10: the wind is one stronger, as given, or one weaker, 1/3 each.
            for (int k = 1; k >= -1; --k) {
              land(branches, dir.prob / 3.0, r, c, dir.dr, dir.dc, up + k, right);
            }
          } else {
            land(branches, dir.prob, r, c, dir.dr, dir.dc, up, right);
          }
        }
      }
      for (const Branch& b : branches) builder.add_transition(s, a, b.prob, b.next, b.reward);
    }
  }

  if (map.uniform_start) {
    std::vector<double> d0(static_cast<std::size_t>(num_states), 0.0);
    int count = 0;
    for (State s = 0; s < num_states; ++s) {
      const char ch = cell_char(layout.state_cell[s]);
      if (!is_wall(ch) && !is_terminal_cell(ch) && ch != 'C') {
        d0[s] = 1.0;
        ++count;
      }
    }
    for (double& p : d0) p /= count;
    builder.set_start_distribution(std::move(d0));
  } else {
    builder.set_start(layout.cell_state[start_cell]);
  }
  builder.set_grid(std::move(layout));
  return std::move(builder).build();  // moves the names and the grid into the model
}

// ---------------------------------------------------------------------------------------------
// Warnings

std::vector<std::string> validate_gridworld(const GridworldMap& map) {
  const FiniteMdp mdp = build_gridworld(map);
  const GridLayout& layout = *mdp.grid();
  std::vector<std::string> warnings;

  // Which states can be reached from the start (breadth-first over every outcome).
  const int n = mdp.num_states();
  std::vector<bool> reached(static_cast<std::size_t>(n), false);
  std::vector<State> frontier;
  for (State s = 0; s < n; ++s) {
    if (mdp.start_distribution()[s] > 0.0) {
      reached[s] = true;
      frontier.push_back(s);
    }
  }
  while (!frontier.empty()) {
    const State s = frontier.back();
    frontier.pop_back();
    for (int pair = mdp.pair_begin(s); pair < mdp.pair_end(s); ++pair) {
      for (const Outcome& o : mdp.pair_outcomes(pair)) {
        if (!reached[o.next]) {
          reached[o.next] = true;
          frontier.push_back(o.next);
        }
      }
    }
  }

  // Which cells are connected to a start cell by steps between neighbours, through cells that
  // are not walls, goals, holes or cliffs (and by teleport jumps). A cell outside is walled off,
  // a mistake in the map; a cell that only the dynamics make unreachable (the windy gridworld's
  // bottom right) is not reported.
  const int rows = layout.rows;
  const int cols = layout.cols;
  std::vector<bool> connected(static_cast<std::size_t>(rows * cols), false);
  std::vector<int> cells;
  for (State s = 0; s < n; ++s) {
    if (mdp.start_distribution()[s] > 0.0) {
      connected[layout.state_cell[s]] = true;
      cells.push_back(layout.state_cell[s]);
    }
  }
  while (!cells.empty()) {
    const int cell = cells.back();
    cells.pop_back();
    const int r = cell / cols;
    const int c = cell % cols;
    const char ch = map.grid[r][c];
    if (is_wall(ch) || is_terminal_cell(ch) || ch == 'C') continue;
    std::vector<int> next;
    const auto jump = std::find_if(map.teleports.begin(), map.teleports.end(),
                                   [&](const Teleport& t) { return t.source == ch; });
    if (jump != map.teleports.end()) {
      for (int k = 0; k < rows * cols; ++k) {
        if (map.grid[k / cols][k % cols] == jump->target) next.push_back(k);
      }
    } else {
      if (r > 0) next.push_back(cell - cols);
      if (r + 1 < rows) next.push_back(cell + cols);
      if (c > 0) next.push_back(cell - 1);
      if (c + 1 < cols) next.push_back(cell + 1);
    }
    for (int k : next) {
      if (!connected[k] && !is_wall(map.grid[k / cols][k % cols])) {
        connected[k] = true;
        cells.push_back(k);
      }
    }
  }

  int goals = 0;
  int terminals_reached = 0;
  std::vector<std::string> lost_goals;
  int lost_cells = 0;
  for (State s = 0; s < n; ++s) {
    const int cell = layout.state_cell[s];
    const char ch = map.grid[cell / layout.cols][cell % layout.cols];
    if (ch == 'G') {
      ++goals;
      if (!reached[s])
        lost_goals.push_back(fmt::format("({},{})", cell / layout.cols, cell % layout.cols));
    }
    if (is_terminal_cell(ch) && reached[s]) ++terminals_reached;
    if (!is_wall(ch) && ch != 'C' && !connected[cell]) ++lost_cells;
  }
  const bool has_terminal = std::any_of(
      map.grid.begin(), map.grid.end(),
      [](const std::string& row) { return row.find_first_of("GH") != std::string::npos; });

  if (!lost_goals.empty()) {
    std::string list;
    for (std::size_t i = 0; i < lost_goals.size() && i < 10; ++i) list += " " + lost_goals[i];
    if (lost_goals.size() > 10) list += " ...";
    warnings.push_back(lost_goals.size() == static_cast<std::size_t>(goals) && goals == 1
                           ? "the goal at" + list + " cannot be reached from the start"
                           : fmt::format("{} of {} goals cannot be reached from the start:{}",
                                         lost_goals.size(), goals, list));
  }
  if (!map.continuing && !has_terminal) {
    warnings.push_back(
        "no goal or hole: episodes never end; write `continuing` if that is intended");
  } else if (!map.continuing && terminals_reached == 0) {
    warnings.push_back("no goal or hole can be reached from the start: episodes never end");
  }
  if (lost_cells > 0) {
    warnings.push_back(fmt::format("{} cell{} walled off from the start", lost_cells,
                                   lost_cells == 1 ? " is" : "s are"));
  }
  if (map.continuing && map.gamma >= 1.0) {
    warnings.push_back("gamma 1 in a continuing task: returns can be infinite; use gamma < 1");
  }
  bool any_reward = false;
  for (int pair = 0; pair < mdp.num_pairs() && !any_reward; ++pair) {
    for (const Outcome& o : mdp.pair_outcomes(pair)) any_reward = any_reward || o.reward != 0.0;
  }
  if (!any_reward) warnings.push_back("every reward is 0: there is nothing to learn");
  return warnings;
}

}  // namespace rl::mdp
