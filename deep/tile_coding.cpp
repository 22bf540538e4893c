#include "deep/tile_coding.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace rl::deep {

TileCoder::TileCoder(std::vector<double> low, std::vector<double> high, TileCoderOptions options)
    : options_(options), low_(std::move(low)), high_(std::move(high)) {
  if (options_.num_tilings < 1 || options_.num_tilings > kMaxTilings) {
    throw InvalidOption("TileCoderOptions.num_tilings = " + std::to_string(options_.num_tilings) +
                        ": must be in [1, " + std::to_string(kMaxTilings) + "]");
  }
  if (options_.tiles_per_dimension < 1 || options_.tiles_per_dimension > 1000) {
    throw InvalidOption("TileCoderOptions.tiles_per_dimension = " +
                        std::to_string(options_.tiles_per_dimension) + ": must be in [1, 1000]");
  }
  if (low_.empty() || low_.size() != high_.size() ||
      low_.size() > static_cast<std::size_t>(kMaxDimensions)) {
    throw InvalidOption("TileCoder: low and high must have the same size, in [1, " +
                        std::to_string(kMaxDimensions) + "] (got " + std::to_string(low_.size()) +
                        " and " + std::to_string(high_.size()) + ")");
  }
  const int n = options_.num_tilings;
  double tiles = 1.0;
  for (std::size_t d = 0; d < low_.size(); ++d) {
    if (!std::isfinite(low_[d]) || !std::isfinite(high_[d]) || !(low_[d] < high_[d])) {
      throw InvalidOption("TileCoder: dimension " + std::to_string(d) + " has bounds [" +
                          std::to_string(low_[d]) + ", " + std::to_string(high_[d]) +
                          "]: need finite low < high");
    }
    const double width = (high_[d] - low_[d]) / options_.tiles_per_dimension;
    scale_.push_back(n / width);
    tiles *= options_.tiles_per_dimension + 1;
  }
  if (tiles * n > 1e7) {
    throw InvalidOption("TileCoder: " + std::to_string(tiles * n) +
                        " features is too many (at most 10^7); use fewer tiles or tilings");
  }
  tiles_per_tiling_ = static_cast<int>(tiles);
  for (int t = 0; t < n; ++t) {
    for (int d = 0; d < dimensions(); ++d) offsets_.push_back((t * displacement(d)) % n);
  }
}

int TileCoder::displacement(int d) const {
  return options_.offsets == TileOffsets::Asymmetric ? 2 * d + 1 : 1;
}

void TileCoder::active_tiles(std::span<const double> x, std::span<int> out) const {
  const int dims = dimensions();
  const int n = options_.num_tilings;
  const int side = options_.tiles_per_dimension + 1;
  if (static_cast<int>(x.size()) != dims || static_cast<int>(out.size()) < n) {
    throw std::invalid_argument("TileCoder::active_tiles: input of size " +
                                std::to_string(x.size()) + " (need " + std::to_string(dims) +
                                "), output of size " + std::to_string(out.size()) + " (need " +
                                std::to_string(n) + ")");
  }
  // q_d = floor(u_d·n): the input in 1/n-tile units, clamped to the box.
  std::array<int, kMaxDimensions> q{};
  const int q_max = options_.tiles_per_dimension * n;
  for (int d = 0; d < dims; ++d) {
    const double u = (x[d] - low_[d]) * scale_[d];
    q[d] = std::clamp(static_cast<int>(std::floor(u)), 0, q_max);
  }
  for (int t = 0; t < n; ++t) {
    int index = 0;
    int stride = 1;
    for (int d = 0; d < dims; ++d) {
      const int offset = offsets_[static_cast<std::size_t>(t * dims + d)];  // t·k_d mod n
      const int coordinate = (q[d] + offset) / n;  // in [0, tiles_per_dimension]
      index += coordinate * stride;
      stride *= side;
    }
    out[t] = t * tiles_per_tiling_ + index;
  }
}

std::vector<int> TileCoder::active_tiles(std::span<const double> x) const {
  std::vector<int> out(static_cast<std::size_t>(options_.num_tilings));
  active_tiles(x, out);
  return out;
}

}  // namespace rl::deep
