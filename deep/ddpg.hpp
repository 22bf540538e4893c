// Deep Deterministic Policy Gradient (Lillicrap et al. 2016, "Continuous control with deep
// reinforcement learning", Algorithm 1; Spinning Up's DDPG pseudo-code): an off-policy
// actor-critic for continuous actions with a deterministic actor μ_θ(s) and a critic Q_φ(s, a).
//
// After each environment step, on a mini-batch B drawn uniformly from the replay:
//   y_j   = r_j + γ (1 − terminated_j) Q_φ′(s′_j, μ_θ′(s′_j))          (paper eq. 5, Alg. 1)
//   L(φ)  = (1/B) Σ_j (Q_φ(s_j, a_j) − y_j)²                           (the critic, eq. 4)
//   J(θ)  = (1/B) Σ_j Q_φ(s_j, μ_θ(s_j)),   ascended by the deterministic policy gradient
//   ∇_θ J = (1/B) Σ_j ∇_a Q_φ(s_j, a)|_{a=μ_θ(s_j)} ∇_θ μ_θ(s_j)       (eq. 6; Silver et al. 2014,
//                                                                       Theorem 1)
//   θ′ ← τ θ + (1 − τ) θ′,  φ′ ← τ φ + (1 − τ) φ′                      (Polyak, Mlp::soft_update)
// Only `terminated` stops the bootstrap; a time limit (Pendulum's 200 steps) still bootstraps.
//
// The chain rule of ∇_θ J is two backward passes: the critic's backward of dL/dQ = −1/B gives
// Mlp::input_gradient(), whose action rows are dL/da; the actor outputs y = tanh(·) and
// a = center + half_range ⊙ y, so dL/dy = half_range ⊙ dL/da goes into the actor's backward.
//
// Behaviour: uniform random actions for the first start_steps steps, then
// a = clip(μ_θ(s) + half_range ⊙ n, low, high) with Gaussian or Ornstein–Uhlenbeck noise n
// (deep/exploration_noise.hpp; OU is reset at every episode start). One update per step once
// update_after steps are stored.
//
// The defaults are small networks for Pendulum-v1: hidden {64, 64}, batch 128, Adam 1e-3 for
// both networks, γ 0.99, τ 0.005, Gaussian noise 0.1 of the half range, 1000 random steps. With
// them (release build, test episodes of the mean action after every 1,000 steps), seeds 1–5
// reached a 100-episode test mean ≥ −200 after 5,000, 6,000, 6,000, 5,000 and 4,000 steps
// (the bar set for it: within 30,000); bench-offpolicy measured ≈3,300 steps/s.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "deep/actor_critic_common.hpp"
#include "deep/continuous_replay.hpp"
#include "deep/control_environment.hpp"
#include "deep/exploration_noise.hpp"
#include "deep/mlp.hpp"
#include "deep/optimizers.hpp"
#include "deep/policy_trainer.hpp"

namespace rl::deep {

enum class NoiseType { gaussian, ornstein_uhlenbeck };

struct DdpgOptions {
  std::string environment = "Pendulum-v1";  // for the constructor without an environment
  std::vector<int> hidden = {64, 64};       // hidden layers (ReLU) of the actor and the critic
  double actor_learning_rate = 1e-3;        // Adam, > 0
  double critic_learning_rate = 1e-3;       // Adam, > 0
  double gamma = 0.99;                      // in [0, 1]
  double tau = 0.005;                       // Polyak, in [0, 1] (0 freezes the targets)
  int batch_size = 128;                     // ≥ 1
  int buffer_size = 100000;                 // ≥ batch_size
  long long start_steps = 1000;             // uniform random actions before this, ≥ 0
  long long update_after = 1000;            // first update once this many stored, ≥ batch_size
  NoiseType noise = NoiseType::gaussian;
  double action_noise = 0.1;         // Gaussian σ, in units of the half range, ≥ 0
  OrnsteinUhlenbeckOptions ou = {};  // with NoiseType::ornstein_uhlenbeck (also in half ranges)
};

// What one update did.
struct DdpgUpdate {
  double critic_loss = std::numeric_limits<double>::quiet_NaN();  // L(φ) before the step
  double actor_loss = std::numeric_limits<double>::quiet_NaN();   // −J(θ) before the step
  double mean_q = std::numeric_limits<double>::quiet_NaN();       // mean Q_φ(s_j, a_j)
  double mean_target = std::numeric_limits<double>::quiet_NaN();  // mean y_j
};

class Ddpg final : public PolicyLearner {
 public:
  // Validates the options (rl::InvalidOption naming the option) and builds the networks from rng;
  // the targets start as copies. The first constructor makes options.environment.
  Ddpg(const DdpgOptions& options, Rng& rng);
  Ddpg(std::unique_ptr<ControlEnvironment> env, const DdpgOptions& options, Rng& rng);

  // ---- PolicyLearner ----
  std::string name() const override { return "DDPG"; }
  TrainingChunk train(long long steps, Rng& rng) override;
  long long steps_done() const override { return steps_; }
  bool continuous_actions() const override { return true; }
  int test_action(std::span<const double> obs, std::span<double> action) override;  // μ_θ(s)

  // ---- acting ----
  // μ_θ(s) scaled to the bounds, into action (D numbers).
  void mean_action(std::span<const double> obs, std::span<double> action) const;
  // The behaviour: clip(μ_θ(s) + half_range ⊙ noise, low, high).
  void explore_action(std::span<const double> obs, Rng& rng, std::span<double> action);

  // ---- learning, on a given batch (train() samples it from the replay) ----
  DdpgUpdate update(const ContinuousReplayBatch& batch);
  // y_j of the formula above with the current target networks.
  void compute_targets(const ContinuousReplayBatch& batch, Eigen::VectorXd& targets);
  // −J(θ) = −(1/B) Σ_j Q_φ(s_j, μ_θ(s_j)) of observations obs (n×B), without any step.
  double actor_loss(const Eigen::MatrixXd& obs);
  // The same, leaving ∇_θ(−J) in actor().gradients() (the deterministic policy gradient).
  double actor_gradient(const Eigen::MatrixXd& obs);
  void update_targets();  // θ′ ← τθ + (1 − τ)θ′, φ′ likewise

  // ---- state ----
  const DdpgOptions& options() const { return options_; }
  const ActionBounds& bounds() const { return bounds_; }
  Mlp& actor() { return actor_; }
  Mlp& critic() { return critic_; }
  Mlp& target_actor() { return target_actor_; }
  Mlp& target_critic() { return target_critic_; }
  const ContinuousReplayBuffer& replay() const { return replay_; }
  ControlEnvironment& environment() { return env_.env(); }
  long long updates() const { return updates_; }
  double q_value(std::span<const double> obs, std::span<const double> action) const;

 private:
  void resize_workspace(int batch);
  // a_j = c + h ⊙ μ_θ(s_j) into actions_ (forward pass of the actor kept for backward()).
  const Eigen::MatrixXd& actor_actions(const Eigen::MatrixXd& obs);

  DdpgOptions options_;
  OffPolicyEnvironment env_;
  ActionBounds bounds_;
  Mlp actor_, critic_, target_actor_, target_critic_;
  Adam actor_optimizer_, critic_optimizer_;
  ContinuousReplayBuffer replay_;
  ContinuousReplayBatch batch_;
  GaussianNoise gaussian_;
  OrnsteinUhlenbeckNoise ou_;
  long long steps_ = 0;
  long long updates_ = 0;
  // Workspaces (sized for the batch).
  Eigen::MatrixXd critic_input_;  // (n + D)×B
  Eigen::MatrixXd actions_;       // D×B
  Eigen::MatrixXd dq_;            // 1×B
  Eigen::MatrixXd dactor_;        // D×B
  Eigen::VectorXd y_;             // B
  mutable PredictBuffer predict_buffer_;
  mutable Eigen::VectorXd single_input_;
  std::vector<double> action_;  // the action of the current step
};

}  // namespace rl::deep
