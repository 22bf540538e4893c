#include "deep/ddpg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environments.hpp"

namespace rl::deep {
namespace {

const DdpgOptions& checked(const DdpgOptions& o) {
  const OptionCheck check("DdpgOptions");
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
  return o;
}

}  // namespace

Ddpg::Ddpg(const DdpgOptions& options, Rng& rng)
    : Ddpg(make_control_environment(checked(options).environment), options, rng) {}

Ddpg::Ddpg(std::unique_ptr<ControlEnvironment> env, const DdpgOptions& options, Rng& rng)
    : options_(checked(options)),
      env_(std::move(env)),
      bounds_(env_.env()),
      actor_(deterministic_actor_network(env_.env().observation_size(), bounds_.size(),
                                         options.hidden),
             rng),
      critic_(critic_network(env_.env().observation_size(), bounds_.size(), options.hidden), rng),
      target_actor_(actor_),
      target_critic_(critic_),
      actor_optimizer_(actor_.num_parameters(), {.learning_rate = options.actor_learning_rate}),
      critic_optimizer_(critic_.num_parameters(), {.learning_rate = options.critic_learning_rate}),
      replay_(options.buffer_size, env_.env().observation_size(), bounds_.size()),
      batch_(env_.env().observation_size(), bounds_.size(), options.batch_size),
      gaussian_(bounds_.size(), options.action_noise),
      ou_(bounds_.size(), options.ou),
      action_(static_cast<std::size_t>(bounds_.size()), 0.0) {
  resize_workspace(options.batch_size);
}

void Ddpg::resize_workspace(int batch) {
  const int n = env_.env().observation_size();
  const int d = bounds_.size();
  critic_input_.resize(n + d, batch);
  actions_.resize(d, batch);
  dq_.resize(1, batch);
  dactor_.resize(d, batch);
  y_.resize(batch);
}

// ---- acting ----------------------------------------------------------------------------------

void Ddpg::mean_action(std::span<const double> obs, std::span<double> action) const {
  const Eigen::VectorXd& y = actor_.predict(as_vector(obs), predict_buffer_);  // tanh outputs
  for (int i = 0; i < bounds_.size(); ++i) {
    action[static_cast<std::size_t>(i)] = bounds_.center[i] + bounds_.half_range[i] * y[i];
  }
}

void Ddpg::explore_action(std::span<const double> obs, Rng& rng, std::span<double> action) {
  mean_action(obs, action);
  const Eigen::VectorXd& n =
      options_.noise == NoiseType::gaussian ? gaussian_.sample(rng) : ou_.sample(rng);
  for (int i = 0; i < bounds_.size(); ++i) {
    double& a = action[static_cast<std::size_t>(i)];
    a = std::clamp(a + bounds_.half_range[i] * n[i], bounds_.low[i], bounds_.high[i]);
  }
}

int Ddpg::test_action(std::span<const double> obs, std::span<double> action) {
  mean_action(obs, action);
  return 0;
}

double Ddpg::q_value(std::span<const double> obs, std::span<const double> action) const {
  single_input_.resize(static_cast<Eigen::Index>(obs.size() + action.size()));
  single_input_ << as_vector(obs), as_vector(action);
  return critic_.predict(single_input_, predict_buffer_)[0];
}

// ---- learning --------------------------------------------------------------------------------

const Eigen::MatrixXd& Ddpg::actor_actions(const Eigen::MatrixXd& obs) {
  scale_actions(bounds_, actor_.forward(obs), actions_);  // a = c + h ⊙ tanh(·)
  return actions_;
}

void Ddpg::compute_targets(const ContinuousReplayBatch& batch, Eigen::VectorXd& targets) {
  scale_actions(bounds_, target_actor_.forward(batch.next_obs), actions_);  // μ_θ′(s′)
  stack_critic_input(batch.next_obs, actions_, critic_input_);
  const Eigen::MatrixXd& next_q = target_critic_.forward(critic_input_);  // Q_φ′(s′, μ_θ′(s′))
  // y = r + γ (1 − terminated) Q_φ′(s′, μ_θ′(s′)): truncation does not stop the bootstrap.
  targets = batch.rewards.array() +
            options_.gamma * (1.0 - batch.terminated.array()) * next_q.row(0).transpose().array();
}

double Ddpg::actor_loss(const Eigen::MatrixXd& obs) {
  stack_critic_input(obs, actor_actions(obs), critic_input_);
  return -critic_.forward(critic_input_).mean();  // −(1/B) Σ_j Q_φ(s_j, μ_θ(s_j))
}

double Ddpg::actor_gradient(const Eigen::MatrixXd& obs) {
  const double loss = actor_loss(obs);
  const Eigen::Index b = obs.cols();
  const int n = env_.env().observation_size();
  // dL/dQ_j = −1/B; the critic's backward gives dL/d[s; a], whose rows [n, n + D) are dL/da.
  dq_.setConstant(1, b, -1.0 / static_cast<double>(b));
  critic_.backward(dq_);  // (overwrites the critic's gradients; its step is already done)
  // a = c + h ⊙ y: dL/dy = h ⊙ dL/da, then backward through the actor (its tanh included).
  dactor_ = critic_.input_gradient().bottomRows(critic_.input_size() - n).array().colwise() *
            bounds_.half_range.array();
  actor_.backward(dactor_);
  return loss;
}

void Ddpg::update_targets() {
  target_actor_.soft_update(actor_, options_.tau);  // θ′ ← τ θ + (1 − τ) θ′
  target_critic_.soft_update(critic_, options_.tau);
}

DdpgUpdate Ddpg::update(const ContinuousReplayBatch& batch) {
  if (batch.size() != y_.size()) resize_workspace(batch.size());
  DdpgUpdate u;
  // 1. Critic: one step of (1/B) Σ (Q_φ(s, a) − y)² towards the targets of the target networks.
  compute_targets(batch, y_);
  u.mean_target = y_.mean();
  stack_critic_input(batch.obs, batch.actions, critic_input_);
  u.critic_loss = critic_regression_step(critic_, critic_optimizer_, critic_input_, y_, dq_);
  u.mean_q = critic_.output().mean();
  // 2. Actor: one step along the deterministic policy gradient (with the updated critic).
  u.actor_loss = actor_gradient(batch.obs);
  actor_optimizer_.step(actor_);
  // 3. Targets: Polyak averaging.
  update_targets();
  ++updates_;
  return u;
}

TrainingChunk Ddpg::train(long long steps, Rng& rng) {
  TrainingChunk chunk;
  UpdateStatsSum sums;
  for (long long k = 0; k < steps; ++k) {
    if (env_.needs_reset()) {
      env_.reset(rng);
      ou_.reset();
    }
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
      const DdpgUpdate u = update(batch_);
      sums.add_value_loss(u.critic_loss);
      sums.add_policy_loss(u.actor_loss);
    }
  }
  chunk.stats = sums.mean(false);
  return chunk;
}

}  // namespace rl::deep
