// REINFORCE: Monte Carlo policy gradient (Williams 1992; Sutton & Barto, 2nd ed., §13.3–13.4),
// with and without a state-value baseline. Two versions:
//
// (1) LinearSoftmaxReinforce: the boxed algorithms of S&B pp. 328 and 330, exactly, for a
//     softmax policy in linear action preferences h(s, a, θ) = θᵀ x(s, a):
//       π(a|s, θ) = exp h(s, a, θ) / Σ_b exp h(s, b, θ)
//       ∇ ln π(a|s, θ) = x(s, a) − Σ_b π(b|s, θ) x(s, b)                         (S&B eq. 13.9)
//     After each episode S_0, A_0, R_1, …, S_{T−1}, A_{T−1}, R_T, for t = 0, 1, …, T − 1:
//       G ← Σ_{k=t+1}^{T} γ^{k−t−1} R_k
//       θ ← θ + α γ^t G ∇ ln π(A_t|S_t, θ)                                        (S&B eq. 13.8)
//     and with a baseline v̂(s, w) = wᵀ x_w(s):
//       δ ← G − v̂(S_t, w)
//       w ← w + α^w δ ∇v̂(S_t, w)
//       θ ← θ + α^θ γ^t δ ∇ ln π(A_t|S_t, θ)                                      (S&B eq. 13.11)
//     θ (and w) change during the loop over t, so step t's gradient uses the θ after step t − 1,
//     as the box is written.
//     On the short corridor (deep/short_corridor.hpp) this reproduces Figs 13.1 and 13.2.
//
// (2) Reinforce: the same idea with neural networks, as practised (Spinning Up's "vanilla policy
//     gradient"), for discrete-action control environments (CartPole-v1). A policy Mlp outputs
//     logits, π = softmax (deep/policy_heads.hpp). After every `episodes_per_update` episodes
//     (N steps in all) one Adam step on
//       L(θ) = −(1/N) Σ_t [γ^t] A_t log π(a_t|s_t; θ)
//       ∇L   = −(1/N) Σ_t [γ^t] A_t ∇ log π(a_t|s_t; θ)      (the sample of S&B eq. 13.8)
//     with A_t one of
//       G_t                      reward-to-go (the default), Σ_{k≥t} γ^{k−t} r_k
//       G_0                      the whole-episode return, the "simplest policy gradient"
//       G_t − v̂(s_t; w)          with a baseline (S&B eq. 13.11): a value Mlp fitted to G_t by
//                                MSE, L_v(w) = (1/N) Σ_t (v̂(s_t; w) − G_t)²
//     optionally normalised to mean 0, standard deviation 1 over the batch. The factor [γ^t] of
//     the book (t counted from each episode's start) is an option, off by default as in practice
//     (it would make late steps, which CartPole's 500-step episodes are mostly made of, count for
//     nothing; the resulting estimator is biased but works better, Thomas 2014).
//     Time limits: an episode cut by truncation is worth more than its rewards; with a baseline
//     its reward-to-go bootstraps from v̂(s_T) of the state where it was cut (Pardo et al. 2018),
//     without one it is the plain sum of rewards.
//
// Allocation: the episode batch (observations, actions, rewards) is sized in the constructor for
// episodes_per_update × time_limit steps; acting uses Mlp::predict with a PredictBuffer; the
// update runs the networks over fixed blocks of kBlockColumns columns (the last one padded with
// columns of weight 0), summing the blocks' gradients, so the networks' workspaces never resize.
// Nothing is allocated per step or per update in steady state.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deep/control_environment.hpp"
#include "deep/mlp.hpp"
#include "deep/optimizers.hpp"
#include "deep/policy_trainer.hpp"
#include "mdp/environment.hpp"

namespace rl::deep {

// =============================== (1) Linear softmax REINFORCE ===============================

// Features of the linear policy and baseline: policy[s] is d×A, column a being x(s, a);
// value[s] holds x_w(s) (d_w entries) of v̂(s, w) = wᵀ x_w(s). One entry per state; states that
// are never visited (terminal ones) may have any features of the right size.
struct LinearFeatures {
  std::vector<Eigen::MatrixXd> policy;
  std::vector<Eigen::VectorXd> value;
};

// The short corridor's (S&B Example 13.1): x(s, right) = [1, 0]ᵀ, x(s, left) = [0, 1]ᵀ in every
// state (policy[s] = I₂), and a single constant value feature x_w(s) = [1] (v̂ = w).
LinearFeatures short_corridor_features();

// θ = [½ logit p, −½ logit p] for the corridor's features, so that π(right) = p in every state.
// The book starts from the "ε-greedy left" policy π(right) = 0.05 (Figs 13.1 and 13.2):
// θ = [−½ ln 19, ½ ln 19] ≈ [−1.472, 1.472], the symmetric choice (only θ_right − θ_left
// matters). Throws rl::InvalidOption unless 0 < p < 1.
std::vector<double> short_corridor_initial_theta(double p_right);

struct LinearReinforceOptions {
  double alpha = 0x1p-13;   // α, the policy step size (α^θ with a baseline), finite > 0
  bool baseline = false;    // eq. 13.11 instead of eq. 13.8
  double alpha_w = 0x1p-6;  // α^w, the baseline's step size, finite > 0
  double gamma = 1.0;       // in [0, 1]
  std::vector<double> initial_theta = {};  // d entries, or empty for θ = 0
  std::vector<double> initial_w = {};      // d_w entries, or empty for w = 0
  // A floor ε on the smallest action probability, 0 for the exact algorithm. If the smallest
  // π(a|s, θ) is below ε, the policy acts with ε for that action and (1 − ε)/(A − 1) for each
  // other, and ∇ ln π of eq. 13.9 uses those probabilities. This is what the reference code of
  // the book's figures does (ShangtongZhang/reinforcement-learning-an-introduction,
  // chapter13/short_corridor.py, ε = 0.05, "never become deterministic, guarantees episode
  // finish"): without it, α = 2⁻¹² sometimes drives π(right) to 0 or 1, where an episode never
  // ends. In [0, 1/A).
  double min_probability = 0.0;
  // Episodes are cut (truncated) after this many steps: a guard against a near-deterministic
  // policy that never reaches the goal. The cut episode is learned from as recorded. ≥ 1.
  int max_episode_steps = 100000;
};

struct LinearStep {
  State state = 0;
  Action action = 0;
  double reward = 0.0;  // R_{t+1}
};

struct LinearEpisode {
  double total_reward = 0.0;  // undiscounted Σ R_t
  int length = 0;             // T
  bool truncated = false;     // cut at max_episode_steps
};

class LinearSoftmaxReinforce {
 public:
  // Validates the options and the features (rl::InvalidOption naming the problem).
  LinearSoftmaxReinforce(LinearFeatures features, const LinearReinforceOptions& options);

  // π(·|s, θ) (A entries), a reference to a member valid until the next call.
  const Eigen::VectorXd& action_probabilities(State s);
  // A sample of π(·|s, θ): one uniform01 draw, inverse CDF (as categorical_sample).
  Action act(State s, Rng& rng);

  // One episode on env with the current policy, then learn() from it.
  LinearEpisode run_episode(rl::mdp::Environment& env, Rng& rng);
  // The boxed update (eq. 13.8, or eq. 13.11 with the baseline) for a recorded episode.
  void learn(std::span<const LinearStep> episode);

  const Eigen::VectorXd& theta() const { return theta_; }
  const Eigen::VectorXd& w() const { return w_; }
  const LinearReinforceOptions& options() const { return options_; }

 private:
  void update_probabilities(State s);  // probs_ = π(·|s, θ)
  LinearFeatures features_;
  LinearReinforceOptions options_;
  Eigen::VectorXd theta_, w_;
  Eigen::VectorXd probs_, grad_log_pi_;
  std::vector<LinearStep> episode_;  // grow to the longest episode, then never reallocate
  std::vector<double> returns_;      // G_t of the episode being learned
};

// A learning curve: mean total reward per episode over independent runs.
struct LearningCurve {
  std::string label;
  std::vector<double> mean_return;  // one entry per episode
};

// `runs` runs of `episodes` episodes each on the short corridor, run r with its own agent and
// stream make_rng(seed, r); entry e is the mean over runs of episode e's total reward.
std::vector<double> short_corridor_learning_curve(const LinearReinforceOptions& options,
                                                  int episodes, int runs, std::uint64_t seed);

// Fig 13.1: REINFORCE (no baseline) with α = 2⁻¹², 2⁻¹³, 2⁻¹⁴, starting from π(right) = 0.05.
// Fig 13.2: REINFORCE with baseline (α^θ = 2⁻⁹, α^w = 2⁻⁶) against REINFORCE with α = 2⁻¹³.
// The book: 1000 episodes, 100 runs, γ = 1; here also min_probability = 0.05 as the reference
// code (see LinearReinforceOptions). Each figure takes well under a second in a release build.
std::vector<LearningCurve> short_corridor_figure_13_1(int episodes = 1000, int runs = 100,
                                                      std::uint64_t seed = 0);
std::vector<LearningCurve> short_corridor_figure_13_2(int episodes = 1000, int runs = 100,
                                                      std::uint64_t seed = 0);

// ==================================== (2) Neural REINFORCE ==================================

enum class PolicyGradientWeight {
  reward_to_go,    // A_t = G_t (before the baseline)
  episode_return,  // A_t = G_0 of the step's episode, for every step
};

// The defaults are for CartPole-v1: 64-64 tanh networks, Adam 3e-3 (policy) and 1e-2 (value),
// γ = 0.99, reward-to-go, normalised advantages, one episode per update, gradients clipped to
// norm 1. With them and the baseline, the greedy policy (100 test episodes every 25 training
// episodes) first averaged ≥ 475 after 100, 25, 200, 150 and 400 episodes for seeds 0–4
// (make_rng(seed)), ~100k training steps/s on one core (benchmarks/reinforce_bench.cpp).
struct ReinforceOptions {
  std::string environment = "CartPole-v1";   // an id of make_control_environment, discrete actions
  std::vector<int> hidden = {64, 64};        // hidden layers of the policy, each ≥ 1
  std::vector<int> value_hidden = {64, 64};  // hidden layers of the baseline, each ≥ 1
  Activation activation = Activation::tanh;  // of every hidden layer of both networks
  double learning_rate = 3e-3;               // Adam step size of the policy, finite > 0
  bool baseline = true;                      // fit v̂(s; w) and use A_t = G_t − v̂(s_t)
  double value_learning_rate = 1e-2;         // Adam step size of the baseline, finite > 0
  int value_updates = 1;                     // Adam steps of the baseline per update, ≥ 1
  int episodes_per_update = 1;               // episodes in each batch, ≥ 1
  double gamma = 0.99;                       // in [0, 1]
  PolicyGradientWeight weight = PolicyGradientWeight::reward_to_go;
  bool discount_weighting = false;  // the book's γ^t factor in the loss
  bool normalize_advantages = true;
  double max_grad_norm = 1.0;  // clip each network's ‖∇L‖₂ to this; 0: no clipping; ≥ 0
  double adam_epsilon = 1e-8;  // > 0
};

// What one update did.
struct ReinforceUpdate {
  int episodes = 0;
  int steps = 0;                                                       // N
  double policy_loss = std::numeric_limits<double>::quiet_NaN();       // L(θ) before the step
  double value_loss = std::numeric_limits<double>::quiet_NaN();        // L_v(w) before the steps
  double entropy = std::numeric_limits<double>::quiet_NaN();           // mean H(π(·|s_t))
  double policy_grad_norm = std::numeric_limits<double>::quiet_NaN();  // ‖∇L‖₂ before clipping
  double mean_return = std::numeric_limits<double>::quiet_NaN();       // mean undiscounted return
};

class Reinforce final : public PolicyLearner {
 public:
  static constexpr int kBlockColumns = 64;  // columns per network pass in update()

  // Validates the options (rl::InvalidOption naming the option and its range), creates the
  // training environment and the networks (policy first, then the baseline) from rng.
  Reinforce(const ReinforceOptions& options, Rng& rng);

  // ---- PolicyLearner ----
  std::string name() const override;  // "REINFORCE" or "REINFORCE+baseline"
  // Runs whole episodes until at least `steps` steps were taken in this call (the last episode
  // is finished), updating after every episodes_per_update episodes. A batch not yet full at the
  // end carries over to the next call. Runs under FlushDenormals.
  TrainingChunk train(long long steps, Rng& rng) override;
  long long steps_done() const override { return steps_done_; }
  bool continuous_actions() const override { return false; }
  // argmax_a π(a|obs) (the first of equal logits); `action` is not used.
  int test_action(std::span<const double> obs, std::span<double> action) override;

  // ---- the pieces of train(), for lessons and tests ----
  // A sample of π(·|obs; θ): one uniform01 draw, inverse CDF (as categorical_sample).
  int act(std::span<const double> obs, Rng& rng);
  // One episode on the training environment, appended to the batch. Returns its return.
  // Throws std::logic_error if the batch already holds episodes_per_update episodes.
  double run_episode(Rng& rng);
  // The update above on the episodes in the batch (at least one; else std::logic_error), which
  // is then emptied.
  ReinforceUpdate update();

  // ---- the batch (valid until update() empties it) and the last update ----
  int batch_steps() const { return batch_steps_; }
  int batch_episodes() const { return batch_episodes_; }
  // Column t < batch_steps() is s_t; a_t, r_t; episode e spans [episode_starts()[e],
  // episode_starts()[e + 1]).
  const Eigen::MatrixXd& batch_observations() const { return observations_; }
  const std::vector<int>& batch_actions() const { return actions_; }
  const Eigen::VectorXd& batch_rewards() const { return rewards_; }
  const std::vector<int>& episode_starts() const { return episode_starts_; }
  // Per episode: reached a terminal state (else cut by the time limit), and its last s′.
  const std::vector<bool>& episode_terminated() const { return episode_terminated_; }
  const Eigen::MatrixXd& final_observations() const { return final_observations_; }
  // Of the last update, first N entries: the returns G_t, and the weights [γ^t] A_t of the loss
  // (after the baseline and the normalisation).
  const Eigen::VectorXd& returns() const { return returns_; }
  const Eigen::VectorXd& advantages() const { return advantages_; }
  // ∇_θ L of the last update, before clipping.
  const Eigen::VectorXd& policy_gradient() const { return policy_gradient_; }

  Mlp& policy() { return policy_; }
  const Mlp& policy() const { return policy_; }
  Mlp* value() { return value_.get(); }  // nullptr without a baseline
  const ReinforceOptions& options() const { return options_; }
  ControlEnvironment& environment() { return *env_; }

 private:
  void compute_returns_and_advantages();
  double policy_step(ReinforceUpdate& u);  // returns the loss
  double value_step();                     // one Adam step of the baseline; returns its loss

  ReinforceOptions options_;
  std::unique_ptr<ControlEnvironment> env_;
  int num_actions_;
  Mlp policy_;
  std::unique_ptr<Mlp> value_;
  Adam policy_optimizer_;
  std::unique_ptr<Adam> value_optimizer_;
  long long steps_done_ = 0;

  // The batch, sized for episodes_per_update × time_limit steps (rounded up to whole blocks).
  int batch_steps_ = 0;
  int batch_episodes_ = 0;
  Eigen::MatrixXd observations_;  // obs × capacity
  std::vector<int> actions_;
  Eigen::VectorXd rewards_;
  std::vector<int> episode_starts_;  // batch_episodes_ + 1 entries in use
  std::vector<bool> episode_terminated_;
  Eigen::MatrixXd final_observations_;   // obs × episodes_per_update
  std::vector<double> episode_returns_;  // undiscounted, per episode in the batch

  // Update workspaces.
  Eigen::VectorXd values_, returns_, advantages_;  // capacity entries
  Eigen::MatrixXd output_gradient_;                // A × kBlockColumns (the value net: 1 row)
  Eigen::MatrixXd value_output_gradient_;          // 1 × kBlockColumns
  Eigen::VectorXd policy_gradient_, value_gradient_;
  Eigen::VectorXd clipped_policy_gradient_, clipped_value_gradient_;  // the steps' copies
  PredictBuffer predict_buffer_, value_predict_buffer_;
  Eigen::VectorXd probabilities_;  // A
};

}  // namespace rl::deep
