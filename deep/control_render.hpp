// Helpers shared by the control environments: a character canvas for render() and the checks
// every step() makes. Internal to rl::deep (used by cartpole.cpp, mountain_car.cpp, ...).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rl::deep::detail {

// A rows × cols grid of glyphs (each cell one UTF-8 character, so box-drawing characters take one
// column). Writes outside the grid are ignored, so a drawing can be clipped for free.
class TextCanvas {
 public:
  TextCanvas(int rows, int cols);
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  void put(int row, int col, std::string_view glyph);
  // Writes the characters of ASCII text `s` from (row, col) on, one per cell.
  void text(int row, int col, std::string_view s);
  // Draws glyph on every cell of the segment (r0, c0)–(r1, c1) (coordinates in cells, rounded).
  void line(double r0, double c0, double r1, double c1, std::string_view glyph);
  // The rows joined by '\n' (each line ends with '\n'), trailing spaces removed.
  std::string str() const;

 private:
  int rows_;
  int cols_;
  std::vector<std::string> cells_;
};

// Throws std::logic_error if the episode is over (or never started) and std::out_of_range if
// action is not in [0, num_actions).
void check_step(const char* env_name, bool episode_over, int action, int num_actions);
// Throws std::logic_error if the episode is over or the environment has no continuous action,
// and std::invalid_argument if the action has the wrong size or a NaN.
void check_continuous_step(const char* env_name, bool episode_over, std::size_t size,
                           int action_size, const double* action);

// "+0.0123"-style fixed formatting used by the status lines.
std::string signed_fixed(double value, int decimals);

}  // namespace rl::deep::detail
