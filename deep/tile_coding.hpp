// Tile coding (Sutton & Barto §9.5.4): a sparse binary feature vector for a continuous input.
//
// The input box [low, high] (one interval per dimension) is covered by num_tilings grids
// ("tilings"), each of tiles_per_dimension tiles of width w_d = (high_d − low_d) /
// tiles_per_dimension per dimension, and each shifted by a different fraction of a tile. An input
// lies in exactly one tile of each tiling, so exactly num_tilings features are 1 and the rest 0.
// Nearby inputs share many tiles (generalization); the offsets make the resolution w/num_tilings
// while each tile stays w wide.
//
// Offsets. Tiling t is shifted by t·k_d·w_d/n (mod w_d) in dimension d, n = num_tilings, with the
// displacement vector k = (1, 3, 5, …) for the ASYMMETRIC offsets that S&B §9.5.4 recommends
// (and Sutton's tiles3 software uses, as in the book's Mountain Car figures 10.1–10.2), or
// k = (1, 1, …) for the UNIFORM offsets of Fig 9.11's left panel (every tiling shifted along the
// diagonal, which gives diagonal artefacts). Concretely, with u_d = (x_d − low_d)/w_d (the input
// in tile widths, clamped to [0, tiles_per_dimension]):
//
//   tile coordinate_d(t) = floor( (floor(u_d·n) + (t·k_d mod n)) / n )  ∈ [0, tiles_per_dimension]
//
// which is tiles3's formula with the offsets reduced mod one tile. The shifted grids need one more
// tile per dimension, so a tiling has (tiles_per_dimension + 1)^D tiles and the feature index is
//   t·(tiles_per_dimension + 1)^D + Σ_d coordinate_d·(tiles_per_dimension + 1)^d.
// No hashing: the index space is small for the 1–4 dimensional inputs used here (Mountain Car
// with 8 tilings of 8×8: 8·81 = 648 features per action; tiles3 with its 4096-entry table gives
// the same partitions up to the offset origin).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace rl::deep {

enum class TileOffsets : std::uint8_t {
  Asymmetric,  // displacement (1, 3, 5, …): S&B §9.5.4, tiles3 (the default)
  Uniform,     // displacement (1, 1, …): every tiling shifted along the diagonal
};

struct TileCoderOptions {
  int num_tilings = 8;          // n, in [1, kMaxTilings]; S&B suggest a power of 2 ≥ 4·D
  int tiles_per_dimension = 8;  // tiles across [low, high] in each dimension, in [1, 1000]
  TileOffsets offsets = TileOffsets::Asymmetric;
};

class TileCoder {
 public:
  static constexpr int kMaxTilings = 64;
  static constexpr int kMaxDimensions = 8;

  // low and high give the box per dimension (finite, low < high). Inputs outside are clamped.
  // Throws rl::InvalidOption for bad options or bounds, or more than 10^7 features.
  TileCoder(std::vector<double> low, std::vector<double> high, TileCoderOptions options = {});

  int dimensions() const { return static_cast<int>(low_.size()); }
  int num_tilings() const { return options_.num_tilings; }
  int tiles_per_tiling() const { return tiles_per_tiling_; }  // (tiles_per_dimension + 1)^D
  int num_features() const { return options_.num_tilings * tiles_per_tiling_; }
  const TileCoderOptions& options() const { return options_; }
  std::span<const double> low() const { return low_; }
  std::span<const double> high() const { return high_; }

  // Writes the active feature of each tiling (out[t] is in tiling t's block) for input x, which
  // must have dimensions() components; out must hold num_tilings() ints. No allocation.
  void active_tiles(std::span<const double> x, std::span<int> out) const;
  // The same, returned as a vector (allocates: for tests and lessons).
  std::vector<int> active_tiles(std::span<const double> x) const;
  // The displacement k_d of dimension d: 2d + 1 (asymmetric) or 1 (uniform).
  int displacement(int d) const;

 private:
  TileCoderOptions options_;
  std::vector<double> low_;
  std::vector<double> high_;
  std::vector<double> scale_;  // n / w_d: input units → 1/n-tile units
  std::vector<int> offsets_;   // offsets_[t·D + d] = t·k_d mod n, tiling t's shift in 1/n tiles
  int tiles_per_tiling_ = 0;
};

}  // namespace rl::deep
