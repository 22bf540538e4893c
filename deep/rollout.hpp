// K synchronous training environments and the rollout storage of the on-policy learners (A2C,
// PPO): every synchronous step acts once in each of the K environments with the current policy
// π_θ, and n synchronous steps fill a rollout of n·K transitions, on which the learner updates.
//
// Storage layout: sample (t, k), the t-th step of environment k, is column / entry j = t·K + k,
// so one synchronous step fills K consecutive columns. Per step it holds s_t, a_t, log π(a_t|s_t),
// V(s_t), r_t, terminated_t and truncated_t; plus V(s′_t) of the final state of an episode
// truncated by its time limit (an episode that ends by a time limit still has a future: the
// returns bootstrap from it; Pardo et al. 2018), and V(s_n) of each environment's state after
// the last step. An environment whose episode ends is reset at once and its next column starts
// the new episode. The state of every environment (and its running episode return) carries over
// from one rollout to the next.
//
// Advantages: compute_advantages() runs GAE(γ, λ) (deep/advantages.hpp) over each environment's
// column of n steps (its own sequence of episodes) and flattens the result into the batch in the
// same t·K + k order. λ = 1 gives A2C's "n-step" forward view of Mnih et al. 2016 (each step
// bootstraps from the state after the rollout's last step); λ = 0 the one-step TD error.
//
// Steady state: the environments allocate nothing per step and acting goes through
// Mlp::predict with member buffers; only compute_advantages() makes a few small vectors (K per
// rollout, through deep/advantages.hpp).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string_view>
#include <vector>

#include "deep/advantages.hpp"
#include "deep/control_environment.hpp"
#include "deep/mlp.hpp"
#include "deep/stochastic_policy.hpp"

namespace rl::deep {

// The training batch of an on-policy update: N samples, one column / entry each.
struct OnPolicyBatch {
  Eigen::MatrixXd obs;         // observation_size × N, s_j
  Eigen::MatrixXd actions;     // action_rows × N (StochasticPolicy's layout), a_j
  Eigen::VectorXd log_probs;   // log π_old(a_j|s_j), the behaviour policy's at collection
  Eigen::VectorXd advantages;  // Â_j
  Eigen::VectorXd returns;     // the critic's targets (Â_j + V(s_j) with GAE)
  void resize(int observation_size, int action_rows, int n);
  int size() const { return static_cast<int>(log_probs.size()); }
};

using EnvironmentFactory = std::function<std::unique_ptr<ControlEnvironment>()>;

class RolloutCollector {
 public:
  // K = num_envs copies of the environment (make_control_environment(id), or factory() K times)
  // and storage for num_steps synchronous steps. continuous: act with step_continuous (the
  // environment needs action_size() ≥ 1), else step(int). Throws rl::InvalidOption for num_envs
  // or num_steps < 1 or an unknown id.
  RolloutCollector(std::string_view environment_id, int num_envs, int num_steps, bool continuous);
  RolloutCollector(const EnvironmentFactory& factory, int num_envs, int num_steps, bool continuous);

  // Runs synchronous steps until the rollout is full or max_sync_steps have been taken
  // (each synchronous step is K environment steps), starting where the last call stopped.
  // Samples a_t from the policy and records V(s_t) of `value` (an Mlp with one output).
  // Environments are reset (from rng) before their first step and after every episode end.
  // Returns the number of synchronous steps taken. Episodes that ended during the call are in
  // finished_returns() / finished_steps().
  int collect(StochasticPolicy& policy, const Mlp& value, Rng& rng, int max_sync_steps);
  bool full() const { return filled_ == num_steps_; }
  int filled_steps() const { return filled_; }  // synchronous steps in the current rollout
  // Starts the next rollout (the environments keep their state). collect() calls it itself when
  // it finds the storage full.
  void clear() { filled_ = 0; }

  // GAE(γ, λ) per environment over the full rollout, flattened into batch().advantages and
  // batch().returns. Throws rl::InvalidOption if the rollout is not full or γ, λ ∉ [0, 1].
  void compute_advantages(double gamma, double lambda);

  // The rollout of environment k as deep/advantages.hpp's Rollout (n steps, next_values filled
  // for every step: V(s_{t+1}), the truncated episode's final state, or V(s_n)).
  Rollout environment_rollout(int k) const;

  // ---- storage (entry j = t·K + k) ----
  int num_envs() const { return num_envs_; }
  int num_steps() const { return num_steps_; }
  const OnPolicyBatch& batch() const { return batch_; }
  OnPolicyBatch& batch() { return batch_; }
  const Eigen::VectorXd& rewards() const { return rewards_; }
  const Eigen::VectorXd& values() const { return values_; }  // V(s_t)
  const std::vector<bool>& terminated() const { return terminated_; }
  const std::vector<bool>& truncated() const { return truncated_; }
  // V(s′_t) of a truncated step's final state (0 for every other step).
  const Eigen::VectorXd& truncation_values() const { return truncation_values_; }
  const Eigen::VectorXd& last_values() const { return last_values_; }  // V(s_n), K entries

  // ---- episodes ----
  const std::vector<double>& finished_returns() const { return finished_returns_; }
  // For each finished episode: the synchronous-step count since construction at its end.
  const std::vector<long long>& finished_steps() const { return finished_steps_; }
  long long sync_steps_done() const { return sync_steps_; }
  ControlEnvironment& environment(int k) { return *envs_[static_cast<std::size_t>(k)]; }

 private:
  void setup(int observation_size, int action_rows);

  int num_envs_;
  int num_steps_;
  bool continuous_;
  std::vector<std::unique_ptr<ControlEnvironment>> envs_;
  Eigen::MatrixXd current_obs_;  // observation_size × K, the state each environment is in
  std::vector<double> running_return_;
  int filled_ = 0;
  long long sync_steps_ = 0;
  OnPolicyBatch batch_;
  Eigen::VectorXd rewards_, values_, truncation_values_, last_values_;
  std::vector<bool> terminated_, truncated_;
  std::vector<double> finished_returns_;
  std::vector<long long> finished_steps_;
  std::vector<double> action_;  // one continuous action
  PredictBuffer value_buffer_;
  std::vector<Rollout> env_rollouts_;  // reused by compute_advantages
  GaeResult gae_;                      // likewise
};

// Clipping by the global norm of several gradient vectors taken together (Pascanu et al. 2013),
// for an actor and a critic stepped as one model: if ‖(g_1, …, g_m)‖₂ > max_norm, every g_i is
// scaled by max_norm / ‖(g_1, …, g_m)‖₂. Returns the norm before clipping. max_norm > 0
// (+infinity: only the norm).
double clip_joint_gradient_norm(std::initializer_list<Eigen::VectorXd*> gradients, double max_norm);

}  // namespace rl::deep
