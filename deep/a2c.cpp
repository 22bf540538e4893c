#include "deep/a2c.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "deep/option_check.hpp"

namespace rl::deep {
namespace {

const A2cOptions& checked(const A2cOptions& o) {
  const OptionCheck check("A2cOptions");
  check.at_least("num_envs", o.num_envs, 1);
  check.at_least("num_steps", o.num_steps, 1);
  check.hidden_sizes("hidden_sizes", o.hidden_sizes);
  check.unit("gamma", o.gamma);
  check.unit("gae_lambda", o.gae_lambda);
  check.positive("learning_rate", o.learning_rate);
  if (!(o.rmsprop_decay >= 0.0 && o.rmsprop_decay < 1.0)) {
    check.fail("rmsprop_decay", fmt::format("{}", o.rmsprop_decay), "[0, 1)");
  }
  check.positive("optimizer_epsilon", o.optimizer_epsilon);
  check.non_negative("value_coefficient", o.value_coefficient);
  check.non_negative("entropy_coefficient", o.entropy_coefficient);
  check.non_negative("max_grad_norm (0: no clipping)", o.max_grad_norm);
  check.positive("value_learning_rate", o.value_learning_rate);
  if (!(o.initial_log_std >= -20.0 && o.initial_log_std <= 2.0)) {
    check.fail("initial_log_std", fmt::format("{}", o.initial_log_std), "[-20, 2]");
  }
  if (!(o.policy_output_scale > 0.0 && o.policy_output_scale <= 1.0)) {
    check.fail("policy_output_scale", fmt::format("{}", o.policy_output_scale), "(0, 1]");
  }
  return o;
}

std::unique_ptr<Optimizer> make_optimizer(const A2cOptions& o, Eigen::Index n, double lr) {
  if (o.optimizer == A2cOptimizer::rmsprop) {
    return std::make_unique<RmsProp>(
        n, RmsPropOptions{
               .learning_rate = lr, .decay = o.rmsprop_decay, .epsilon = o.optimizer_epsilon});
  }
  return std::make_unique<Adam>(n,
                                AdamOptions{.learning_rate = lr, .epsilon = o.optimizer_epsilon});
}

}  // namespace

A2c::A2c(const A2cOptions& options, Rng& rng)
    : options_(checked(options)),
      collector_(options_.environment, options_.num_envs, options_.num_steps,
                 options_.continuous_actions),
      policy_(policy_options_for(collector_.environment(0), options_.continuous_actions,
                                 options_.hidden_sizes, options_.hidden, options_.initial_log_std,
                                 options_.policy_output_scale),
              rng),
      value_(MlpOptions{.layer_sizes =
                            mlp_layer_sizes(policy_.observation_size(), options_.hidden_sizes, 1),
                        .hidden = options_.hidden},
             rng) {
  const double value_lr =
      options_.separate_optimizers ? options_.value_learning_rate : options_.learning_rate;
  policy_optimizer_ =
      make_optimizer(options_, policy_.network().num_parameters(), options_.learning_rate);
  if (policy_.continuous()) {
    log_std_optimizer_ = make_optimizer(options_, policy_.log_std().size(), options_.learning_rate);
  }
  value_optimizer_ = make_optimizer(options_, value_.num_parameters(), value_lr);
  const int n = options_.num_envs * options_.num_steps;
  log_prob_weights_.setZero(n);
  entropy_weights_.setZero(n);
  value_gradient_.setZero(1, n);
  normalized_.resize(static_cast<std::size_t>(n));
}

A2cLoss A2c::loss_and_gradients(const OnPolicyBatch& batch) {
  const Eigen::Index n = batch.size();
  const double inv_n = 1.0 / static_cast<double>(n);
  if (log_prob_weights_.size() != n) {
    log_prob_weights_.resize(n);
    entropy_weights_.resize(n);
    value_gradient_.resize(1, n);
  }
  A2cLoss loss;

  // Actor: L_π = −(1/N) Σ Â_j log π(a_j|s_j) − c_e (1/N) Σ H_j  (policy gradient theorem with a
  // baseline, S&B eq. 13.11; Mnih et al. 2016, Algorithm S3)
  const Eigen::VectorXd& log_probs = policy_.evaluate(batch.obs, batch.actions);
  log_prob_weights_ = batch.advantages * inv_n;
  entropy_weights_.setConstant(options_.entropy_coefficient * inv_n);
  loss.policy_loss = -log_prob_weights_.dot(log_probs);
  loss.entropy = policy_.entropies().mean();
  policy_.backward(log_prob_weights_, entropy_weights_);

  // Critic: L_V = (1/N) Σ (V(s_j) − R_j)², scaled by c_v when both share one loss
  const Eigen::MatrixXd& v = value_.forward(batch.obs);
  const double coefficient = options_.separate_optimizers ? 1.0 : options_.value_coefficient;
  value_gradient_ = (v.row(0) - batch.returns.transpose()) * (2.0 * coefficient * inv_n);
  loss.value_loss = (v.row(0) - batch.returns.transpose()).squaredNorm() * inv_n;
  value_.backward(value_gradient_);

  loss.total = loss.policy_loss + options_.value_coefficient * loss.value_loss -
               options_.entropy_coefficient * loss.entropy;
  return loss;
}

A2cLoss A2c::update(const OnPolicyBatch& batch) {
  A2cLoss loss = loss_and_gradients(batch);
  Eigen::VectorXd& policy_grad = policy_.network().gradients();
  Eigen::VectorXd& log_std_grad = policy_.log_std_gradient();  // empty for discrete actions
  Eigen::VectorXd& value_grad = value_.gradients();
  const double max_norm = options_.max_grad_norm > 0.0 ? options_.max_grad_norm
                                                       : std::numeric_limits<double>::infinity();
  if (options_.separate_optimizers) {
    loss.grad_norm = clip_joint_gradient_norm({&policy_grad, &log_std_grad}, max_norm);
    clip_joint_gradient_norm({&value_grad}, max_norm);
  } else {
    loss.grad_norm = clip_joint_gradient_norm({&policy_grad, &log_std_grad, &value_grad}, max_norm);
  }
  policy_optimizer_->step(policy_.network());
  if (log_std_optimizer_) log_std_optimizer_->step(policy_.log_std(), log_std_grad);
  value_optimizer_->step(value_);
  ++updates_;
  return loss;
}

TrainingChunk A2c::train(long long steps, Rng& rng) {
  TrainingChunk chunk;
  const long long k = options_.num_envs;
  long long sync_steps = (std::max(steps, 0LL) + k - 1) / k;
  double policy_loss = 0.0, value_loss = 0.0, entropy = 0.0;
  while (sync_steps > 0) {
    const int taken = collector_.collect(
        policy_, value_, rng, static_cast<int>(std::min<long long>(sync_steps, INT_MAX)));
    sync_steps -= taken;
    chunk.steps += taken * k;
    for (std::size_t e = 0; e < collector_.finished_returns().size(); ++e) {
      chunk.episode_returns.push_back(collector_.finished_returns()[e]);
      chunk.episode_ends.push_back(collector_.finished_steps()[e] * k);
    }
    if (!collector_.full()) continue;
    collector_.compute_advantages(options_.gamma, options_.gae_lambda);
    OnPolicyBatch& batch = collector_.batch();
    if (options_.normalize_advantages) {
      for (std::size_t j = 0; j < normalized_.size(); ++j)
        normalized_[j] = batch.advantages(static_cast<Eigen::Index>(j));
      normalize_advantages(normalized_);
      for (std::size_t j = 0; j < normalized_.size(); ++j)
        batch.advantages(static_cast<Eigen::Index>(j)) = normalized_[j];
    }
    const A2cLoss loss = update(batch);
    policy_loss += loss.policy_loss;
    value_loss += loss.value_loss;
    entropy += loss.entropy;
    ++chunk.stats.updates;
  }
  if (chunk.stats.updates > 0) {
    const double u = static_cast<double>(chunk.stats.updates);
    chunk.stats.policy_loss = policy_loss / u;
    chunk.stats.value_loss = value_loss / u;
    chunk.stats.entropy = entropy / u;
  }
  return chunk;
}

}  // namespace rl::deep
