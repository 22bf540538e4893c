#include "deep/control_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rl::deep::detail {

TextCanvas::TextCanvas(int rows, int cols)
    : rows_(rows), cols_(cols), cells_(static_cast<std::size_t>(rows * cols), " ") {}

void TextCanvas::put(int row, int col, std::string_view glyph) {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) return;
  cells_[static_cast<std::size_t>(row * cols_ + col)] = glyph;
}

void TextCanvas::text(int row, int col, std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    put(row, col + static_cast<int>(i), s.substr(i, 1));
  }
}

void TextCanvas::line(double r0, double c0, double r1, double c1, std::string_view glyph) {
  const double length = std::max(std::abs(r1 - r0), std::abs(c1 - c0));
  const int n = std::max(1, static_cast<int>(std::ceil(length)));  // one cell per step
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    put(static_cast<int>(std::lround(r0 + t * (r1 - r0))),
        static_cast<int>(std::lround(c0 + t * (c1 - c0))), glyph);
  }
}

std::string TextCanvas::str() const {
  std::string out;
  for (int r = 0; r < rows_; ++r) {
    std::string line;
    for (int c = 0; c < cols_; ++c) line += cells_[static_cast<std::size_t>(r * cols_ + c)];
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line;
    out += '\n';
  }
  return out;
}

void check_step(const char* env_name, bool episode_over, int action, int num_actions) {
  if (episode_over) {
    throw std::logic_error(std::string(env_name) +
                           ": step() before reset() or after the episode ended; call reset()");
  }
  if (action < 0 || action >= num_actions) {
    throw std::out_of_range(std::string(env_name) + ": action " + std::to_string(action) +
                            " is not in [0, " + std::to_string(num_actions) + ")");
  }
}

void check_continuous_step(const char* env_name, bool episode_over, std::size_t size,
                           int action_size, const double* action) {
  if (action_size == 0) {
    throw std::logic_error(std::string(env_name) +
                           ": step_continuous(): this environment has discrete actions only");
  }
  if (episode_over) {
    throw std::logic_error(std::string(env_name) +
                           ": step() before reset() or after the episode ended; call reset()");
  }
  if (size != static_cast<std::size_t>(action_size)) {
    throw std::invalid_argument(std::string(env_name) + ": step_continuous(): the action has " +
                                std::to_string(size) + " components, expected " +
                                std::to_string(action_size));
  }
  for (std::size_t i = 0; i < size; ++i) {
    if (std::isnan(action[i])) {
      throw std::invalid_argument(std::string(env_name) + ": step_continuous(): action component " +
                                  std::to_string(i) + " is NaN");
    }
  }
}

std::string signed_fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%+.*f", decimals, value);
  return buffer;
}

}  // namespace rl::deep::detail
