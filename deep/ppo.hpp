// Proximal policy optimization, PPO (Schulman et al. 2017, "Proximal policy optimization
// algorithms", Algorithm 1). K environments run the current policy π_old for n steps; GAE(γ, λ)
// gives advantages Â (Schulman et al. 2016); then E epochs of minibatch gradient steps maximise a
// surrogate of the policy's improvement that keeps π close to π_old. With the probability ratio
// r_j(θ) = π_θ(a_j|s_j) / π_old(a_j|s_j) = exp(log π_θ − log π_old):
//
//   variant clip (eq. 7):         L^CLIP = Ê[ min(r Â, clip(r, 1 − ε, 1 + ε) Â) ]
//   variant adaptive_kl (eq. 8):  L^KLPEN = Ê[ r Â − β KL[π_old(·|s), π_θ(·|s)] ]
//   and in both (eq. 9):          L = −L^surrogate + c1 Ê[(V_φ(s) − V^targ)²] − c2 Ê[H(π_θ(·|s))]
//
// minimised with Adam. V^targ = Â + V_old(s), the TD(λ) return. The KL of the penalty is
// estimated per sample by k3 = (r − 1) − log r (unbiased for KL[π_old, π_θ] with a ~ π_old,
// always ≥ 0, and with a gradient that vanishes at θ = θ_old: Schulman 2020, "Approximating KL
// divergence"). After the epochs, with d = Ê[k3] over the last epoch, β follows §4:
//   d < d_targ / 1.5 → β ← β / 2;     d > 1.5 d_targ → β ← 2 β.
//
// Each minibatch: advantages normalised (Â − mean)/std within it (as OpenAI baselines, CleanRL
// and SB3), gradients of the actor and the critic clipped together to max_grad_norm, one Adam
// step. The learning rate optionally decays linearly to 0 over total_steps (the paper's Atari
// setting): each rollout's update runs at lr · (1 − steps_done / total_steps), steps_done
// including that rollout, set on the Adam optimizers with set_learning_rate before its epochs.
//
// Defaults (tuned for CartPole-v1, close to CleanRL's ppo.py): 8 environments × 128 steps,
// 4 minibatches of 256, 4 epochs, γ = 0.99, λ = 0.95, ε = 0.2, c1 = 0.5, c2 = 0.01, Adam lr 2.5e-4
// (ε_Adam 1e-5), annealed over 200,000 steps, max gradient norm 0.5, separate 64-64 tanh actor and
// critic, the actor's last layer scaled by 0.01. Measured (release build, train_policy with
// 10,000 steps per epoch and 100 greedy test episodes, seeds 1–5): the test mean first reached
// ≥ 475 after 100k, 70k, 40k, 120k and 80k steps (target: ≤ 200k for 4 of 5); the adaptive-KL
// variant (d_targ 0.01, β_0 = 1) after 80k, 130k, 40k, 80k and 120k.
// Pendulum-v1 (continuous) needs other settings, those of the RL Zoo: 4 environments × 1024
// steps, 64 minibatches, 10 epochs, γ = 0.9, lr 1e-3 annealed, c2 = 0, no gradient clipping: the
// mean action then reached a test mean ≥ −200 within 60k–70k steps (seeds 1–3). With the CartPole
// defaults the critic's large gradients (returns ≈ −1000) dominate the joint clipping and the
// policy barely moves.
#pragma once

#include <functional>
#include <optional>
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

// ---- the surrogate objectives, one sample at a time (for tests and charts) ----

// min(r A, clip(r, 1 − ε, 1 + ε) A), the PPO paper's eq. 7 for one sample. Throws
// rl::InvalidOption unless ratio ≥ 0, advantage finite and ε in (0, 1).
double ppo_clip_objective(double ratio, double advantage, double epsilon);
// Its derivative with respect to the ratio: A where the unclipped term r A is the minimum
// (r ≤ 1 + ε for A ≥ 0, r ≥ 1 − ε for A < 0), else 0: once the ratio has moved past the clip
// range on the side that improves the objective, the sample no longer pushes it further.
double ppo_clip_objective_gradient(double ratio, double advantage, double epsilon);
// The adaptive-KL coefficient rule (PPO paper §4): β/2 if kl < kl_target/1.5, 2β if
// kl > 1.5 kl_target, else β. Throws rl::InvalidOption unless β > 0, kl finite, kl_target > 0.
double adaptive_kl_update(double beta, double kl, double kl_target);

enum class PpoVariant { clip, adaptive_kl };

// One sample's clipped surrogate s = min(r Â, clip(r, 1 − ε, 1 + ε) Â) and its derivative with
// respect to log π_θ(a|s) (= r · ds/dr, as r = exp(log π_θ − log π_old)).
struct PpoSurrogate {
  double value = 0.0;
  double d_log_prob = 0.0;
};
// A replacement for the clip variant's per-sample surrogate (exercise 21 plugs its own in):
// called with (r, Â, ε) for every sample of every minibatch.
using PpoClipSurrogate =
    std::function<PpoSurrogate(double ratio, double advantage, double epsilon)>;

struct PpoOptions {
  std::string environment = "CartPole-v1";   // an id of make_control_environment
  bool continuous_actions = false;           // Gaussian policy with step_continuous (Pendulum)
  int num_envs = 8;                          // K ≥ 1
  int num_steps = 128;                       // n ≥ 1 steps per environment per rollout
  int epochs = 4;                            // E ≥ 1 passes over the rollout
  int num_minibatches = 4;                   // in [1, n·K]; the minibatch size is n·K / this
  std::vector<int> hidden_sizes = {64, 64};  // of both networks, each ≥ 1
  Activation hidden = Activation::tanh;
  double gamma = 0.99;       // in [0, 1]
  double gae_lambda = 0.95;  // in [0, 1]
  PpoVariant variant = PpoVariant::clip;
  double clip_epsilon = 0.2;            // ε in (0, 1)
  double kl_target = 0.01;              // d_targ > 0 (adaptive_kl)
  double initial_kl_coefficient = 1.0;  // β at the start, > 0 (adaptive_kl)
  double value_coefficient = 0.5;       // c1 ≥ 0
  double entropy_coefficient = 0.01;    // c2 ≥ 0
  double learning_rate = 2.5e-4;        // Adam step size, > 0
  double adam_epsilon = 1e-5;           // > 0
  bool anneal_learning_rate = true;     // linear decay to 0 over total_steps
  long long total_steps = 200000;       // ≥ 1, the horizon of the annealing
  double max_grad_norm = 0.5;           // > 0, or 0: no clipping
  bool normalize_advantages = true;     // per minibatch
  double initial_log_std = 0.0;         // continuous: in [−20, 2]
  double policy_output_scale = 0.01;    // in (0, 1], see StochasticPolicyOptions
  // Empty (the default): ppo_clip_objective and ppo_clip_objective_gradient · r. Set: this
  // function gives the clip variant's s and ds/d log π instead.
  PpoClipSurrogate clip_surrogate = {};
};

// The loss of one minibatch.
struct PpoLoss {
  double policy_loss = 0.0;    // −L^CLIP or −L^KLPEN
  double value_loss = 0.0;     // (1/M) Σ (V(s_j) − V^targ_j)²
  double entropy = 0.0;        // (1/M) Σ H_j
  double total = 0.0;          // policy_loss + c1 value_loss − c2 entropy
  double approx_kl = 0.0;      // (1/M) Σ (log π_old − log π_θ)
  double kl_k3 = 0.0;          // (1/M) Σ (r − 1 − log r)
  double clip_fraction = 0.0;  // fraction of samples with |r − 1| > ε
  double grad_norm = 0.0;      // before clipping (set by update)
};

class Ppo final : public PolicyLearner {
 public:
  // Validates the options (rl::InvalidOption naming the option and its range), makes the K
  // environments and initialises both networks from rng.
  Ppo(const PpoOptions& options, Rng& rng);

  // ---- PolicyLearner ----
  std::string name() const override {
    return options_.variant == PpoVariant::clip ? "PPO-clip" : "PPO-KL";
  }
  // Runs ⌈steps / K⌉ synchronous steps; every full rollout is followed by its E epochs.
  TrainingChunk train(long long steps, Rng& rng) override;
  long long steps_done() const override { return collector_.sync_steps_done() * options_.num_envs; }
  bool continuous_actions() const override { return options_.continuous_actions; }
  int test_action(std::span<const double> obs, std::span<double> action) override {
    return policy_.test_action(obs, action);
  }

  // ---- the update, in parts a test can call ----
  // The loss of a minibatch (advantages used as given) and its gradients, left in
  // policy().network().gradients(), policy().log_std_gradient() and value().gradients().
  PpoLoss loss_and_gradients(const OnPolicyBatch& minibatch);
  // loss_and_gradients, joint gradient clipping and one Adam step at learning_rate().
  PpoLoss update_minibatch(const OnPolicyBatch& minibatch);
  // On the collector's full rollout: GAE, the E epochs of shuffled minibatches (order from rng),
  // then the β rule (adaptive_kl). Returns the means over its minibatch steps.
  UpdateStats update_rollout(Rng& rng);

  double kl_coefficient() const { return beta_; }  // β
  // The Adam step size of the last rollout's update (options().learning_rate before the first,
  // and always without annealing).
  double learning_rate() const { return policy_adam_.learning_rate(); }
  StochasticPolicy& policy() { return policy_; }
  const StochasticPolicy& policy() const { return policy_; }
  Mlp& value() { return value_; }
  const Mlp& value() const { return value_; }
  RolloutCollector& collector() { return collector_; }
  const PpoOptions& options() const { return options_; }
  long long updates() const { return updates_; }

 private:
  void gather_minibatch(int first);  // samples order_[first .. first + M) into minibatch_

  PpoOptions options_;
  RolloutCollector collector_;
  StochasticPolicy policy_;
  Mlp value_;
  Adam policy_adam_, value_adam_;
  std::optional<Adam> log_std_adam_;  // continuous actions only
  double beta_;
  long long updates_ = 0;
  // Workspaces.
  std::vector<int> order_;   // a permutation of the n·K samples, drawn each epoch
  OnPolicyBatch minibatch_;  // M samples
  std::vector<double> normalized_;
  Eigen::VectorXd ratio_, log_prob_weights_, entropy_weights_;
  Eigen::MatrixXd value_gradient_;
};

}  // namespace rl::deep
