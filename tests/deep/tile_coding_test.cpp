// Tile coding: active tiles for hand-computed points, agreement with the partitions of Sutton's
// tiles3 formula, clamping, uniform offsets, generalization, option checks.
#include "deep/tile_coding.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

TEST(TileCoder, OneDimensionByHand) {
  // [0, 1], 4 tiles of width 0.25, 2 tilings: tiling 1 is shifted by half a tile, so its
  // boundaries are at 0.125, 0.375, … Each tiling has 5 tiles (indices 0–4 and 5–9).
  TileCoder coder({0.0}, {1.0}, {.num_tilings = 2, .tiles_per_dimension = 4});
  EXPECT_EQ(coder.num_features(), 10);
  EXPECT_EQ(coder.tiles_per_tiling(), 5);
  // x = 0.3: u·n = 0.3/0.25·2 = 2.4 → q = 2; tiling 0: (2+0)/2 = 1; tiling 1: (2+1)/2 = 1.
  EXPECT_EQ(coder.active_tiles(std::vector<double>{0.3}), (std::vector<int>{1, 6}));
  // x = 0.4: q = 3; tiling 0: 3/2 = 1 (same tile as 0.3); tiling 1: 4/2 = 2 (past 0.375).
  EXPECT_EQ(coder.active_tiles(std::vector<double>{0.4}), (std::vector<int>{1, 7}));
  // x = 0.1: q = 0 → tile 0 of tiling 0; (0+1)/2 = 0 → tile 0 of tiling 1.
  EXPECT_EQ(coder.active_tiles(std::vector<double>{0.1}), (std::vector<int>{0, 5}));
  // x = 1.0 (the top edge): q = 8 → 4 and (8+1)/2 = 4: the extra tile of each tiling.
  EXPECT_EQ(coder.active_tiles(std::vector<double>{1.0}), (std::vector<int>{4, 9}));
  // Outside the box the input is clamped.
  EXPECT_EQ(coder.active_tiles(std::vector<double>{7.0}), (std::vector<int>{4, 9}));
  EXPECT_EQ(coder.active_tiles(std::vector<double>{-3.0}), (std::vector<int>{0, 5}));
}

TEST(TileCoder, MountainCarPointByHand) {
  // The book's Mountain Car coder: 8 tilings of 8×8 over [−1.2, 0.6] × [−0.07, 0.07], 9×9 = 81
  // tiles per tiling. (x, v) = (−0.5, 0.01): q0 = floor(0.7/0.225·8) = floor(24.9) = 24,
  // q1 = floor(0.08/0.0175·8) = floor(36.6) = 36. Tiling t: c0 = (24 + t mod 8)/8 = 3 for all t,
  // c1 = (36 + 3t mod 8)/8 = 4, 4, 5, 4, 5, 5, 4, 5; index t·81 + c0 + 9·c1.
  TileCoder coder({-1.2, -0.07}, {0.6, 0.07});
  EXPECT_EQ(coder.num_features(), 648);
  const std::vector<int> want = {39,       81 + 39,  162 + 48, 243 + 39,
                                 324 + 48, 405 + 48, 486 + 39, 567 + 48};
  EXPECT_EQ(coder.active_tiles(std::vector<double>{-0.5, 0.01}), want);
  EXPECT_EQ(coder.displacement(0), 1);
  EXPECT_EQ(coder.displacement(1), 3);
  // With uniform offsets tiling 3 is shifted by 3/8 in both dimensions: c1 = (36 + 3)/8 = 4.
  TileCoder uniform({-1.2, -0.07}, {0.6, 0.07}, {.offsets = TileOffsets::Uniform});
  EXPECT_EQ(uniform.displacement(1), 1);
  const std::vector<int> u = uniform.active_tiles(std::vector<double>{-0.5, 0.01});
  // c1(t) = (36 + t)/8 = 4 for t ≤ 3, 5 for t ≥ 4.
  for (int t = 0; t < 8; ++t) EXPECT_EQ(u[t], t * 81 + 3 + 9 * (t < 4 ? 4 : 5)) << t;
}

TEST(TileCoder, SamePartitionsAsTiles3) {
  // Sutton's tiles3 (no hashing) puts x in tiling t's cell ((q_d + t·(2d+1)) // n)_d. Ours
  // reduces the offsets mod n, which renames cells but must give the same partition: two inputs
  // share a tile of tiling t in one coder iff they do in the other.
  const int n = 8, tiles = 6;
  TileCoder coder({0.0, -1.0, 2.0}, {1.0, 1.0, 5.0},
                  {.num_tilings = n, .tiles_per_dimension = tiles});
  const double low[] = {0.0, -1.0, 2.0}, high[] = {1.0, 1.0, 5.0};
  auto tiles3 = [&](const std::vector<double>& x, int t) {
    std::vector<int> cell;
    for (int d = 0; d < 3; ++d) {
      const int q = static_cast<int>(std::floor((x[d] - low[d]) / (high[d] - low[d]) * tiles * n));
      cell.push_back((q + t * (2 * d + 1)) / n);
    }
    return cell;
  };
  Rng rng = make_rng(11);
  for (int k = 0; k < 3000; ++k) {
    std::vector<double> a(3), b(3);
    for (int d = 0; d < 3; ++d) {
      a[d] = low[d] + (high[d] - low[d]) * uniform01(rng);
      // b near a, so that shared tiles are common
      b[d] = std::clamp(a[d] + (high[d] - low[d]) * 0.2 * (uniform01(rng) - 0.5), low[d],
                        high[d] - 1e-12);
    }
    const std::vector<int> ta = coder.active_tiles(a), tb = coder.active_tiles(b);
    for (int t = 0; t < n; ++t) {
      ASSERT_EQ(ta[t] == tb[t], tiles3(a, t) == tiles3(b, t)) << k << " " << t;
      ASSERT_GE(ta[t], t * coder.tiles_per_tiling());
      ASSERT_LT(ta[t], (t + 1) * coder.tiles_per_tiling());
    }
  }
}

TEST(TileCoder, NearbyInputsShareMoreTiles) {
  // 1-D, tile width 0.1, 8 tilings: inputs d apart share about 8·(1 − d/0.1) tiles.
  TileCoder coder({0.0}, {1.0}, {.num_tilings = 8, .tiles_per_dimension = 10});
  auto shared = [&](double x, double y) {
    const std::vector<int> a = coder.active_tiles(std::vector<double>{x});
    const std::vector<int> b = coder.active_tiles(std::vector<double>{y});
    int n = 0;
    for (int t = 0; t < 8; ++t) n += a[t] == b[t] ? 1 : 0;
    return n;
  };
  EXPECT_EQ(shared(0.5, 0.5), 8);
  EXPECT_EQ(shared(0.5001, 0.5126), 7);  // 1/8 of a tile apart
  EXPECT_EQ(shared(0.5001, 0.5501), 4);  // half a tile
  EXPECT_EQ(shared(0.5001, 0.6001), 0);  // a whole tile
}

TEST(TileCoder, RejectsBadOptions) {
  EXPECT_THROW(TileCoder({0.0}, {1.0}, {.num_tilings = 0}), InvalidOption);
  EXPECT_THROW(TileCoder({0.0}, {1.0}, {.num_tilings = 65}), InvalidOption);
  EXPECT_THROW(TileCoder({0.0}, {1.0}, {.tiles_per_dimension = 0}), InvalidOption);
  EXPECT_THROW(TileCoder({1.0}, {1.0}), InvalidOption);
  EXPECT_THROW(TileCoder({0.0, 0.0}, {1.0}), InvalidOption);
  EXPECT_THROW(TileCoder({}, {}), InvalidOption);
  EXPECT_THROW(TileCoder({0.0}, {INFINITY}), InvalidOption);
  EXPECT_THROW(TileCoder(std::vector<double>(6, 0.0), std::vector<double>(6, 1.0),
                         {.num_tilings = 64, .tiles_per_dimension = 20}),
               InvalidOption);  // 64·21^6 features
  TileCoder coder({0.0}, {1.0});
  std::vector<int> out(8);
  const double two[] = {0.1, 0.2};
  EXPECT_THROW(coder.active_tiles(two, out), std::invalid_argument);
}

}  // namespace
}  // namespace rl::deep
