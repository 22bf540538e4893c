// Twin Delayed DDPG (Fujimoto, van Hoof & Meger 2018, "Addressing function approximation error in
// actor-critic methods", Algorithm 1; Spinning Up's TD3): DDPG (deep/ddpg.hpp) with three changes
// against the overestimation of Q:
//
//   1. twin critics Q_φ1, Q_φ2 and clipped double-Q learning, the smaller target (paper eq. 10):
//        y_j = r_j + γ (1 − terminated_j) min_{i=1,2} Q_φi′(s′_j, ã_j)
//   2. target policy smoothing (paper eq. 14–15), noise on the target action:
//        ã_j = clip(μ_θ′(s′_j) + clip(σ̃ ε_j, −c, c), low, high),   ε_j ~ N(0, I)
//      with σ̃ = target_noise and c = noise_clip in units of the half range;
//   3. delayed policy updates: both critics step on (1/B) Σ_j (Q_φi(s_j, a_j) − y_j)² at every
//      update; every policy_delay-th update the actor steps along
//        ∇_θ J = (1/B) Σ_j ∇_a Q_φ1(s_j, a)|_{a=μ_θ(s_j)} ∇_θ μ_θ(s_j)      (Q_φ1 only)
//      and then all three targets are Polyak-averaged, θ′ ← τθ + (1 − τ)θ′, φi′ likewise.
//
// Behaviour as DDPG with Gaussian noise (the paper's N(0, 0.1)): uniform random actions for the
// first start_steps steps, then clip(μ_θ(s) + half_range ⊙ N(0, σ²), low, high). One update per
// environment step once update_after steps are stored.
//
// The defaults are DDPG's (hidden {64, 64}, batch 128, Adam 1e-3, γ 0.99, τ 0.005, exploration
// 0.1, 1000 random steps) with the paper's policy_delay 2, target_noise 0.2, noise_clip 0.5. With
// them (release build, as for DDPG) seeds 1–5 reached a 100-episode test mean ≥ −200 on
// Pendulum-v1 after 6,000, 10,000, 7,000, 7,000 and 8,000 steps; bench-offpolicy ≈2,700 steps/s.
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

struct Td3Options {
  std::string environment = "Pendulum-v1";  // for the constructor without an environment
  std::vector<int> hidden = {64, 64};       // hidden layers (ReLU) of the actor and the critics
  double actor_learning_rate = 1e-3;        // Adam, > 0
  double critic_learning_rate = 1e-3;       // Adam, > 0 (each critic has its own Adam)
  double gamma = 0.99;                      // in [0, 1]
  double tau = 0.005;                       // Polyak, in [0, 1] (0 freezes the targets)
  int batch_size = 128;                     // ≥ 1
  int buffer_size = 100000;                 // ≥ batch_size
  long long start_steps = 1000;             // uniform random actions before this, ≥ 0
  long long update_after = 1000;            // first update once this many stored, ≥ batch_size
  double action_noise = 0.1;                // exploration σ, in units of the half range, ≥ 0
  int policy_delay = 2;       // d: the actor and targets update every d critic updates, ≥ 1
  double target_noise = 0.2;  // σ̃ of the target smoothing, in half ranges, ≥ 0
  double noise_clip = 0.5;    // c, in half ranges, ≥ 0
};

struct Td3Update {
  double critic_loss = std::numeric_limits<double>::quiet_NaN();  // mean of the two losses
  double critic1_loss = std::numeric_limits<double>::quiet_NaN();
  double critic2_loss = std::numeric_limits<double>::quiet_NaN();
  bool actor_updated = false;                                    // this was a delayed update
  double actor_loss = std::numeric_limits<double>::quiet_NaN();  // −(1/B) Σ Q_φ1(s, μ_θ(s))
  double mean_target = std::numeric_limits<double>::quiet_NaN();
};

class Td3 final : public PolicyLearner {
 public:
  // Validates the options (rl::InvalidOption naming the option) and builds the networks from rng
  // (actor, critic 1, critic 2); the targets start as copies.
  Td3(const Td3Options& options, Rng& rng);
  Td3(std::unique_ptr<ControlEnvironment> env, const Td3Options& options, Rng& rng);

  // ---- PolicyLearner ----
  std::string name() const override { return "TD3"; }
  TrainingChunk train(long long steps, Rng& rng) override;
  long long steps_done() const override { return steps_; }
  bool continuous_actions() const override { return true; }
  int test_action(std::span<const double> obs, std::span<double> action) override;  // μ_θ(s)

  // ---- acting ----
  void mean_action(std::span<const double> obs, std::span<double> action) const;
  void explore_action(std::span<const double> obs, Rng& rng, std::span<double> action);

  // ---- learning, on a given batch ----
  // One update; smoothing_noise (D×B) holds the standard normal ε_j of the target smoothing.
  Td3Update update(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& smoothing_noise);
  // The same with ε drawn from rng (standard_normal, column by column).
  Td3Update update(const ContinuousReplayBatch& batch, Rng& rng);
  // y_j of the formula above with the current targets and the given ε (D×B).
  void compute_targets(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& smoothing_noise,
                       Eigen::VectorXd& targets);
  // The smoothed target actions ã of the last compute_targets() (D×B).
  const Eigen::MatrixXd& target_actions() const { return next_actions_; }
  double actor_loss(const Eigen::MatrixXd& obs);      // −(1/B) Σ Q_φ1(s_j, μ_θ(s_j))
  double actor_gradient(const Eigen::MatrixXd& obs);  // the same, ∇_θ in actor().gradients()
  void update_targets();

  // ---- state ----
  const Td3Options& options() const { return options_; }
  const ActionBounds& bounds() const { return bounds_; }
  Mlp& actor() { return actor_; }
  Mlp& critic1() { return critic1_; }
  Mlp& critic2() { return critic2_; }
  Mlp& target_actor() { return target_actor_; }
  Mlp& target_critic1() { return target_critic1_; }
  Mlp& target_critic2() { return target_critic2_; }
  const ContinuousReplayBuffer& replay() const { return replay_; }
  ControlEnvironment& environment() { return env_.env(); }
  long long updates() const { return updates_; }              // critic updates
  long long actor_updates() const { return actor_updates_; }  // delayed actor updates
  // min(Q_φ1, Q_φ2)(s, a), for lessons (the value over the state space).
  double q_value(std::span<const double> obs, std::span<const double> action) const;

 private:
  void resize_workspace(int batch);

  Td3Options options_;
  OffPolicyEnvironment env_;
  ActionBounds bounds_;
  Mlp actor_, critic1_, critic2_, target_actor_, target_critic1_, target_critic2_;
  Adam actor_optimizer_, critic1_optimizer_, critic2_optimizer_;
  ContinuousReplayBuffer replay_;
  ContinuousReplayBatch batch_;
  GaussianNoise exploration_;
  long long steps_ = 0;
  long long updates_ = 0;
  long long actor_updates_ = 0;
  // Workspaces (sized for the batch).
  Eigen::MatrixXd critic_input_;  // (n + D)×B
  Eigen::MatrixXd actions_;       // D×B
  Eigen::MatrixXd next_actions_;  // D×B, ã
  Eigen::MatrixXd noise_;         // D×B, ε of the target smoothing
  Eigen::MatrixXd dq_;            // 1×B
  Eigen::MatrixXd dactor_;        // D×B
  Eigen::VectorXd y_;             // B
  mutable PredictBuffer predict_buffer_;
  mutable Eigen::VectorXd single_input_;
  std::vector<double> action_;
};

}  // namespace rl::deep
