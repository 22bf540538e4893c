// Seeding: independent random streams from one seed.
//
// An experiment with many runs gives run r the generator Rng(derive_seed(seed, r)), so its numbers
// do not depend on how runs are spread over threads.
#pragma once

#include <cstdint>

#include "core/types.hpp"

namespace rl {

// SplitMix64 (Steele, Lea & Flood 2014): one step of the generator's output function.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// The seed of stream `index` derived from `seed`: splitmix64(splitmix64(seed) + index).
// Distinct indices give statistically independent streams.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
  return splitmix64(splitmix64(seed) + index);
}

// A generator for stream `index` of `seed`.
inline Rng make_rng(std::uint64_t seed, std::uint64_t index = 0) {
  return Rng(derive_seed(seed, index));
}

// Uniform double in [0, 1) from 53 random bits: fast and identical on every standard library
// (std::uniform_real_distribution is not specified bit-for-bit across implementations).
inline double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform integer in [0, n) by Lemire's multiply-shift (tiny bias < n / 2^64, irrelevant here).
inline int uniform_int(Rng& rng, int n) {
  __extension__ using Uint128 = unsigned __int128;  // GCC/Clang extension; silences -Wpedantic
  return static_cast<int>((static_cast<Uint128>(rng()) * static_cast<unsigned>(n)) >> 64);
}

}  // namespace rl
