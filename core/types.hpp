// Basic vocabulary shared by every module: states, actions, the random number generator.
#pragma once

#include <cstdint>
#include <random>

namespace rl {

using State = int;
using Action = int;

// xoshiro256** (Blackman & Vigna, "Scrambled linear pseudorandom number generators", 2021):
// 256 bits of state, period 2^256 − 1, passes BigCrush and PractRand; a draw is four xors, two
// shifts, two rotations and two multiplications, about 1 ns here against 5 ns for
// std::mt19937_64, which matters in loops that draw once per environment step. It is a standard
// UniformRandomBitGenerator, so std::shuffle and the std distributions accept it.
class Xoshiro256StarStar {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  // The state is filled by SplitMix64 from the seed, as the authors recommend: any seed,
  // including 0, gives a well-mixed nonzero state.
  explicit Xoshiro256StarStar(std::uint64_t seed = 0) {
    for (std::uint64_t& word : state_) {
      seed += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      word = z ^ (z >> 31);
    }
  }

  result_type operator()() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  friend bool operator==(const Xoshiro256StarStar&, const Xoshiro256StarStar&) = default;

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

// The one random number generator of the toolkit. Always passed by reference, never global.
using Rng = Xoshiro256StarStar;

}  // namespace rl

namespace rl::mdp {
using rl::Action;
using rl::Rng;
using rl::State;
}  // namespace rl::mdp
