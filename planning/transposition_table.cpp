#include "planning/transposition_table.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::planning {

TranspositionTable::TranspositionTable(int log2_size) {
  if (log2_size < 1 || log2_size > 30) {
    throw InvalidOption(fmt::format(
        "transposition table log2 size = {}: allowed 1 .. 30 (2^k entries)", log2_size));
  }
  entries_.resize(std::size_t{1} << log2_size);
  mask_ = (std::uint64_t{1} << log2_size) - 1;
}

void TranspositionTable::clear() {
  std::fill(entries_.begin(), entries_.end(), TTEntry{});
}

std::size_t TranspositionTable::used() const {
  return static_cast<std::size_t>(std::count_if(
      entries_.begin(), entries_.end(), [](const TTEntry& e) { return e.bound != Bound::None; }));
}

}  // namespace rl::planning
