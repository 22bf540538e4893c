// Random variates that are the same on every platform: normal, gamma and beta samples built only
// from the raw 64-bit output of rl::Rng. (std::normal_distribution and friends are not specified
// bit for bit, so one seed would give different experiments with libstdc++ and libc++.)
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "core/rng.hpp"
#include "core/types.hpp"

namespace rl::bandits {

namespace detail {

// Tables of the ziggurat of Marsaglia & Tsang (2000) for the normal density f(x) = e^{−x²/2}:
// 128 horizontal layers of equal area v, layer i spanning x in [0, x[i]]. x[1] = r starts the
// tail; x[0] = v / f(r) is the width of the base layer (rectangle plus tail); x[128] = 0.
struct NormalZiggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;
  static constexpr double kV = 9.91256303526217e-3;
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers + 1> f{};  // f(x[i])

  NormalZiggurat() {
    x[0] = kV / std::exp(-0.5 * kR * kR);
    x[1] = kR;
    for (int i = 1; i < kLayers - 1; ++i) {
      x[i + 1] = std::sqrt(-2.0 * std::log(std::exp(-0.5 * x[i] * x[i]) + kV / x[i]));
    }
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
  }
};

inline const NormalZiggurat& normal_ziggurat() {
  static const NormalZiggurat tables;
  return tables;
}

}  // namespace detail

// A standard normal N(0, 1) sample by the ziggurat method: one 64-bit random number picks a layer
// (7 bits), a sign (1 bit) and a position (53 bits); about 98% of samples are accepted at once
// with one multiply and one compare. Rejections evaluate f (the wedges) or sample the tail beyond r
// (Marsaglia 1964). Much faster than Box–Muller or the polar method, which need log and sqrt.
inline double standard_normal(Rng& rng) {
  const detail::NormalZiggurat& z = detail::normal_ziggurat();
  while (true) {
    const std::uint64_t bits = rng();
    const int i = static_cast<int>(bits & 127U);
    const bool negative = (bits & 128U) != 0;
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;  // [0, 1)
    const double x = u * z.x[i];
    if (x < z.x[i + 1]) return negative ? -x : x;  // inside the layer's core rectangle
    if (i == 0) {
      // The tail x > r: x = r + a with density ∝ e^{−r a − a²/2}.
      double a = 0.0;
      double b = 0.0;
      do {
        a = -std::log1p(-uniform01(rng)) / detail::NormalZiggurat::kR;
        b = -std::log1p(-uniform01(rng));
      } while (b + b < a * a);
      const double tail = detail::NormalZiggurat::kR + a;
      return negative ? -tail : tail;
    }
    // The wedge between the core and the curve: accept under f.
    if (z.f[i + 1] + uniform01(rng) * (z.f[i] - z.f[i + 1]) < std::exp(-0.5 * x * x)) {
      return negative ? -x : x;
    }
  }
}

// Gamma(shape, 1) by Marsaglia & Tsang (2000) for shape ≥ 1; for shape < 1 the boost
// Gamma(shape) = Gamma(shape + 1) · U^(1/shape). Requires shape > 0.
inline double sample_gamma(double shape, Rng& rng) {
  if (shape < 1.0) {
    const double u = uniform01(rng);
    return sample_gamma(shape + 1.0, rng) * std::pow(u, 1.0 / shape);
  }
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  while (true) {
    const double x = standard_normal(rng);
    double v = 1.0 + c * x;
    if (v <= 0.0) continue;
    v = v * v * v;
    const double u = uniform01(rng);
    if (u < 1.0 - 0.0331 * (x * x) * (x * x)) return d * v;
    if (std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
  }
}

// Beta(a, b) as X / (X + Y) with X ~ Gamma(a), Y ~ Gamma(b). Requires a, b > 0.
inline double sample_beta(double a, double b, Rng& rng) {
  const double x = sample_gamma(a, rng);
  const double y = sample_gamma(b, rng);
  const double sum = x + y;
  return sum > 0.0 ? x / sum : 0.5;  // both underflowed (only for tiny shapes): the midpoint
}

}  // namespace rl::bandits
