#include "deep/optimizers.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"

namespace rl::deep {

namespace {

void require_positive(const char* option, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw_invalid_option(option, fmt::format("{}", v), "a finite number > 0");
  }
}
void require_non_negative(const char* option, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw_invalid_option(option, fmt::format("{}", v), "a finite number >= 0");
  }
}
void require_unit_interval(const char* option, double v) {
  if (!(v >= 0.0 && v < 1.0)) throw_invalid_option(option, fmt::format("{}", v), "[0, 1)");
}

}  // namespace

Optimizer::Optimizer(Eigen::Index n) : n_(n) {
  if (n < 1)
    throw_invalid_option("optimizer: num_parameters", std::to_string(n), "a whole number >= 1");
}

void Optimizer::check_sizes(Eigen::Index params, Eigen::Index grads) const {
  if (params != n_ || grads != n_) {
    throw InvalidOption(fmt::format(
        "optimizer step: {} parameters and {} gradients; the optimizer was built for {}", params,
        grads, n_));
  }
}

// ---- SGD with momentum ----

Sgd::Sgd(Eigen::Index num_parameters, SgdOptions options)
    : Optimizer(num_parameters), options_(options), v_(Eigen::VectorXd::Zero(num_parameters)) {
  require_positive("SgdOptions.learning_rate", options.learning_rate);
  require_unit_interval("SgdOptions.momentum", options.momentum);
}

void Sgd::step(Eigen::Ref<Eigen::VectorXd> params, const Eigen::Ref<const Eigen::VectorXd>& grads) {
  check_sizes(params.size(), grads.size());
  ++t_;
  v_ = options_.momentum * v_ + grads;    // v ← μ v + g
  params -= options_.learning_rate * v_;  // θ ← θ − lr v
}

void Sgd::set_learning_rate(double learning_rate) {
  require_non_negative("Sgd::set_learning_rate", learning_rate);
  options_.learning_rate = learning_rate;
}

void Sgd::reset() {
  v_.setZero();
  t_ = 0;
}

// ---- RMSProp ----

RmsProp::RmsProp(Eigen::Index num_parameters, RmsPropOptions options)
    : Optimizer(num_parameters),
      options_(options),
      s_(Eigen::VectorXd::Zero(num_parameters)),
      m_(Eigen::VectorXd::Zero(num_parameters)) {
  require_positive("RmsPropOptions.learning_rate", options.learning_rate);
  require_unit_interval("RmsPropOptions.decay", options.decay);
  require_positive("RmsPropOptions.epsilon", options.epsilon);
}

void RmsProp::step(Eigen::Ref<Eigen::VectorXd> params,
                   const Eigen::Ref<const Eigen::VectorXd>& grads) {
  check_sizes(params.size(), grads.size());
  ++t_;
  const double rho = options_.decay, lr = options_.learning_rate, eps = options_.epsilon;
  s_ = rho * s_ + (1.0 - rho) * grads.cwiseAbs2();  // s ← ρ s + (1 − ρ) g²
  if (!options_.centered) {
    params.array() -= lr * grads.array() / (s_.array().sqrt() + eps);  // θ ← θ − lr g/(√s + ε)
  } else {
    m_ = rho * m_ + (1.0 - rho) * grads;  // m ← ρ m + (1 − ρ) g
    // θ ← θ − lr g / √(s − m² + ε)   (s ≥ m² by Jensen, up to rounding)
    params.array() -= lr * grads.array() / (s_.array() - m_.array().square() + eps).sqrt();
  }
}

void RmsProp::set_learning_rate(double learning_rate) {
  require_non_negative("RmsProp::set_learning_rate", learning_rate);
  options_.learning_rate = learning_rate;
}

void RmsProp::reset() {
  s_.setZero();
  m_.setZero();
  t_ = 0;
}

// ---- Adam ----

Adam::Adam(Eigen::Index num_parameters, AdamOptions options)
    : Optimizer(num_parameters),
      options_(options),
      m_(Eigen::VectorXd::Zero(num_parameters)),
      v_(Eigen::VectorXd::Zero(num_parameters)) {
  require_positive("AdamOptions.learning_rate", options.learning_rate);
  require_unit_interval("AdamOptions.beta1", options.beta1);
  require_unit_interval("AdamOptions.beta2", options.beta2);
  require_positive("AdamOptions.epsilon", options.epsilon);
}

void Adam::step(Eigen::Ref<Eigen::VectorXd> params,
                const Eigen::Ref<const Eigen::VectorXd>& grads) {
  check_sizes(params.size(), grads.size());
  ++t_;
  const double b1 = options_.beta1, b2 = options_.beta2;
  beta1_power_ *= b1;                             // β₁ᵗ
  beta2_power_ *= b2;                             // β₂ᵗ
  m_ = b1 * m_ + (1.0 - b1) * grads;              // m ← β₁ m + (1 − β₁) g
  v_ = b2 * v_ + (1.0 - b2) * grads.cwiseAbs2();  // v ← β₂ v + (1 − β₂) g²
  // θ ← θ − lr m̂ / (√v̂ + ε), m̂ = m/(1 − β₁ᵗ), v̂ = v/(1 − β₂ᵗ)
  const double c1 = 1.0 / (1.0 - beta1_power_), c2 = 1.0 / (1.0 - beta2_power_);
  params.array() -=
      options_.learning_rate * (c1 * m_.array()) / ((c2 * v_.array()).sqrt() + options_.epsilon);
}

void Adam::set_learning_rate(double learning_rate) {
  require_non_negative("Adam::set_learning_rate", learning_rate);
  options_.learning_rate = learning_rate;
}

void Adam::reset() {
  m_.setZero();
  v_.setZero();
  beta1_power_ = beta2_power_ = 1.0;
  t_ = 0;
}

// ---- clipping ----

double clip_gradient_norm(Eigen::Ref<Eigen::VectorXd> gradients, double max_norm) {
  require_positive("clip_gradient_norm: max_norm", max_norm);
  const double norm = gradients.norm();
  if (norm > max_norm) gradients *= max_norm / norm;  // g ← g · max_norm / ‖g‖
  return norm;
}

}  // namespace rl::deep
