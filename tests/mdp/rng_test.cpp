// Seeding: SplitMix64 reference values, and streams that do not depend on the thread count.
#include "core/rng.hpp"

#include <cstdint>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace rl {
namespace {

// Reference values from an independent Python implementation of SplitMix64:
//   M = 2**64 - 1
//   def sm(x):
//       x = (x + 0x9E3779B97F4A7C15) & M
//       x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & M
//       x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & M
//       return x ^ (x >> 31)
//   derive(seed, i) = sm((sm(seed) + i) & M)
// (sm(0) = 0xe220a8397b1dcdaf is also the first output of Vigna's splitmix64.c seeded with 0.)
TEST(Rng, SplitMix64ReferenceValues) {
  static_assert(splitmix64(0) == 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(42), 0xbdd732262feb6e95ULL);
  EXPECT_EQ(derive_seed(0, 0), 0xa706dd2f4d197e6fULL);
  EXPECT_EQ(derive_seed(0, 1), 0x2a98f501af37e97fULL);
  EXPECT_EQ(derive_seed(42, 0), 0x57e1faba65107204ULL);
  EXPECT_EQ(derive_seed(42, 7), 0xfe2f108189f83df6ULL);
  EXPECT_EQ(derive_seed(0xFFFFFFFFFFFFFFFFULL, 3), 0x02e9f42f99dc9983ULL);  // wraps around
}

// rl::Rng is xoshiro256** with its state filled by four SplitMix64 outputs. Reference values from
// an independent Python transcription of Vigna's xoshiro256starstar.c and splitmix64.c:
//   def next(s):
//       r = rotl(s[1] * 5, 7) * 9;  t = s[1] << 17
//       s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45)
//       return r                    (all mod 2^64)
// The state {1, 2, 3, 4} gives 11520, 0, 1509978240 (the generator's published first outputs);
// here the seed goes through SplitMix64 first, as the authors recommend.
TEST(Rng, IsXoshiro256StarStarSeededBySplitMix64) {
  Rng zero(0);
  EXPECT_EQ(zero(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero(), 0x1a5f849d4933e6e0ULL);
  Rng answer(42);
  EXPECT_EQ(answer(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(answer(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(answer(), 0xae17533239e499a1ULL);
  static_assert(Rng::min() == 0 && Rng::max() == ~std::uint64_t{0});
}

TEST(Rng, MakeRngSeedsWithDeriveSeed) {
  Rng a = make_rng(42, 7);
  Rng b(derive_seed(42, 7));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
  Rng c = make_rng(42);  // index 0 by default
  Rng d(derive_seed(42, 0));
  EXPECT_EQ(c(), d());
}

TEST(Rng, Uniform01UsesTheTop53Bits) {
  Rng a = make_rng(3);
  Rng b = make_rng(3);
  for (int i = 0; i < 1000; ++i) {
    const double u = uniform01(a);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_EQ(u, static_cast<double>(b() >> 11) / 9007199254740992.0);  // 2^53
  }
}

TEST(Rng, UniformIntCoversTheRangeEvenly) {
  Rng rng = make_rng(8);
  constexpr int kN = 6;
  constexpr int kDraws = 60000;
  std::vector<int> count(kN, 0);
  for (int i = 0; i < kDraws; ++i) {
    const int k = uniform_int(rng, kN);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, kN);
    ++count[static_cast<std::size_t>(k)];
  }
  // Each count is Binomial(60000, 1/6): mean 10000, sd sqrt(60000·(1/6)(5/6)) ≈ 91.3; 4 sd ≈ 365.
  for (int c : count) EXPECT_NEAR(c, kDraws / kN, 365);
}

// The first numbers of stream `index`: what run `index` of an experiment would see.
std::vector<std::uint64_t> stream(std::uint64_t seed, int index, int length) {
  Rng rng = make_rng(seed, static_cast<std::uint64_t>(index));
  std::vector<std::uint64_t> out(static_cast<std::size_t>(length));
  for (auto& x : out) x = rng();
  return out;
}

// Computes `runs` streams on `threads` threads; thread t takes runs t, t + threads, ... in
// reverse order, so the order of computation differs from the sequential one.
std::vector<std::vector<std::uint64_t>> streams_on_threads(std::uint64_t seed, int runs,
                                                           int threads, int length) {
  std::vector<std::vector<std::uint64_t>> out(static_cast<std::size_t>(runs));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      int last = t;
      while (last + threads < runs) last += threads;
      for (int r = last; r >= 0; r -= threads)
        out[static_cast<std::size_t>(r)] = stream(seed, r, length);
    });
  }
  for (auto& th : pool) th.join();
  return out;
}

TEST(Rng, StreamsDoNotDependOnTheThreadCount) {
  constexpr std::uint64_t kSeed = 2024;
  constexpr int kRuns = 16;
  constexpr int kLength = 1000;
  std::vector<std::vector<std::uint64_t>> sequential;
  for (int r = 0; r < kRuns; ++r) sequential.push_back(stream(kSeed, r, kLength));
  EXPECT_EQ(streams_on_threads(kSeed, kRuns, 2, kLength), sequential);
  EXPECT_EQ(streams_on_threads(kSeed, kRuns, 4, kLength), sequential);
  // Different runs do get different streams.
  for (int r = 1; r < kRuns; ++r) EXPECT_NE(sequential[static_cast<std::size_t>(r)], sequential[0]);
}

}  // namespace
}  // namespace rl
