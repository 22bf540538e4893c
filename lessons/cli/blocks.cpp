#include "lessons/cli/blocks.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "lessons/cli/lesson_app.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/style.hpp"

namespace rl::cli {

std::string number(double x) {
  return fmt::format("{:g}", x);
}

int block_width(const std::string& block) {
  int width = 0;
  for (const std::string& line : text::split_lines(block)) {
    width = std::max(width, text::display_width(line));
  }
  return width;
}

void print_blocks(Output& out, const std::vector<std::string>& blocks, BlockLayout layout) {
  std::vector<std::string> row;
  int width = 0;
  bool first_row = true;
  auto flush = [&] {
    if (row.empty()) return;
    if (!first_row && layout.blank_between) out.line();
    out.print(text::side_by_side(row, layout.gap));
    out.line();
    first_row = false;
    row.clear();
    width = 0;
  };
  for (const std::string& block : blocks) {
    const int w = block_width(block);
    if (!row.empty() && width + layout.gap + w > layout.width) flush();
    width += (row.empty() ? 0 : layout.gap) + w;
    row.push_back(block);
  }
  flush();
  if (layout.blank_after) out.line();
}

}  // namespace rl::cli
