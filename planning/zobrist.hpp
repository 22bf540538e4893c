// Zobrist hashing (Zobrist 1970): one random 64-bit key per (piece, square); the hash of a position
// is the XOR of the keys of its pieces. Placing or removing a piece XORs one key, so a game updates
// the hash in O(1) per move, and a transposition table can index positions by it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"

namespace rl::planning {

// The key for `index` of a table drawn from `seed`: fixed, so hashes are the same on every run.
constexpr std::uint64_t zobrist_key(std::uint64_t seed, std::uint64_t index) {
  return rl::derive_seed(seed, index);
}

// N keys as a compile-time table (for games with a fixed board, e.g. tic-tac-toe).
template <std::size_t N>
constexpr std::array<std::uint64_t, N> zobrist_table(std::uint64_t seed) {
  std::array<std::uint64_t, N> keys{};
  for (std::size_t i = 0; i < N; ++i) keys[i] = zobrist_key(seed, i);
  return keys;
}

// n keys at run time (for games whose board size is chosen at run time).
inline std::vector<std::uint64_t> zobrist_keys(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = zobrist_key(seed, i);
  return keys;
}

}  // namespace rl::planning
