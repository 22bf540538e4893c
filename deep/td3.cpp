#include "deep/td3.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environments.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {
namespace {

const Td3Options& checked(const Td3Options& o) {
  const OptionCheck check("Td3Options");
  check.hidden_sizes("hidden", o.hidden);
  check.positive("actor_learning_rate", o.actor_learning_rate);
  check.positive("critic_learning_rate", o.critic_learning_rate);
  check.unit("gamma", o.gamma);
  check.unit("tau", o.tau);
  check.at_least("batch_size", o.batch_size, 1);
  check.at_least("buffer_size", o.buffer_size, o.batch_size);
  check.at_least("start_steps", o.start_steps, 0);
  check.at_least("update_after", o.update_after, o.batch_size);
  check.non_negative("action_noise", o.action_noise);
  check.at_least("policy_delay", o.policy_delay, 1);
  check.non_negative("target_noise", o.target_noise);
  check.non_negative("noise_clip", o.noise_clip);
  return o;
}

}  // namespace

Td3::Td3(const Td3Options& options, Rng& rng)
    : Td3(make_control_environment(checked(options).environment), options, rng) {}

Td3::Td3(std::unique_ptr<ControlEnvironment> env, const Td3Options& options, Rng& rng)
    : options_(checked(options)),
      env_(std::move(env)),
      bounds_(env_.env()),
      actor_(deterministic_actor_network(env_.env().observation_size(), bounds_.size(),
                                         options.hidden),
             rng),
      critic1_(critic_network(env_.env().observation_size(), bounds_.size(), options.hidden), rng),
      critic2_(critic_network(env_.env().observation_size(), bounds_.size(), options.hidden), rng),
      target_actor_(actor_),
      target_critic1_(critic1_),
      target_critic2_(critic2_),
      actor_optimizer_(actor_.num_parameters(), {.learning_rate = options.actor_learning_rate}),
      critic1_optimizer_(critic1_.num_parameters(),
                         {.learning_rate = options.critic_learning_rate}),
      critic2_optimizer_(critic2_.num_parameters(),
                         {.learning_rate = options.critic_learning_rate}),
      replay_(options.buffer_size, env_.env().observation_size(), bounds_.size()),
      batch_(env_.env().observation_size(), bounds_.size(), options.batch_size),
      exploration_(bounds_.size(), options.action_noise),
      action_(static_cast<std::size_t>(bounds_.size()), 0.0) {
  resize_workspace(options.batch_size);
}

void Td3::resize_workspace(int batch) {
  const int n = env_.env().observation_size();
  const int d = bounds_.size();
  critic_input_.resize(n + d, batch);
  actions_.resize(d, batch);
  next_actions_.resize(d, batch);
  noise_.resize(d, batch);
  dq_.resize(1, batch);
  dactor_.resize(d, batch);
  y_.resize(batch);
}

// ---- acting ----------------------------------------------------------------------------------

void Td3::mean_action(std::span<const double> obs, std::span<double> action) const {
  const Eigen::VectorXd& y = actor_.predict(as_vector(obs), predict_buffer_);
  for (int i = 0; i < bounds_.size(); ++i) {
    action[static_cast<std::size_t>(i)] = bounds_.center[i] + bounds_.half_range[i] * y[i];
  }
}

void Td3::explore_action(std::span<const double> obs, Rng& rng, std::span<double> action) {
  mean_action(obs, action);
  const Eigen::VectorXd& n = exploration_.sample(rng);
  for (int i = 0; i < bounds_.size(); ++i) {
    double& a = action[static_cast<std::size_t>(i)];
    a = std::clamp(a + bounds_.half_range[i] * n[i], bounds_.low[i], bounds_.high[i]);
  }
}

int Td3::test_action(std::span<const double> obs, std::span<double> action) {
  mean_action(obs, action);
  return 0;
}

double Td3::q_value(std::span<const double> obs, std::span<const double> action) const {
  single_input_.resize(static_cast<Eigen::Index>(obs.size() + action.size()));
  single_input_ << as_vector(obs), as_vector(action);
  const double q1 = critic1_.predict(single_input_, predict_buffer_)[0];
  return std::min(q1, critic2_.predict(single_input_, predict_buffer_)[0]);
}

// ---- learning --------------------------------------------------------------------------------

void Td3::compute_targets(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& noise,
                          Eigen::VectorXd& targets) {
  if (noise.rows() != bounds_.size() || noise.cols() != batch.size()) {
    throw std::invalid_argument(
        fmt::format("Td3: the smoothing noise is {}×{}, the batch needs {}×{}", noise.rows(),
                    noise.cols(), bounds_.size(), batch.size()));
  }
  scale_actions(bounds_, target_actor_.forward(batch.next_obs), next_actions_);  // μ_θ′(s′)
  // Target policy smoothing: ã = clip(μ_θ′(s′) + clip(σ̃ ε, −c, c), low, high), in half ranges.
  for (Eigen::Index j = 0; j < next_actions_.cols(); ++j) {
    for (Eigen::Index i = 0; i < next_actions_.rows(); ++i) {
      const double eps = std::clamp(options_.target_noise * noise(i, j), -options_.noise_clip,
                                    options_.noise_clip);
      next_actions_(i, j) = std::clamp(next_actions_(i, j) + bounds_.half_range[i] * eps,
                                       bounds_.low[i], bounds_.high[i]);
    }
  }
  stack_critic_input(batch.next_obs, next_actions_, critic_input_);
  const Eigen::MatrixXd& q1 = target_critic1_.forward(critic_input_);
  const Eigen::MatrixXd& q2 = target_critic2_.forward(critic_input_);
  // Clipped double Q: y = r + γ (1 − terminated) min(Q_φ1′, Q_φ2′)(s′, ã).
  targets = batch.rewards.array() + options_.gamma * (1.0 - batch.terminated.array()) *
                                        q1.row(0).cwiseMin(q2.row(0)).transpose().array();
}

double Td3::actor_loss(const Eigen::MatrixXd& obs) {
  scale_actions(bounds_, actor_.forward(obs), actions_);  // a = c + h ⊙ μ_θ(s)
  stack_critic_input(obs, actions_, critic_input_);
  return -critic1_.forward(critic_input_).mean();  // the paper uses Q_φ1 for the actor
}

double Td3::actor_gradient(const Eigen::MatrixXd& obs) {
  const double loss = actor_loss(obs);
  const Eigen::Index b = obs.cols();
  const int n = env_.env().observation_size();
  dq_.setConstant(1, b, -1.0 / static_cast<double>(b));  // dL/dQ_φ1 = −1/B
  critic1_.backward(dq_);
  dactor_ = critic1_.input_gradient().bottomRows(critic1_.input_size() - n).array().colwise() *
            bounds_.half_range.array();  // dL/dy = h ⊙ dL/da
  actor_.backward(dactor_);
  return loss;
}

void Td3::update_targets() {
  target_actor_.soft_update(actor_, options_.tau);
  target_critic1_.soft_update(critic1_, options_.tau);
  target_critic2_.soft_update(critic2_, options_.tau);
}

Td3Update Td3::update(const ContinuousReplayBatch& batch, Rng& rng) {
  if (batch.size() != y_.size()) resize_workspace(batch.size());
  for (Eigen::Index j = 0; j < noise_.cols(); ++j) {
    for (Eigen::Index i = 0; i < noise_.rows(); ++i) noise_(i, j) = standard_normal(rng);
  }
  return update(batch, noise_);
}

Td3Update Td3::update(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& smoothing_noise) {
  if (batch.size() != y_.size()) resize_workspace(batch.size());
  Td3Update u;
  // 1. Both critics towards the clipped double-Q target.
  compute_targets(batch, smoothing_noise, y_);
  u.mean_target = y_.mean();
  stack_critic_input(batch.obs, batch.actions, critic_input_);
  u.critic1_loss = critic_regression_step(critic1_, critic1_optimizer_, critic_input_, y_, dq_);
  u.critic2_loss = critic_regression_step(critic2_, critic2_optimizer_, critic_input_, y_, dq_);
  u.critic_loss = 0.5 * (u.critic1_loss + u.critic2_loss);
  ++updates_;
  // 2. Every policy_delay updates: the actor along ∇_a Q_φ1, then the targets.
  if (updates_ % options_.policy_delay == 0) {
    u.actor_loss = actor_gradient(batch.obs);
    actor_optimizer_.step(actor_);
    update_targets();
    u.actor_updated = true;
    ++actor_updates_;
  }
  return u;
}

TrainingChunk Td3::train(long long steps, Rng& rng) {
  TrainingChunk chunk;
  UpdateStatsSum sums;
  for (long long k = 0; k < steps; ++k) {
    if (env_.needs_reset()) env_.reset(rng);
    if (steps_ < options_.start_steps) {
      uniform_random_action(bounds_, rng, action_);
    } else {
      explore_action(env_.observation(), rng, action_);
    }
    ++steps_;
    env_.step(action_, rng, replay_, steps_, chunk);
    ++chunk.steps;
    if (steps_ >= options_.update_after) {
      replay_.sample(batch_, rng);
      const Td3Update u = update(batch_, rng);
      sums.add_value_loss(u.critic_loss);
      if (u.actor_updated) sums.add_policy_loss(u.actor_loss);
    }
  }
  chunk.stats = sums.mean(false);
  chunk.stats.updates = sums.policy_updates;  // UpdateStats::updates counts actor steps
  return chunk;
}

}  // namespace rl::deep
