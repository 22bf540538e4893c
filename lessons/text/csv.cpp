#include "lessons/text/csv.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "lessons/text/style.hpp"

namespace rl::text {

std::string slugify(const std::string& text) {
  // Greek letters and symbols by their ASCII spellings first, so that a title gives the same
  // name with and without --ascii (v_π -> "v-pi", ε -> "eps").
  const std::string title = to_ascii(text);
  std::string slug;
  bool pending_dash = false;
  for (std::size_t i = 0; i < title.size(); ++i) {
    const char ch = title[i];
    if (ch == '\x1b' && i + 1 < title.size() && title[i + 1] == '[') {
      // An ANSI colour sequence (ESC [ parameters final-letter) is not part of the name.
      i += 2;
      while (i < title.size() && !(title[i] >= '@' && title[i] <= '~')) ++i;
      pending_dash = !slug.empty();
      continue;
    }
    const bool letter = ch >= 'a' && ch <= 'z';
    const bool upper = ch >= 'A' && ch <= 'Z';
    const bool digit = ch >= '0' && ch <= '9';
    if (!letter && !upper && !digit) {
      pending_dash = !slug.empty();  // no leading dash; a run becomes one dash
      continue;
    }
    if (pending_dash) slug += '-';
    pending_dash = false;
    slug += upper ? static_cast<char>(ch - 'A' + 'a') : ch;
  }
  return slug.empty() ? "table" : slug;
}

namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char ch : text) {
    if (ch == '"') quoted += '"';
    quoted += ch;
  }
  return quoted + "\"";
}

// Full precision (the shortest text that reads back as the same double); -0 is written as 0.
std::string number(double v) {
  if (v == 0) return "0";
  return fmt::format("{}", v);
}

std::string cell_text(const Cell& cell) {
  if (const double* v = std::get_if<double>(&cell)) return number(*v);
  if (const std::string* s = std::get_if<std::string>(&cell)) return field(*s);
  return "";
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += fields[i];
  }
  return line + "\n";
}

// The x values of a series: its own, or 1, 2, ..., n.
std::vector<double> x_values(const Series& s) {
  if (!s.x.empty()) return s.x;
  std::vector<double> x;
  for (std::size_t i = 0; i < s.y.size(); ++i) x.push_back(static_cast<double>(i + 1));
  return x;
}

bool share_x(const std::vector<Series>& series) {
  for (const Series& s : series) {
    if (s.y.size() != series[0].y.size() || x_values(s) != x_values(series[0])) return false;
  }
  return true;
}

}  // namespace

std::string to_csv(const Table& table) {
  const bool labelled = !table.row_labels.empty();
  std::vector<std::string> header;
  if (labelled)
    header.push_back(field(table.row_label_header.empty() ? "label" : table.row_label_header));
  for (const std::string& column : table.columns) header.push_back(field(column));
  std::string out = csv_line(header);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<std::string> fields;
    if (labelled) fields.push_back(field(r < table.row_labels.size() ? table.row_labels[r] : ""));
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      fields.push_back(c < table.rows[r].size() ? cell_text(table.rows[r][c]) : "");
    }
    out += csv_line(fields);
  }
  return out;
}

std::string to_csv(const std::vector<Series>& series) {
  if (series.empty()) return "x\n";
  std::string out;
  if (share_x(series)) {
    // Wide: x, then one column per series.
    std::vector<std::string> header = {"x"};
    for (const Series& s : series) header.push_back(field(s.name));
    out = csv_line(header);
    const std::vector<double> x = x_values(series[0]);
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<std::string> fields = {number(x[i])};
      for (const Series& s : series) fields.push_back(number(s.y[i]));
      out += csv_line(fields);
    }
    return out;
  }
  // Long: one row per point.
  out = csv_line({"series", "x", "y"});
  for (const Series& s : series) {
    const std::vector<double> x = x_values(s);
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      const std::string xi = i < x.size() ? number(x[i]) : "";
      out += csv_line({field(s.name), xi, number(s.y[i])});
    }
  }
  return out;
}

Table stack_tables(const std::string& title, const std::string& key_header,
                   const std::vector<std::string>& keys, const std::vector<Table>& tables) {
  Table stacked;
  stacked.title = title;
  if (tables.empty()) return stacked;
  stacked.row_label_header = tables[0].row_label_header;
  stacked.columns.push_back(key_header);
  for (const std::string& c : tables[0].columns) stacked.columns.push_back(c);
  const bool labelled = std::any_of(tables.begin(), tables.end(),
                                    [](const Table& t) { return !t.row_labels.empty(); });
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const Table& t = tables[i];
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      std::vector<Cell> row = {i < keys.size() ? Cell(keys[i]) : Cell{}};
      row.insert(row.end(), t.rows[r].begin(), t.rows[r].end());
      stacked.rows.push_back(std::move(row));
      if (labelled) stacked.row_labels.push_back(r < t.row_labels.size() ? t.row_labels[r] : "");
    }
  }
  return stacked;
}

std::vector<Series> with_unsmoothed(const std::vector<Series>& smoothed,
                                    const std::vector<Series>& raw) {
  std::vector<Series> out;
  for (std::size_t i = 0; i < smoothed.size(); ++i) {
    if (i < raw.size()) {
      out.push_back({.name = smoothed[i].name, .y = raw[i].y, .x = raw[i].x});
      out.push_back(
          {.name = smoothed[i].name + " (smoothed)", .y = smoothed[i].y, .x = smoothed[i].x});
    } else {
      out.push_back(smoothed[i]);
    }
  }
  return out;
}

std::string direction_names(std::uint16_t directions) {
  static const char* const kNames[] = {"up",       "down",      "left",      "right",     "up_left",
                                       "up_right", "down_left", "down_right", "stay"};
  std::string names;
  for (int bit = 0; bit < 9; ++bit) {
    if ((directions & (1u << bit)) == 0) continue;
    if (!names.empty()) names += '|';
    names += kNames[bit];
  }
  return names;
}

GridCsv grid_csv(const GridShape& shape, const std::vector<double>& values,
                 const std::vector<std::uint16_t>& arrows) {
  const std::size_t cells =
      static_cast<std::size_t>(shape.rows) * static_cast<std::size_t>(shape.cols);
  GridCsv grid{.rows = shape.rows, .cols = shape.cols, .states = {}, .values = values,
               .actions = {}, .probabilities = {}, .arrows = {}};
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const bool wall = cell < shape.kinds.size() && shape.kinds[cell] == CellKind::Wall;
    grid.states.push_back(wall ? -1 : static_cast<int>(cell));
  }
  for (const std::uint16_t a : arrows) grid.arrows.push_back(direction_names(a));
  return grid;
}

std::string to_csv(const GridCsv& grid) {
  const std::size_t cells = static_cast<std::size_t>(std::max(grid.rows, 0)) *
                            static_cast<std::size_t>(std::max(grid.cols, 0));
  auto check = [&](std::size_t size, bool optional, const char* what) {
    if ((optional && size == 0) || size == cells) return;
    throw std::invalid_argument(
        fmt::format("grid CSV: {} has {} entries, the grid {}x{} = {} cells", what, size,
                    grid.rows, grid.cols, cells));
  };
  check(grid.states.size(), false, "states");
  check(grid.values.size(), true, "values");
  check(grid.probabilities.size(), true, "probabilities");
  check(grid.arrows.size(), true, "arrows");
  std::vector<std::string> header = {"row", "col", "state"};
  if (!grid.values.empty()) header.emplace_back("value");
  for (const std::string& a : grid.actions) header.push_back(field(a));
  if (!grid.arrows.empty()) header.emplace_back("arrows");
  std::string out = csv_line(header);
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const int state = grid.states[cell];
    if (state < 0) continue;
    const int cols = grid.cols;
    std::vector<std::string> fields = {std::to_string(static_cast<int>(cell) / cols),
                                       std::to_string(static_cast<int>(cell) % cols),
                                       std::to_string(state)};
    if (!grid.values.empty()) fields.push_back(number(grid.values[cell]));
    if (!grid.actions.empty()) {
      const std::vector<double>* p =
          grid.probabilities.empty() ? nullptr : &grid.probabilities[cell];
      if (p != nullptr && !p->empty() && p->size() != grid.actions.size()) {
        throw std::invalid_argument(fmt::format(
            "grid CSV: cell {} has {} probabilities for {} actions", cell, p->size(),
            grid.actions.size()));
      }
      for (std::size_t a = 0; a < grid.actions.size(); ++a) {
        fields.push_back(p != nullptr && !p->empty() ? number((*p)[a]) : "");
      }
    }
    if (!grid.arrows.empty()) fields.push_back(field(grid.arrows[cell]));
    out += csv_line(fields);
  }
  return out;
}

CsvWriter::CsvWriter(std::string directory) : directory_(std::move(directory)) {
  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error || !std::filesystem::is_directory(directory_)) {
    throw std::runtime_error("--csv: cannot create the directory '" + directory_ + "'" +
                             (error ? ": " + error.message() : ": a file of that name exists"));
  }
}

std::string CsvWriter::write(const std::string& title, const std::string& content) {
  const std::string slug = slugify(title);
  std::string name = slug;
  for (int n = 2; std::find(used_.begin(), used_.end(), name) != used_.end(); ++n) {
    name = slug + "-" + std::to_string(n);
  }
  used_.push_back(name);
  const std::string path = (std::filesystem::path(directory_) / (name + ".csv")).string();
  std::ofstream file(path, std::ios::binary);
  file << content;
  if (!file) throw std::runtime_error("--csv: cannot write '" + path + "'");
  return path;
}

}  // namespace rl::text
