// Pieces shared by the off-policy actor-critic methods DDPG, TD3 and SAC (deep/ddpg.hpp,
// deep/td3.hpp, deep/sac.hpp), so that each of those files shows only its own update rule:
//
//   - ActionBounds: the environment's box [low, high]^D and the affine map of a network output
//     y ∈ [−1, 1]^D (a tanh) to it, a = center + half_range ⊙ y;
//   - stack_critic_input: the critic's input [s; a], one column per sample;
//   - critic_regression_step: one Adam step of a critic towards fixed targets y,
//       L(φ) = (1/B) Σ_j (Q_φ(s_j, a_j) − y_j)²        (Spinning Up's loss_q);
//   - OffPolicyEnvironment: the training environment, the observation copy, the episode return,
//     and the step that stores (s, a, r, s′, terminated, truncated) in the replay;
//   - UpdateStatsSum: running sums of the losses, turned into UpdateStats (means) at the end of
//     train();
//   - OptionCheck: the validation messages "XOptions: name must be …, got …".
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "deep/continuous_replay.hpp"
#include "deep/control_environment.hpp"
#include "deep/mlp.hpp"
#include "deep/optimizers.hpp"
#include "deep/option_check.hpp"
#include "deep/policy_trainer.hpp"

namespace rl::deep {

// The continuous action box of an environment. Throws rl::InvalidOption if the environment has
// no continuous actions (action_size() == 0) or a bound is not finite or low ≥ high.
struct ActionBounds {
  explicit ActionBounds(const ControlEnvironment& env);
  int size() const { return static_cast<int>(low.size()); }
  Eigen::VectorXd low, high;
  Eigen::VectorXd center;      // (high + low) / 2
  Eigen::VectorXd half_range;  // (high − low) / 2
};

// a = center + half_range ⊙ y for every column of y (D×B), written into actions (D×B).
void scale_actions(const ActionBounds& bounds, const Eigen::Ref<const Eigen::MatrixXd>& unit,
                   Eigen::MatrixXd& actions);

// a_i ~ U[low_i, high_i], the behaviour before start_steps (Spinning Up's "random actions").
void uniform_random_action(const ActionBounds& bounds, Rng& rng, std::span<double> action);

// input = [obs; actions]: rows [0, n) the observations, rows [n, n + D) the actions.
void stack_critic_input(const Eigen::Ref<const Eigen::MatrixXd>& obs,
                        const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::MatrixXd& input);

// The critic network {n + D, hidden…, 1} (ReLU, linear output) and the deterministic actor
// {n, hidden…, D} (ReLU, tanh output, scaled by ActionBounds).
MlpOptions critic_network(int obs_size, int action_size, const std::vector<int>& hidden);
MlpOptions deterministic_actor_network(int obs_size, int action_size,
                                       const std::vector<int>& hidden);

// One gradient step of `critic` on L = (1/B) Σ_j (Q(input_j) − y_j)², dL/dQ_j = 2 (Q_j − y_j)/B.
// dq is a 1×B workspace. Returns L (before the step).
double critic_regression_step(Mlp& critic, Optimizer& optimizer,
                              const Eigen::Ref<const Eigen::MatrixXd>& input,
                              const Eigen::VectorXd& targets, Eigen::MatrixXd& dq);

// The training environment of a PolicyLearner and the episode in progress across train() calls.
class OffPolicyEnvironment {
 public:
  explicit OffPolicyEnvironment(std::unique_ptr<ControlEnvironment> env);
  ControlEnvironment& env() { return *env_; }
  const ControlEnvironment& env() const { return *env_; }
  bool needs_reset() const { return needs_reset_; }
  // Starts an episode (the observation becomes the start state).
  void reset(Rng& rng);
  // The observation s of the current step (a copy, valid until the next step()).
  std::span<const double> observation() const { return obs_; }
  // Takes `action` (clipped by the environment), stores the transition in `replay`, and adds the
  // return to `chunk` if the episode ended (then needs_reset() is true). `steps_done` is the
  // learner's step count after this step. Returns true if the episode ended.
  bool step(std::span<const double> action, Rng& rng, ContinuousReplayBuffer& replay,
            long long steps_done, TrainingChunk& chunk);

 private:
  std::unique_ptr<ControlEnvironment> env_;
  std::vector<double> obs_;
  double episode_return_ = 0.0;
  bool needs_reset_ = true;
};

// The sums behind UpdateStats: add() what one update did, mean() at the end of train().
struct UpdateStatsSum {
  long long updates = 0;  // critic updates (each with one actor update unless delayed)
  long long policy_updates = 0;
  double policy_loss = 0.0, value_loss = 0.0, entropy = 0.0, entropy_coefficient = 0.0;
  void add_value_loss(double loss) {
    ++updates;
    value_loss += loss;
  }
  void add_policy_loss(double loss) {
    ++policy_updates;
    policy_loss += loss;
  }
  UpdateStats mean(bool has_entropy) const;  // NaN for quantities without any update
};

}  // namespace rl::deep
