// Small printing helpers every lesson uses: pictures side by side, numbers in their shortest form.
#pragma once

#include <string>
#include <vector>

namespace rl::cli {

class Output;

// "0.1", "500", "1e-06": a number as {:g} prints it (for headings and formulas).
std::string number(double x);

// The widest line of a block of text, in terminal columns.
int block_width(const std::string& block);

struct BlockLayout {
  int gap = 3;                 // columns between blocks on one row
  int width = 100;             // a row holds as many blocks as fit in this many columns
  bool blank_between = false;  // an empty line between two rows of blocks
  bool blank_after = false;    // an empty line after the last row
};

// Prints blocks (grids, tables, trees) side by side, as many on a row as fit.
void print_blocks(Output& out, const std::vector<std::string>& blocks, BlockLayout layout = {});

}  // namespace rl::cli
