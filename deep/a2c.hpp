// Advantage actor-critic, A2C: the synchronous variant of A3C (Mnih et al. 2016, "Asynchronous
// methods for deep reinforcement learning", Algorithm S3; lecture-deep-rl-part2, "Advantage
// Actor-Critic"). K environments are stepped together for n steps with the current policy; the
// n·K transitions give advantages Â_j, and one gradient step is taken on
//
//   L(θ, φ) = −(1/N) Σ_j Â_j log π_θ(a_j|s_j)                 policy loss (the policy gradient
//             + c_v (1/N) Σ_j (V_φ(s_j) − R_j)²                theorem, S&B eq. 13.8 with a
//             − c_e (1/N) Σ_j H(π_θ(·|s_j))                    baseline), value loss, entropy
//
// with N = n·K, Â_j = R_j − V_φ(s_j) and R_j the targets of GAE(γ, λ) (deep/rollout.hpp). With
// λ = 1 (the default), R_t = Σ_{l<n−t} γ^l r_{t+l} + γ^{n−t} V(s_n) inside an episode: the
// paper's n-step returns, each step bootstrapping from the state after the rollout. n = 1 is the
// lecture's one-step version (R = r + γ V(s′)).
//
// The policy π_θ (deep/stochastic_policy.hpp) and the critic V_φ are separate tanh networks. With
// one optimizer (the default) the sum above is minimised as one model: the gradients of both are
// clipped together to max_grad_norm and stepped with the same learning rate. With
// separate_optimizers the actor minimises the policy and entropy terms at learning_rate and the
// critic the value loss alone at value_learning_rate, each clipped on its own.
//
// Defaults (tuned for CartPole-v1; those of Stable-Baselines3's A2C): 8 environments × 5 steps,
// γ = 0.99, λ = 1, RMSProp (lr 7e-4, ρ 0.99, ε 1e-5), c_v = 0.5, c_e = 0, max gradient norm 0.5,
// 64-64 tanh networks, the policy's last layer scaled by 0.01. Measured (release build,
// train_policy with 10,000 steps per epoch and 100 greedy test episodes, seeds 1–5): the test
// mean first reached ≥ 475 after 100k, 120k, 20k, 10k and 50k steps (target: ≤ 500k for 4 of 5),
// at ≈ 80,000–130,000 training steps per second.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deep/mlp.hpp"
#include "deep/optimizers.hpp"
#include "deep/policy_trainer.hpp"
#include "deep/rollout.hpp"
#include "deep/stochastic_policy.hpp"

namespace rl::deep {

enum class A2cOptimizer { rmsprop, adam };

struct A2cOptions {
  std::string environment = "CartPole-v1";   // an id of make_control_environment
  bool continuous_actions = false;           // Gaussian policy with step_continuous (Pendulum)
  int num_envs = 8;                          // K ≥ 1
  int num_steps = 5;                         // n ≥ 1 synchronous steps per update
  std::vector<int> hidden_sizes = {64, 64};  // of both networks, each ≥ 1
  Activation hidden = Activation::tanh;
  double gamma = 0.99;      // in [0, 1]
  double gae_lambda = 1.0;  // in [0, 1]; 1: n-step returns
  A2cOptimizer optimizer = A2cOptimizer::rmsprop;
  double learning_rate = 7e-4;        // > 0
  double rmsprop_decay = 0.99;        // ρ in [0, 1)
  double optimizer_epsilon = 1e-5;    // RMSProp's or Adam's ε, > 0
  double value_coefficient = 0.5;     // c_v ≥ 0
  double entropy_coefficient = 0.0;   // c_e ≥ 0
  double max_grad_norm = 0.5;         // > 0, or 0: no clipping
  bool normalize_advantages = false;  // (Â − mean) / std over the rollout
  bool separate_optimizers = false;
  double value_learning_rate = 7e-4;  // > 0, with separate_optimizers
  double initial_log_std = 0.0;       // continuous: in [−20, 2]
  double policy_output_scale = 0.01;  // in (0, 1], see StochasticPolicyOptions
};

// What one update did.
struct A2cLoss {
  double policy_loss = 0.0;  // −(1/N) Σ Â_j log π(a_j|s_j)
  double value_loss = 0.0;   // (1/N) Σ (V(s_j) − R_j)²
  double entropy = 0.0;      // (1/N) Σ H_j
  double total = 0.0;        // policy_loss + c_v value_loss − c_e entropy
  double grad_norm = 0.0;  // ‖∇L‖₂ before clipping (of the actor, with separate optimizers)
};

class A2c final : public PolicyLearner {
 public:
  // Validates the options (rl::InvalidOption naming the option and its range), makes the K
  // environments and initialises both networks from rng.
  A2c(const A2cOptions& options, Rng& rng);

  // ---- PolicyLearner ----
  std::string name() const override { return "A2C"; }
  // Runs ⌈steps / K⌉ synchronous steps, updating every time the rollout fills.
  TrainingChunk train(long long steps, Rng& rng) override;
  long long steps_done() const override { return collector_.sync_steps_done() * options_.num_envs; }
  bool continuous_actions() const override { return options_.continuous_actions; }
  int test_action(std::span<const double> obs, std::span<double> action) override {
    return policy_.test_action(obs, action);
  }

  // ---- the update, in two parts a test can call ----
  // The loss of a batch and its gradients, left in policy().network().gradients(),
  // policy().log_std_gradient() and value().gradients() (not clipped, not stepped). With
  // separate_optimizers the critic's gradient is that of the value loss alone (no c_v).
  A2cLoss loss_and_gradients(const OnPolicyBatch& batch);
  // loss_and_gradients, gradient clipping and one optimizer step.
  A2cLoss update(const OnPolicyBatch& batch);

  StochasticPolicy& policy() { return policy_; }
  const StochasticPolicy& policy() const { return policy_; }
  Mlp& value() { return value_; }
  const Mlp& value() const { return value_; }
  RolloutCollector& collector() { return collector_; }
  const A2cOptions& options() const { return options_; }
  long long updates() const { return updates_; }

 private:
  A2cOptions options_;
  RolloutCollector collector_;
  StochasticPolicy policy_;
  Mlp value_;
  std::unique_ptr<Optimizer> policy_optimizer_, log_std_optimizer_, value_optimizer_;
  long long updates_ = 0;
  // Workspaces (N = n·K entries).
  Eigen::VectorXd log_prob_weights_, entropy_weights_;
  Eigen::MatrixXd value_gradient_;  // 1×N, dL/dV
  std::vector<double> normalized_;  // advantages being normalised
};

}  // namespace rl::deep
