// First-order optimizers over a network's flat parameter and gradient vectors (deep/mlp.hpp),
// and gradient clipping. Each step() is a few vector lines that follow the cited update rule,
// with t counted from 1 and g the gradient of the loss (minimised).
//
// Typical use:
//   net.forward(x); huber_loss(net.output(), y, grad); net.backward(grad);
//   clip_gradient_norm(net.gradients(), 10.0);
//   adam.step(net);
#pragma once

#include <Eigen/Core>

#include "deep/mlp.hpp"

namespace rl::deep {

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // One update of params from grads (same length as given to the constructor; else
  // rl::InvalidOption).
  virtual void step(Eigen::Ref<Eigen::VectorXd> params,
                    const Eigen::Ref<const Eigen::VectorXd>& grads) = 0;
  void step(Mlp& net) { step(net.parameters(), net.gradients()); }
  // Forget the state (moments, step count), as if newly constructed.
  virtual void reset() = 0;
  // The step size lr of the update rule. set_learning_rate changes it from the next step() on
  // and keeps the state (moments, step count), for a schedule such as a linear decay. lr ≥ 0 and
  // finite (rl::InvalidOption otherwise); at 0 a step leaves the parameters where they are while
  // the moments still follow the gradients.
  virtual double learning_rate() const = 0;
  virtual void set_learning_rate(double learning_rate) = 0;
  long long steps_done() const { return t_; }
  Eigen::Index size() const { return n_; }

 protected:
  explicit Optimizer(Eigen::Index n);
  void check_sizes(Eigen::Index params, Eigen::Index grads) const;
  Eigen::Index n_;
  long long t_ = 0;
};

// SGD with (heavy-ball) momentum, as PyTorch's torch.optim.SGD (Sutskever et al. 2013 form):
//   v ← μ v + g
//   θ ← θ − lr v
// with v_0 = 0; μ = 0 is plain SGD.
struct SgdOptions {
  double learning_rate = 0.01;  // > 0
  double momentum = 0.9;        // in [0, 1)
};
class Sgd final : public Optimizer {
 public:
  Sgd(Eigen::Index num_parameters, SgdOptions options = {});
  void step(Eigen::Ref<Eigen::VectorXd> params,
            const Eigen::Ref<const Eigen::VectorXd>& grads) override;
  using Optimizer::step;
  void reset() override;
  double learning_rate() const override { return options_.learning_rate; }
  void set_learning_rate(double learning_rate) override;
  const SgdOptions& options() const { return options_; }
  const Eigen::VectorXd& velocity() const { return v_; }

 private:
  SgdOptions options_;
  Eigen::VectorXd v_;
};

// RMSProp (Tieleman & Hinton 2012, lecture 6e), as PyTorch's torch.optim.RMSprop:
//   s ← ρ s + (1 − ρ) g²
//   θ ← θ − lr g / (√s + ε)
// centered = true is the variant of Graves (2013, eq. 38–40, without its momentum) that the DQN
// Nature paper used (Mnih et al. 2015: lr 0.00025, ρ 0.95, ε 0.01), with ε inside the root as in
// DeepMind's code (dqn/NeuralQLearner.lua):
//   s ← ρ s + (1 − ρ) g²,   m ← ρ m + (1 − ρ) g
//   θ ← θ − lr g / √(s − m² + ε)
// with s_0 = m_0 = 0.
struct RmsPropOptions {
  double learning_rate = 0.001;  // > 0
  double decay = 0.99;           // ρ in [0, 1)
  double epsilon = 1e-8;         // > 0
  bool centered = false;
};
class RmsProp final : public Optimizer {
 public:
  RmsProp(Eigen::Index num_parameters, RmsPropOptions options = {});
  void step(Eigen::Ref<Eigen::VectorXd> params,
            const Eigen::Ref<const Eigen::VectorXd>& grads) override;
  using Optimizer::step;
  void reset() override;
  double learning_rate() const override { return options_.learning_rate; }
  void set_learning_rate(double learning_rate) override;
  const RmsPropOptions& options() const { return options_; }
  const Eigen::VectorXd& mean_square() const { return s_; }
  const Eigen::VectorXd& mean() const { return m_; }  // centered only (zeros otherwise)

 private:
  RmsPropOptions options_;
  Eigen::VectorXd s_, m_;
};

// Adam (Kingma & Ba 2015, Algorithm 1), with bias correction:
//   m ← β₁ m + (1 − β₁) g
//   v ← β₂ v + (1 − β₂) g²
//   m̂ = m / (1 − β₁ᵗ),  v̂ = v / (1 − β₂ᵗ)
//   θ ← θ − lr m̂ / (√v̂ + ε)
// with m_0 = v_0 = 0.
struct AdamOptions {
  double learning_rate = 0.001;  // > 0
  double beta1 = 0.9;            // in [0, 1)
  double beta2 = 0.999;          // in [0, 1)
  double epsilon = 1e-8;         // > 0
};
class Adam final : public Optimizer {
 public:
  Adam(Eigen::Index num_parameters, AdamOptions options = {});
  void step(Eigen::Ref<Eigen::VectorXd> params,
            const Eigen::Ref<const Eigen::VectorXd>& grads) override;
  using Optimizer::step;
  void reset() override;
  double learning_rate() const override { return options_.learning_rate; }
  void set_learning_rate(double learning_rate) override;
  const AdamOptions& options() const { return options_; }
  const Eigen::VectorXd& first_moment() const { return m_; }
  const Eigen::VectorXd& second_moment() const { return v_; }

 private:
  AdamOptions options_;
  Eigen::VectorXd m_, v_;
  double beta1_power_ = 1.0, beta2_power_ = 1.0;  // β₁ᵗ, β₂ᵗ
};

// Clipping by global norm (Pascanu et al. 2013): if ‖g‖₂ > max_norm, g ← g · max_norm / ‖g‖₂.
// Returns ‖g‖₂ before clipping. max_norm > 0 (rl::InvalidOption otherwise).
double clip_gradient_norm(Eigen::Ref<Eigen::VectorXd> gradients, double max_norm);

}  // namespace rl::deep
