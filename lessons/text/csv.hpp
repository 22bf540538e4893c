// The CSV writer behind --csv DIR: one file per table or chart, named after its title.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lessons/text/chart.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/table.hpp"

namespace rl::text {

// "Figure 2.2: average reward" -> "figure-2-2-average-reward": the title spelled in ASCII as
// to_ascii does (Greek letters by their names: "v_π" -> "v_pi", "ε" -> "eps"), then lower-case
// ASCII letters and digits, runs of anything else become one '-'; ANSI colour sequences are
// dropped; empty titles become "table". So --ascii does not change a file's name.
std::string slugify(const std::string& title);

// RFC 4180 CSV: fields with , " or newlines are quoted, quotes doubled. Header row first.
// Lines end with "\n". Numbers keep full precision (the shortest text that reads back as the
// same double, whatever the table's display precision); nan, inf, -inf as such; -0 as 0.
// A table with row labels gets them as its first column (headed row_label_header or "label").
std::string to_csv(const Table& table);
// Columns: x, then one column per series (a long format "series,x,y" when x values differ).
std::string to_csv(const std::vector<Series>& series);

// Tables of the same columns stacked into one (for a CSV with one row per run): the rows of
// tables[i] with a first data column `key_header` holding keys[i], e.g. one comparison table
// per seed -> one row per learner and seed. Columns, row-label header and precision from
// tables[0]; an empty list gives an empty table.
Table stack_tables(const std::string& title, const std::string& key_header,
                   const std::vector<std::string>& keys, const std::vector<Table>& tables);

// The series of a chart drawn smoothed, with their unsmoothed data for the CSV: for each
// i < raw.size(), raw[i]'s points under smoothed[i]'s name, then smoothed[i] as
// "<name> (smoothed)"; the smoothed series past raw.size() (reference lines) as they are.
std::vector<Series> with_unsmoothed(const std::vector<Series>& smoothed,
                                    const std::vector<Series>& raw);

// The numbers behind a value grid or a policy grid, for its CSV: one row per cell that holds a
// state, in row-major order, with the columns
//   row,col,state[,value][,<action 1>,...,<action n>][,arrows]
// (row 0 is the top row, col 0 the left column). A column group is written when its data is
// given: `value` when `values` is not empty; one probability column per action, headed by the
// action's name, when `actions` is not empty; `arrows` when `arrows` is not empty.
struct GridCsv {
  int rows = 0;
  int cols = 0;
  std::vector<int> states;          // rows*cols: the state drawn in each cell; -1: none (skipped)
  std::vector<double> values;       // rows*cols: the value of each cell (nan: none)
  std::vector<std::string> actions;                // the action names (probability columns)
  std::vector<std::vector<double>> probabilities;  // rows*cols, each actions.size() or empty
  std::vector<std::string> arrows;  // rows*cols: the arrows drawn, e.g. "up|right" ("": none)
};

// "up|right" for kUp | kRight: the names of the direction bits, in the order of the bits
// (up, down, left, right, up_left, up_right, down_left, down_right, stay), joined by '|'.
std::string direction_names(std::uint16_t directions);

// A GridCsv from a picture alone: the state of each cell is its index row*cols+col, except
// that walls hold none; values and arrows (direction names) as drawn. Either may be empty.
GridCsv grid_csv(const GridShape& shape, const std::vector<double>& values,
                 const std::vector<std::uint16_t>& arrows);

// Throws std::invalid_argument when a vector's size does not match rows*cols (or a cell's
// probabilities the number of actions).
std::string to_csv(const GridCsv& grid);

// Writes files into a directory (created if missing). Titles used twice get "-2", "-3" suffixes.
class CsvWriter {
 public:
  explicit CsvWriter(std::string directory);  // throws std::runtime_error if it cannot be made
  // Writes `content` to <directory>/<slugify(title)>.csv and returns the path.
  std::string write(const std::string& title, const std::string& content);

 private:
  std::string directory_;
  std::vector<std::string> used_;
};

}  // namespace rl::text
