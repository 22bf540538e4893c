// Soft Actor-Critic (Haarnoja et al. 2018, "Soft actor-critic: off-policy maximum entropy deep RL
// with a stochastic actor", and "Soft actor-critic algorithms and applications" (SAC-v2) for the
// automatic temperature; Spinning Up's SAC pseudo-code): maximise E[Σ r + α H(π(·|s))].
//
// Actor: a tanh-squashed diagonal Gaussian (deep/policy_heads.hpp, Squash::tanh). The network
// {n, hidden…, 2D} outputs μ (rows [0, D)) and log σ (rows [D, 2D), clamped to
// [log_std_min, log_std_max]); actions are reparameterised (SAC-v2 §4.2):
//   u = μ_θ(s) + σ_θ(s) ⊙ ε,  ε ~ N(0, I),   ã = tanh(u) ∈ (−1, 1)^D,   a = center + half ⊙ ã
//   log π(ã|s) = Σ_i [ −½ ε_i² − log σ_i − ½ log 2π − log(1 − tanh² u_i) ]   (SAC 2018, App. C)
// (the density of the squashed action ã; the affine map to the bounds only adds the constant
// −Σ log half_i, which, as in Spinning Up and Stable-Baselines3, is left out).
//
// After each environment step, on a mini-batch from the replay:
//   y_j    = r_j + γ (1 − terminated_j) ( min_i Q_φi′(s′_j, ã′_j) − α log π(ã′_j|s′_j) ),
//            ã′_j ~ π(·|s′_j) fresh                       (the soft value V(s′), SAC-v2 §4.2)
//   L(φi)  = (1/B) Σ_j (Q_φi(s_j, a_j) − y_j)²                              (both critics)
//   L(θ)   = (1/B) Σ_j [ α log π(ã_j|s_j) − min_i Q_φi(s_j, ã_j) ],  ã_j = f_θ(ε_j; s_j)
//   L(α)   = −log α · (1/B) Σ_j (log π(ã_j|s_j) + H̄),  H̄ = target_entropy = −D     (eq. 18)
//   φi′ ← τ φi + (1 − τ) φi′
// where L(α) is minimised over log α (so α stays positive) with log π held fixed; it is SAC-v2's
// eq. 18, −α (log π + H̄), with log α in place of α (as Stable-Baselines3 writes it): the same
// sign of the gradient, so α falls while the entropy −log π is above H̄ and rises below it.
//
// The actor's gradient is the full reparameterisation gradient. With t = tanh(u), fixed ε and
// g = ∂(−min Q)/∂a from the critics' input gradients (the smaller critic's, per sample):
//   ∂ log π/∂u_i = 2 t_i                     (d/du [−log(1 − tanh² u)] = 2 tanh u)
//   ∂L/∂u_i      = (1/B) [ α · 2 t_i + g_i · half_i (1 − t_i²) ]
//   ∂L/∂μ_i      = ∂L/∂u_i                                          (∂u/∂μ = 1)
//   ∂L/∂log σ_i  = −α/B + ∂L/∂u_i · σ_i ε_i      (the Gaussian term −log σ; ∂u/∂log σ = σ ε),
//                  and 0 where the clamp is active.
//
// The defaults are small networks for Pendulum-v1: hidden {64, 64}, batch 128, Adam 1e-3 for the
// actor, the critics and log α, automatic α from 1, γ 0.99, τ 0.005, 1000 random steps. With them
// (release build, as for DDPG) seeds 1–5 reached a 100-episode test mean ≥ −200 after 5,000,
// 5,000, 6,000, 5,000 and 4,000 steps; bench-offpolicy measured ≈1,800 steps/s.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "deep/actor_critic_common.hpp"
#include "deep/continuous_replay.hpp"
#include "deep/control_environment.hpp"
#include "deep/mlp.hpp"
#include "deep/optimizers.hpp"
#include "deep/policy_trainer.hpp"

namespace rl::deep {

struct SacOptions {
  std::string environment = "Pendulum-v1";    // for the constructor without an environment
  std::vector<int> hidden = {64, 64};         // hidden layers (ReLU) of the actor and the critics
  double actor_learning_rate = 1e-3;          // Adam, > 0
  double critic_learning_rate = 1e-3;         // Adam, > 0 (each critic has its own Adam)
  double alpha_learning_rate = 1e-3;          // Adam on log α, > 0
  double gamma = 0.99;                        // in [0, 1]
  double tau = 0.005;                         // Polyak, in [0, 1] (0 freezes the targets)
  int batch_size = 128;                       // ≥ 1
  int buffer_size = 100000;                   // ≥ batch_size
  long long start_steps = 1000;               // uniform random actions before this, ≥ 0
  long long update_after = 1000;              // first update once this many stored, ≥ batch_size
  bool automatic_alpha = true;                // tune α by L(α); false: α stays initial_alpha
  double initial_alpha = 1.0;                 // α at the start, > 0
  std::optional<double> target_entropy = {};  // H̄ (finite); default −D
  double log_std_min = -20.0;                 // the clamp of log σ (finite, min < max)
  double log_std_max = 2.0;
};

struct SacUpdate {
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();
  double critic_loss = none;  // mean of the two critics' losses
  double critic1_loss = none;
  double critic2_loss = none;
  double actor_loss = none;      // L(θ) before the step
  double alpha_loss = none;      // L(α) before the step (NaN with a fixed α)
  double alpha_gradient = none;  // ∂L(α)/∂log α = −mean(log π + H̄) (NaN with a fixed α)
  double alpha = none;           // α after the update
  double mean_log_prob = none;   // mean log π(ã|s) of the actor's batch (−entropy estimate)
  double mean_target = none;
};

class Sac final : public PolicyLearner {
 public:
  // Validates the options (rl::InvalidOption naming the option) and builds the actor and the two
  // critics from rng; the target critics start as copies.
  Sac(const SacOptions& options, Rng& rng);
  Sac(std::unique_ptr<ControlEnvironment> env, const SacOptions& options, Rng& rng);

  // ---- PolicyLearner ----
  std::string name() const override { return "SAC"; }
  TrainingChunk train(long long steps, Rng& rng) override;
  long long steps_done() const override { return steps_; }
  bool continuous_actions() const override { return true; }
  // center + half ⊙ tanh(μ_θ(s)), the deterministic test action.
  int test_action(std::span<const double> obs, std::span<double> action) override;

  // ---- acting ----
  void mean_action(std::span<const double> obs, std::span<double> action) const;
  // A draw from π(·|s): center + half ⊙ tanh(μ + σ ε).
  void sample_action(std::span<const double> obs, Rng& rng, std::span<double> action) const;

  // ---- learning, on a given batch ----
  // One update with the given standard normal ε (D×B each): next_noise for ã′ in the target,
  // actor_noise for ã in the actor's and α's losses.
  SacUpdate update(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& next_noise,
                   const Eigen::MatrixXd& actor_noise);
  SacUpdate update(const ContinuousReplayBatch& batch, Rng& rng);  // ε from rng
  void compute_targets(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& next_noise,
                       Eigen::VectorXd& targets);
  // L(θ) of observations obs (n×B) with noise ε (D×B), without any step.
  double actor_loss(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise);
  // The same, leaving ∂L(θ)/∂θ in actor().gradients().
  double actor_gradient(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise);
  // L(α) = −log α · mean(log π + H̄) and its derivative in log α, for obs and ε.
  double alpha_loss(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise);
  double alpha_gradient(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise);
  void update_targets();  // φi′ ← τ φi + (1 − τ) φi′

  // ---- state ----
  const SacOptions& options() const { return options_; }
  const ActionBounds& bounds() const { return bounds_; }
  double alpha() const;  // exp(log α)
  double log_alpha() const { return log_alpha_[0]; }
  void set_log_alpha(double log_alpha) { log_alpha_[0] = log_alpha; }
  double target_entropy() const { return target_entropy_; }
  Mlp& actor() { return actor_; }
  Mlp& critic1() { return critic1_; }
  Mlp& critic2() { return critic2_; }
  Mlp& target_critic1() { return target_critic1_; }
  Mlp& target_critic2() { return target_critic2_; }
  const ContinuousReplayBuffer& replay() const { return replay_; }
  ControlEnvironment& environment() { return env_.env(); }
  long long updates() const { return updates_; }
  // Of the last actor pass (compute_targets, actor_loss, …): log π(ã_j|s_j) (B), the
  // pre-squash u (D×B) and the actions in the environment's units (D×B).
  const Eigen::VectorXd& log_probs() const { return log_prob_; }
  const Eigen::MatrixXd& raw_actions() const { return raw_; }
  const Eigen::MatrixXd& actions() const { return actions_; }
  // min(Q_φ1, Q_φ2)(s, a), for lessons.
  double q_value(std::span<const double> obs, std::span<const double> action) const;

 private:
  void resize_workspace(int batch);
  // From the actor's output (2D×B) and ε: log σ (clamped), u, tanh u, the actions, log π.
  void squashed_sample(const Eigen::MatrixXd& actor_output, const Eigen::MatrixXd& noise);

  SacOptions options_;
  OffPolicyEnvironment env_;
  ActionBounds bounds_;
  double target_entropy_;
  Mlp actor_, critic1_, critic2_, target_critic1_, target_critic2_;
  Adam actor_optimizer_, critic1_optimizer_, critic2_optimizer_;
  Eigen::VectorXd log_alpha_;       // one entry, so that Adam can step it
  Eigen::VectorXd alpha_gradient_;  // one entry
  Adam alpha_optimizer_;
  ContinuousReplayBuffer replay_;
  ContinuousReplayBatch batch_;
  long long steps_ = 0;
  long long updates_ = 0;
  // Workspaces (sized for the batch).
  Eigen::MatrixXd critic_input_;              // (n + D)×B
  Eigen::MatrixXd log_std_;                   // D×B, clamped
  Eigen::MatrixXd raw_;                       // D×B, u
  Eigen::MatrixXd squashed_;                  // D×B, tanh u
  Eigen::MatrixXd actions_;                   // D×B, center + half ⊙ tanh u
  Eigen::VectorXd log_prob_;                  // B
  Eigen::MatrixXd next_noise_, actor_noise_;  // D×B
  Eigen::MatrixXd dq1_, dq2_;                 // 1×B
  Eigen::MatrixXd dactor_;                    // 2D×B
  Eigen::VectorXd y_;                         // B
  mutable PredictBuffer predict_buffer_;
  mutable Eigen::VectorXd single_input_;
  std::vector<double> action_;
};

}  // namespace rl::deep
