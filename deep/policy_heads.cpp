#include "deep/policy_heads.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/losses.hpp"

namespace rl::deep {

namespace {

using ConstRef = Eigen::Ref<const Eigen::MatrixXd>;

bool legal(const Eigen::MatrixXd* mask, Eigen::Index i, Eigen::Index j) {
  return mask == nullptr || (*mask)(i, j) != 0.0;
}

// Shapes, an empty batch and non-finite unmasked logits (log_softmax checks "all masked").
void check_logits(const char* fn, const ConstRef& logits, const Eigen::MatrixXd* mask) {
  if (logits.rows() < 1 || logits.cols() < 1) {
    throw InvalidOption(
        fmt::format("{}: the logits matrix is empty ({}×{})", fn, logits.rows(), logits.cols()));
  }
  if (mask != nullptr && (mask->rows() != logits.rows() || mask->cols() != logits.cols())) {
    throw InvalidOption(fmt::format("{}: mask is {}×{}, the logits {}×{}", fn, mask->rows(),
                                    mask->cols(), logits.rows(), logits.cols()));
  }
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      if (legal(mask, i, j) && !std::isfinite(logits(i, j))) {
        throw InvalidOption(
            fmt::format("{}: logit ({}, {}) is {}, must be finite", fn, i, j, logits(i, j)));
      }
    }
  }
}

void check_actions(const char* fn, const ConstRef& logits, const std::vector<Action>& actions,
                   const Eigen::MatrixXd* mask) {
  if (static_cast<Eigen::Index>(actions.size()) != logits.cols()) {
    throw InvalidOption(
        fmt::format("{}: {} actions for a batch of {} columns", fn, actions.size(), logits.cols()));
  }
  for (std::size_t j = 0; j < actions.size(); ++j) {
    const Action a = actions[j];
    if (a < 0 || a >= logits.rows()) {
      throw InvalidOption(
          fmt::format("{}: action {} of column {} is outside [0, {})", fn, a, j, logits.rows()));
    }
    if (!legal(mask, a, static_cast<Eigen::Index>(j))) {
      throw InvalidOption(fmt::format("{}: action {} of column {} is masked", fn, a, j));
    }
  }
}

void check_finite(const char* fn, const char* name, const ConstRef& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        throw InvalidOption(
            fmt::format("{}: {} ({}, {}) is {}, must be finite", fn, name, i, j, m(i, j)));
      }
    }
  }
}

void check_gaussian(const char* fn, const ConstRef& mean, const ConstRef& log_std) {
  if (mean.rows() < 1 || mean.cols() < 1) {
    throw InvalidOption(
        fmt::format("{}: the mean matrix is empty ({}×{})", fn, mean.rows(), mean.cols()));
  }
  if (log_std.rows() != mean.rows() || log_std.cols() != mean.cols()) {
    throw InvalidOption(fmt::format("{}: log_std is {}×{}, the mean {}×{}", fn, log_std.rows(),
                                    log_std.cols(), mean.rows(), mean.cols()));
  }
  check_finite(fn, "mean", mean);
  check_finite(fn, "log_std", log_std);
}

void check_raw(const char* fn, const ConstRef& mean, const ConstRef& raw) {
  if (raw.rows() != mean.rows() || raw.cols() != mean.cols()) {
    throw InvalidOption(fmt::format("{}: the actions are {}×{}, the mean {}×{}", fn, raw.rows(),
                                    raw.cols(), mean.rows(), mean.cols()));
  }
  check_finite(fn, "action", raw);
}

// softplus(x) = log(1 + eˣ), stable for large |x|: max(x, 0) + log1p(e^{−|x|}).
double softplus(double x) {
  return std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x)));
}

// log(1 − tanh²(u)) = 2 (log 2 − u − softplus(−2u)) (see the header).
double log_one_minus_tanh_squared(double u) {
  return 2.0 * (std::numbers::ln2 - u - softplus(-2.0 * u));
}

// ½ log 2π
constexpr double kHalfLog2Pi = 0.91893853320467274178;

}  // namespace

// ---------------------------------- categorical ----------------------------------------

Eigen::MatrixXd categorical_log_probs(const ConstRef& logits, const Eigen::MatrixXd* mask) {
  check_logits("categorical_log_probs", logits, mask);
  Eigen::MatrixXd log_probs;
  log_softmax(logits, log_probs, mask);  // y_ij = z_ij − log Σ_k exp z_kj (−∞ where masked)
  return log_probs;
}

Eigen::VectorXd categorical_log_prob(const ConstRef& logits, const std::vector<Action>& actions,
                                     const Eigen::MatrixXd* mask) {
  check_logits("categorical_log_prob", logits, mask);
  check_actions("categorical_log_prob", logits, actions, mask);
  const Eigen::MatrixXd log_probs = categorical_log_probs(logits, mask);
  Eigen::VectorXd out(logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    out[j] = log_probs(actions[static_cast<std::size_t>(j)], j);  // log π(a_j | s_j)
  }
  return out;
}

Eigen::MatrixXd categorical_log_prob_gradient(const ConstRef& logits,
                                              const std::vector<Action>& actions,
                                              const Eigen::MatrixXd* mask) {
  check_logits("categorical_log_prob_gradient", logits, mask);
  check_actions("categorical_log_prob_gradient", logits, actions, mask);
  const Eigen::MatrixXd log_probs = categorical_log_probs(logits, mask);
  Eigen::MatrixXd grad(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const Action a = actions[static_cast<std::size_t>(j)];
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      // ∂ log π_a / ∂z_i = 1[i = a] − π_i
      grad(i, j) = legal(mask, i, j) ? (i == a ? 1.0 : 0.0) - std::exp(log_probs(i, j)) : 0.0;
    }
  }
  return grad;
}

Eigen::VectorXd categorical_entropy(const ConstRef& logits, const Eigen::MatrixXd* mask) {
  check_logits("categorical_entropy", logits, mask);
  const Eigen::MatrixXd log_probs = categorical_log_probs(logits, mask);
  Eigen::VectorXd h = Eigen::VectorXd::Zero(logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      if (!legal(mask, i, j)) continue;  // π = 0: the term 0 · log 0 counts 0
      const double p = std::exp(log_probs(i, j));
      if (p > 0.0) h[j] -= p * log_probs(i, j);  // −π log π
    }
  }
  return h;
}

Eigen::MatrixXd categorical_entropy_gradient(const ConstRef& logits, const Eigen::MatrixXd* mask) {
  check_logits("categorical_entropy_gradient", logits, mask);
  const Eigen::MatrixXd log_probs = categorical_log_probs(logits, mask);
  const Eigen::VectorXd h = categorical_entropy(logits, mask);
  Eigen::MatrixXd grad(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      // ∂H/∂z_i = −π_i (log π_i + H)
      grad(i, j) = legal(mask, i, j) ? -std::exp(log_probs(i, j)) * (log_probs(i, j) + h[j]) : 0.0;
    }
  }
  return grad;
}

std::vector<Action> categorical_sample(const ConstRef& logits, Rng& rng,
                                       const Eigen::MatrixXd* mask) {
  check_logits("categorical_sample", logits, mask);
  const Eigen::MatrixXd log_probs = categorical_log_probs(logits, mask);
  std::vector<Action> actions(static_cast<std::size_t>(logits.cols()));
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const double u = uniform01(rng);
    double cumulative = 0.0;
    Action chosen = -1;
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      if (!legal(mask, i, j)) continue;
      chosen = static_cast<Action>(i);  // the last legal action, if rounding leaves u above
      cumulative += std::exp(log_probs(i, j));
      if (u < cumulative) break;  // the smallest i with u < F(i)
    }
    actions[static_cast<std::size_t>(j)] = chosen;
  }
  return actions;
}

// ------------------------------------ Gaussian -----------------------------------------

double standard_normal(Rng& rng) {
  const double u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  // Box–Muller: if U1, U2 ~ U(0, 1], then √(−2 log U1) cos(2π U2) ~ N(0, 1).
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

GaussianSample gaussian_sample(const ConstRef& mean, const ConstRef& log_std, Rng& rng,
                               Squash squash) {
  check_gaussian("gaussian_sample", mean, log_std);
  GaussianSample s;
  s.raw.resize(mean.rows(), mean.cols());
  for (Eigen::Index j = 0; j < mean.cols(); ++j) {
    for (Eigen::Index i = 0; i < mean.rows(); ++i) {
      s.raw(i, j) = mean(i, j) + std::exp(log_std(i, j)) * standard_normal(rng);  // u = μ + σ ε
    }
  }
  s.action = squash == Squash::tanh ? Eigen::MatrixXd(s.raw.array().tanh()) : s.raw;
  s.log_prob = gaussian_log_prob(mean, log_std, s.raw, squash);
  return s;
}

Eigen::VectorXd gaussian_log_prob(const ConstRef& mean, const ConstRef& log_std,
                                  const ConstRef& raw, Squash squash) {
  check_gaussian("gaussian_log_prob", mean, log_std);
  check_raw("gaussian_log_prob", mean, raw);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(mean.cols());
  for (Eigen::Index j = 0; j < mean.cols(); ++j) {
    for (Eigen::Index i = 0; i < mean.rows(); ++i) {
      const double z = (raw(i, j) - mean(i, j)) * std::exp(-log_std(i, j));  // z = (u − μ)/σ
      out[j] += -0.5 * z * z - log_std(i, j) - kHalfLog2Pi;  // log N(u_i; μ_i, σ_i)
      // change of variables a = tanh(u): − log |da/du| = − log(1 − tanh² u)
      if (squash == Squash::tanh) out[j] -= log_one_minus_tanh_squared(raw(i, j));
    }
  }
  return out;
}

GaussianGradient gaussian_log_prob_gradient(const ConstRef& mean, const ConstRef& log_std,
                                            const ConstRef& raw) {
  check_gaussian("gaussian_log_prob_gradient", mean, log_std);
  check_raw("gaussian_log_prob_gradient", mean, raw);
  GaussianGradient g;
  g.mean.resize(mean.rows(), mean.cols());
  g.log_std.resize(mean.rows(), mean.cols());
  for (Eigen::Index j = 0; j < mean.cols(); ++j) {
    for (Eigen::Index i = 0; i < mean.rows(); ++i) {
      const double inv_sigma = std::exp(-log_std(i, j));
      const double z = (raw(i, j) - mean(i, j)) * inv_sigma;
      g.mean(i, j) = z * inv_sigma;  // ∂/∂μ (−½ z²) = z/σ
      g.log_std(i, j) = z * z - 1.0;  // ∂/∂log σ (−½ z² − log σ), z = (u − μ) e^{−log σ}
    }
  }
  return g;
}

Eigen::VectorXd gaussian_entropy(const ConstRef& log_std) {
  if (log_std.rows() < 1 || log_std.cols() < 1) {
    throw InvalidOption(fmt::format("gaussian_entropy: the log_std matrix is empty ({}×{})",
                                    log_std.rows(), log_std.cols()));
  }
  check_finite("gaussian_entropy", "log_std", log_std);
  // ½ log(2πe) = ½ log 2π + ½ per dimension
  const double per_dim = kHalfLog2Pi + 0.5;
  return (log_std.colwise().sum().array() + per_dim * static_cast<double>(log_std.rows()))
      .transpose()
      .matrix();
}

}  // namespace rl::deep
