// A stochastic policy π_θ(a|s): an Mlp whose output parameterises a policy head
// (deep/policy_heads.hpp), shared by the on-policy learners (A2C, PPO; REINFORCE can use it too).
//
//   - discrete actions: the network outputs K logits z, π(·|s) = softmax(z);
//   - continuous actions: the network outputs the mean μ(s) of a diagonal Gaussian whose log σ is
//     a state-independent parameter vector (one entry per action dimension), as in the PPO
//     paper's continuous-control setup (Schulman et al. 2017, §6.1). No tanh squash: the
//     environment clips the action to its bounds (ControlEnvironment::step_continuous).
//
// Actions of a batch are one matrix with a column per sample (deep/mlp.hpp's layout): D rows for
// continuous actions, one row holding the action index (an exact small integer) for discrete.
//
// Training, for a batch of N (observation, action) pairs:
//   policy.evaluate(obs, actions);                  // log π(a_j|s_j) and H_j, forward pass cached
//   policy.backward(w, e);                          // gradients of L = −Σ_j w_j log π_j − Σ_j e_j
//   H_j adam.step(policy.network());                    // and the log σ vector (continuous) with
//   adam_log_std.step(policy.log_std(), policy.log_std_gradient());
// so REINFORCE passes w_j = G_j / N, A2C w_j = A_j / N, and the entropy bonus c·H is e_j = c / N.
// The per-sample formulas (∂ log π/∂z = onehot(a) − π, ∂H/∂z_i = −π_i (log π_i + H),
// ∂ log π/∂μ = (u − μ)/σ², ∂ log π/∂ log σ = z² − 1, ∂H/∂ log σ = 1) are those of
// deep/policy_heads.hpp, computed here in preallocated buffers.
//
// Acting (act, test_action) works on one observation through Mlp::predict with a member buffer:
// nothing is allocated. evaluate() and backward() allocate nothing at a fixed batch size.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "deep/control_environment.hpp"
#include "deep/mlp.hpp"

namespace rl::deep {

struct StochasticPolicyOptions {
  // {observation size, hidden..., outputs}: outputs = the number of actions (discrete) or the
  // action dimension (continuous). ≥ 2 entries, all ≥ 1; discrete needs ≥ 2 actions.
  std::vector<int> layer_sizes = {4, 64, 64, 2};
  Activation hidden = Activation::tanh;
  bool continuous = false;       // false: categorical over logits; true: diagonal Gaussian
  double initial_log_std = 0.0;  // continuous: log σ at the start (finite, in [−20, 2])
  // The last layer's initial weights are multiplied by this (in (0, 1]): 0.01 makes the initial
  // policy nearly uniform (discrete) or centred (continuous), as the PPO/A2C implementations
  // (OpenAI baselines, CleanRL, SB3) do with their 0.01-gain orthogonal initialisation.
  double output_scale = 0.01;
};

// The options of a policy for `env`: the hidden layers on top of its observation, then K logits
// (discrete actions) or the D-dimensional Gaussian mean (continuous actions).
StochasticPolicyOptions policy_options_for(const ControlEnvironment& env, bool continuous,
                                           const std::vector<int>& hidden_sizes, Activation hidden,
                                           double initial_log_std, double output_scale);

// One sampled action.
struct PolicySample {
  int action = 0;         // discrete: the action index (continuous: 0)
  double log_prob = 0.0;  // log π(a|s)
};

class StochasticPolicy {
 public:
  // Validates the options (rl::InvalidOption naming the option) and initialises the network from
  // rng (deep/mlp.hpp's initialisation, last layer scaled by output_scale).
  StochasticPolicy(const StochasticPolicyOptions& options, Rng& rng);

  bool continuous() const { return options_.continuous; }
  int observation_size() const { return net_.input_size(); }
  int num_actions() const { return continuous() ? 0 : net_.output_size(); }  // K (discrete)
  int action_size() const { return continuous() ? net_.output_size() : 0; }  // D (continuous)
  int action_rows() const { return continuous() ? net_.output_size() : 1; }  // rows of a batch

  // ---- acting, one observation, no allocation ----
  // Samples a ~ π(·|obs). Discrete: one uniform01 draw and inversion of the CDF (as
  // categorical_sample). Continuous: u_i = μ_i + σ_i ε_i with ε_i = standard_normal(rng), i in
  // order (as gaussian_sample), written to `action` (action_size() entries; empty for discrete).
  PolicySample act(std::span<const double> obs, Rng& rng, std::span<double> action);
  // Without exploration: argmax of the logits (the first of equal values), returned; or the mean
  // μ(obs) written to `action` (then the return value is 0).
  int test_action(std::span<const double> obs, std::span<double> action);

  // ---- training on a batch ----
  // Forward pass of obs (observation_size()×N) and the log-probabilities and entropies of
  // actions (action_rows()×N). Returns log_probs(); the pass is cached for backward().
  // Throws rl::InvalidOption for mismatched shapes or a discrete action outside [0, K).
  const Eigen::VectorXd& evaluate(const Eigen::Ref<const Eigen::MatrixXd>& obs,
                                  const Eigen::Ref<const Eigen::MatrixXd>& actions);
  const Eigen::VectorXd& log_probs() const { return log_probs_; }  // log π(a_j|s_j), N entries
  const Eigen::VectorXd& entropies() const { return entropies_; }  // H(π(·|s_j)), N entries
  const Eigen::MatrixXd& output() const { return net_.output(); }  // logits or means, of evaluate

  // For the batch of the last evaluate(): OVERWRITES network().gradients() and
  // log_std_gradient() with the gradient of
  //   L = −Σ_j log_prob_weights_j · log π(a_j|s_j) − Σ_j entropy_weights_j · H_j
  // (N entries each). output_gradient() holds dL/d(network output).
  void backward(const Eigen::Ref<const Eigen::VectorXd>& log_prob_weights,
                const Eigen::Ref<const Eigen::VectorXd>& entropy_weights);
  const Eigen::MatrixXd& output_gradient() const { return output_gradient_; }

  // ---- parameters ----
  Mlp& network() { return net_; }
  const Mlp& network() const { return net_; }
  // log σ (continuous: action_size() entries; discrete: empty) and its gradient.
  Eigen::VectorXd& log_std() { return log_std_; }
  const Eigen::VectorXd& log_std() const { return log_std_; }
  Eigen::VectorXd& log_std_gradient() { return log_std_grad_; }
  const Eigen::VectorXd& log_std_gradient() const { return log_std_grad_; }
  const StochasticPolicyOptions& options() const { return options_; }

 private:
  void resize_workspace(Eigen::Index n);

  StochasticPolicyOptions options_;
  Mlp net_;
  Eigen::VectorXd log_std_;
  Eigen::VectorXd log_std_grad_;
  // Acting buffers.
  PredictBuffer predict_buffer_;
  Eigen::VectorXd probs_;  // K, π(·|s) of one observation
  // Batch buffers, sized for the batch of the last evaluate().
  Eigen::VectorXd log_probs_;
  Eigen::VectorXd entropies_;
  Eigen::MatrixXd head_;     // K×N log π(i|s_j) (discrete) or D×N z = (u − μ)/σ (continuous)
  Eigen::MatrixXd actions_;  // action_rows()×N, a copy of the last evaluate()'s actions
  Eigen::MatrixXd output_gradient_;  // dL/d(output)
};

}  // namespace rl::deep
