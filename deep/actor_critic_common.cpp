#include "deep/actor_critic_common.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {

ActionBounds::ActionBounds(const ControlEnvironment& env) {
  const int d = env.action_size();
  if (d < 1) {
    throw InvalidOption(
        fmt::format("{} has no continuous actions (action_size() = 0); DDPG, TD3 and SAC need them",
                    env.name()));
  }
  low.resize(d);
  high.resize(d);
  for (int i = 0; i < d; ++i) {
    low[i] = env.action_low(i);
    high[i] = env.action_high(i);
    if (!std::isfinite(low[i]) || !std::isfinite(high[i]) || !(low[i] < high[i])) {
      throw InvalidOption(fmt::format(
          "{}: action component {} has bounds [{}, {}]; they must be finite with low < high",
          env.name(), i, low[i], high[i]));
    }
  }
  center = (high + low) / 2.0;
  half_range = (high - low) / 2.0;
}

void scale_actions(const ActionBounds& bounds, const Eigen::Ref<const Eigen::MatrixXd>& unit,
                   Eigen::MatrixXd& actions) {
  actions.resize(unit.rows(), unit.cols());
  actions = (unit.array().colwise() * bounds.half_range.array()).colwise() +
            bounds.center.array();  // a = c + h ⊙ y
}

void uniform_random_action(const ActionBounds& bounds, Rng& rng, std::span<double> action) {
  for (int i = 0; i < bounds.size(); ++i) {
    action[static_cast<std::size_t>(i)] =
        bounds.low[i] + (bounds.high[i] - bounds.low[i]) * uniform01(rng);
  }
}

void stack_critic_input(const Eigen::Ref<const Eigen::MatrixXd>& obs,
                        const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::MatrixXd& input) {
  input.resize(obs.rows() + actions.rows(), obs.cols());
  input.topRows(obs.rows()) = obs;
  input.bottomRows(actions.rows()) = actions;
}

MlpOptions critic_network(int obs_size, int action_size, const std::vector<int>& hidden) {
  MlpOptions m;
  m.layer_sizes = mlp_layer_sizes(obs_size + action_size, hidden, 1);
  m.hidden = Activation::relu;
  m.output = Activation::identity;
  return m;
}

MlpOptions deterministic_actor_network(int obs_size, int action_size,
                                       const std::vector<int>& hidden) {
  MlpOptions m;
  m.layer_sizes = mlp_layer_sizes(obs_size, hidden, action_size);
  m.hidden = Activation::relu;
  m.output = Activation::tanh;  // y ∈ (−1, 1)^D, then a = c + h ⊙ y
  return m;
}

double critic_regression_step(Mlp& critic, Optimizer& optimizer,
                              const Eigen::Ref<const Eigen::MatrixXd>& input,
                              const Eigen::VectorXd& targets, Eigen::MatrixXd& dq) {
  const Eigen::MatrixXd& q = critic.forward(input);  // 1×B
  const double b = static_cast<double>(q.cols());
  dq.resize(1, q.cols());
  dq = (q - targets.transpose()) * (2.0 / b);  // dL/dQ_j = 2 (Q_j − y_j) / B
  const double loss = (q - targets.transpose()).squaredNorm() / b;
  critic.backward(dq);
  optimizer.step(critic);
  return loss;
}

OffPolicyEnvironment::OffPolicyEnvironment(std::unique_ptr<ControlEnvironment> env)
    : env_(std::move(env)) {
  if (!env_) throw InvalidOption("OffPolicyEnvironment: the environment is null");
  obs_.assign(static_cast<std::size_t>(env_->observation_size()), 0.0);
}

void OffPolicyEnvironment::reset(Rng& rng) {
  const std::span<const double> s = env_->reset(rng);
  std::copy(s.begin(), s.end(), obs_.begin());
  episode_return_ = 0.0;
  needs_reset_ = false;
}

bool OffPolicyEnvironment::step(std::span<const double> action, Rng& rng,
                                ContinuousReplayBuffer& replay, long long steps_done,
                                TrainingChunk& chunk) {
  const ControlStep s = env_->step_continuous(action, rng);
  // The environment clips the action to its bounds; the agents' actions are already inside them.
  replay.add({.obs = obs_,
              .action = action,
              .reward = s.reward,
              .next_obs = s.observation,
              .terminated = s.terminated,
              .truncated = s.truncated});
  episode_return_ += s.reward;
  std::copy(s.observation.begin(), s.observation.end(), obs_.begin());
  if (s.terminated || s.truncated) {
    chunk.episode_returns.push_back(episode_return_);
    chunk.episode_ends.push_back(steps_done);
    needs_reset_ = true;
    return true;
  }
  return false;
}

UpdateStats UpdateStatsSum::mean(bool has_entropy) const {
  UpdateStats s;
  s.updates = updates;
  if (updates > 0) s.value_loss = value_loss / static_cast<double>(updates);
  if (policy_updates > 0) {
    s.policy_loss = policy_loss / static_cast<double>(policy_updates);
    if (has_entropy) {
      s.entropy = entropy / static_cast<double>(policy_updates);
      s.entropy_coefficient = entropy_coefficient / static_cast<double>(policy_updates);
    }
  }
  return s;
}

}  // namespace rl::deep
