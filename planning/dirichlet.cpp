#include "planning/dirichlet.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::planning {

double sample_normal(Rng& rng) {
  const double u1 = 1.0 - rl::uniform01(rng);  // in (0, 1]
  const double u2 = rl::uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double sample_gamma(double shape, Rng& rng) {
  if (!(shape > 0.0)) {
    throw InvalidOption(fmt::format("gamma shape = {}: allowed > 0", shape));
  }
  if (shape < 1.0) {
    const double u = 1.0 - rl::uniform01(rng);
    return sample_gamma(shape + 1.0, rng) * std::pow(u, 1.0 / shape);
  }
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  while (true) {
    double x = 0.0;
    double v = 0.0;
    do {
      x = sample_normal(rng);
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = 1.0 - rl::uniform01(rng);
    if (std::log(u) < 0.5 * x * x + d - d * v + d * std::log(v)) return d * v;
  }
}

std::vector<double> sample_dirichlet(int n, double alpha, Rng& rng) {
  std::vector<double> eta(static_cast<std::size_t>(n));
  double total = 0.0;
  for (double& e : eta) {
    e = sample_gamma(alpha, rng);
    total += e;
  }
  for (double& e : eta) e = total > 0.0 ? e / total : 1.0 / n;
  return eta;
}

void add_dirichlet_noise(std::span<double> priors, double alpha, double epsilon, Rng& rng) {
  if (!(alpha > 0.0)) {
    throw InvalidOption(fmt::format("dirichlet_alpha = {}: allowed > 0", alpha));
  }
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) {
    throw InvalidOption(fmt::format("dirichlet_epsilon = {}: allowed 0 .. 1", epsilon));
  }
  const std::vector<double> eta = sample_dirichlet(static_cast<int>(priors.size()), alpha, rng);
  for (std::size_t i = 0; i < priors.size(); ++i) {
    priors[i] = (1.0 - epsilon) * priors[i] + epsilon * eta[i];
  }
}

}  // namespace rl::planning
