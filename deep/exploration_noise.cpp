#include "deep/exploration_noise.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {
namespace {

int checked_size(const char* who, int size) {
  if (size < 1) throw InvalidOption(fmt::format("{}: size must be >= 1, got {}", who, size));
  return size;
}

}  // namespace

GaussianNoise::GaussianNoise(int size, double sigma)
    : sigma_(sigma), value_(Eigen::VectorXd::Zero(checked_size("GaussianNoise", size))) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
    throw InvalidOption(fmt::format("GaussianNoise: sigma must be finite and >= 0, got {}", sigma));
  }
}

const Eigen::VectorXd& GaussianNoise::sample(Rng& rng) {
  for (Eigen::Index i = 0; i < value_.size(); ++i) value_[i] = sigma_ * standard_normal(rng);
  return value_;
}

OrnsteinUhlenbeckNoise::OrnsteinUhlenbeckNoise(int size, const OrnsteinUhlenbeckOptions& o)
    : options_(o),
      x_(Eigen::VectorXd::Constant(checked_size("OrnsteinUhlenbeckNoise", size), o.x0)) {
  auto fail = [](const std::string& what) {
    throw InvalidOption("OrnsteinUhlenbeckOptions: " + what);
  };
  if (!(o.theta > 0.0) || !std::isfinite(o.theta))
    fail(fmt::format("theta must be finite and > 0, got {}", o.theta));
  if (!(o.sigma >= 0.0) || !std::isfinite(o.sigma))
    fail(fmt::format("sigma must be finite and >= 0, got {}", o.sigma));
  if (!(o.dt > 0.0) || !std::isfinite(o.dt))
    fail(fmt::format("dt must be finite and > 0, got {}", o.dt));
  if (o.theta * o.dt > 1.0)
    fail(fmt::format("theta·dt must be <= 1 (else each step overshoots mu), got {}·{} = {}",
                     o.theta, o.dt, o.theta * o.dt));
  if (!std::isfinite(o.mu)) fail(fmt::format("mu must be finite, got {}", o.mu));
  if (!std::isfinite(o.x0)) fail(fmt::format("x0 must be finite, got {}", o.x0));
}

const Eigen::VectorXd& OrnsteinUhlenbeckNoise::sample(Rng& rng) {
  const OrnsteinUhlenbeckOptions& o = options_;
  const double diffusion = o.sigma * std::sqrt(o.dt);
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    x_[i] += o.theta * (o.mu - x_[i]) * o.dt + diffusion * standard_normal(rng);  // Euler–Maruyama
  }
  return x_;
}

void OrnsteinUhlenbeckNoise::reset() {
  x_.setConstant(options_.x0);
}

double OrnsteinUhlenbeckNoise::stationary_variance() const {
  return options_.sigma * options_.sigma / (2.0 * options_.theta);
}

}  // namespace rl::deep
