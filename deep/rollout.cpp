#include "deep/rollout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "deep/control_environments.hpp"

namespace rl::deep {
namespace {

void check_sizes(int num_envs, int num_steps) {
  if (num_envs < 1) {
    throw InvalidOption(fmt::format("RolloutCollector: num_envs must be >= 1, got {}", num_envs));
  }
  if (num_steps < 1) {
    throw InvalidOption(fmt::format("RolloutCollector: num_steps must be >= 1, got {}", num_steps));
  }
}

// The rollout of environment k written into r (sizes kept from one call to the next).
void fill_rollout(const RolloutCollector& c, int k, Rollout& r) {
  const int n = c.num_steps();
  const int envs = c.num_envs();
  const auto steps = static_cast<std::size_t>(n);
  r.rewards.resize(steps);
  r.values.resize(steps);
  r.terminated.resize(steps);
  r.truncated.resize(steps);
  r.next_values.resize(steps);
  for (int t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    const int j = t * envs + k;
    r.rewards[i] = c.rewards()(j);
    r.values[i] = c.values()(j);
    r.terminated[i] = c.terminated()[static_cast<std::size_t>(j)];
    r.truncated[i] = c.truncated()[static_cast<std::size_t>(j)];
  }
  r.last_value = c.last_values()(k);
  // V(s′_t): 0 after a termination, the final state's value after a truncation, else the value
  // of the next step's state (or of the state after the last step).
  for (int t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    if (r.terminated[i]) {
      r.next_values[i] = 0.0;
    } else if (r.truncated[i]) {
      r.next_values[i] = c.truncation_values()(t * envs + k);
    } else {
      r.next_values[i] = t + 1 < n ? r.values[i + 1] : r.last_value;
    }
  }
}

}  // namespace

void OnPolicyBatch::resize(int observation_size, int action_rows, int n) {
  obs.setZero(observation_size, n);
  actions.setZero(action_rows, n);
  log_probs.setZero(n);
  advantages.setZero(n);
  returns.setZero(n);
}

RolloutCollector::RolloutCollector(std::string_view environment_id, int num_envs, int num_steps,
                                   bool continuous)
    : num_envs_(num_envs), num_steps_(num_steps), continuous_(continuous) {
  check_sizes(num_envs, num_steps);
  for (int k = 0; k < num_envs; ++k) envs_.push_back(make_control_environment(environment_id));
  setup(envs_[0]->observation_size(), continuous ? envs_[0]->action_size() : 1);
}

RolloutCollector::RolloutCollector(const EnvironmentFactory& factory, int num_envs, int num_steps,
                                   bool continuous)
    : num_envs_(num_envs), num_steps_(num_steps), continuous_(continuous) {
  check_sizes(num_envs, num_steps);
  if (!factory) throw InvalidOption("RolloutCollector: the environment factory is empty");
  for (int k = 0; k < num_envs; ++k) envs_.push_back(factory());
  setup(envs_[0]->observation_size(), continuous ? envs_[0]->action_size() : 1);
}

void RolloutCollector::setup(int observation_size, int action_rows) {
  if (continuous_ && envs_[0]->action_size() < 1) {
    throw InvalidOption(fmt::format(
        "RolloutCollector: continuous actions need an environment with action_size() >= 1; {} "
        "has none",
        envs_[0]->name()));
  }
  const int n = num_steps_ * num_envs_;
  batch_.resize(observation_size, action_rows, n);
  rewards_.setZero(n);
  values_.setZero(n);
  truncation_values_.setZero(n);
  last_values_.setZero(num_envs_);
  terminated_.assign(static_cast<std::size_t>(n), false);
  truncated_.assign(static_cast<std::size_t>(n), false);
  current_obs_.setZero(observation_size, num_envs_);
  running_return_.assign(static_cast<std::size_t>(num_envs_), 0.0);
  action_.assign(static_cast<std::size_t>(std::max(action_rows, 1)), 0.0);
  env_rollouts_.resize(static_cast<std::size_t>(num_envs_));
  finished_returns_.reserve(1024);
  finished_steps_.reserve(1024);
}

int RolloutCollector::collect(StochasticPolicy& policy, const Mlp& value, Rng& rng,
                              int max_sync_steps) {
  if (policy.observation_size() != current_obs_.rows() ||
      value.input_size() != policy.observation_size() || value.output_size() != 1 ||
      policy.continuous() != continuous_ || policy.action_rows() != batch_.actions.rows()) {
    throw InvalidOption(
        "RolloutCollector::collect: the policy and value networks do not fit the environments "
        "(observation size, action kind and size, one value output)");
  }
  finished_returns_.clear();
  finished_steps_.clear();
  if (full()) clear();
  const std::span<double> action(action_.data(),
                                 continuous_ ? static_cast<std::size_t>(policy.action_size()) : 0);
  int taken = 0;
  while (taken < max_sync_steps && !full()) {
    const int t = filled_;
    for (int k = 0; k < num_envs_; ++k) {
      ControlEnvironment& env = *envs_[static_cast<std::size_t>(k)];
      if (env.episode_over()) {  // before the first step only: ends reset below
        const std::span<const double> first = env.reset(rng);
        current_obs_.col(k) = as_vector(first);
      }
      const int j = t * num_envs_ + k;
      const std::span<const double> obs(current_obs_.col(k).data(),
                                        static_cast<std::size_t>(current_obs_.rows()));
      batch_.obs.col(j) = current_obs_.col(k);
      values_(j) = value.predict(current_obs_.col(k), value_buffer_)(0);  // V(s_t)
      const PolicySample sample = policy.act(obs, rng, action);           // a_t ~ π(·|s_t)
      batch_.log_probs(j) = sample.log_prob;
      ControlStep s;
      if (continuous_) {
        for (std::size_t i = 0; i < action.size(); ++i) {
          batch_.actions(static_cast<Eigen::Index>(i), j) = action[i];
        }
        s = env.step_continuous(action, rng);
      } else {
        batch_.actions(0, j) = sample.action;
        s = env.step(sample.action, rng);
      }
      rewards_(j) = s.reward;
      terminated_[static_cast<std::size_t>(j)] = s.terminated;
      truncated_[static_cast<std::size_t>(j)] = s.truncated && !s.terminated;
      truncation_values_(j) = 0.0;
      running_return_[static_cast<std::size_t>(k)] += s.reward;
      if (s.truncated && !s.terminated) {  // bootstrap from the final state: V(s′_t)
        truncation_values_(j) = value.predict(as_vector(s.observation), value_buffer_)(0);
      }
      if (s.terminated || s.truncated) {
        finished_returns_.push_back(running_return_[static_cast<std::size_t>(k)]);
        finished_steps_.push_back(sync_steps_ + 1);
        running_return_[static_cast<std::size_t>(k)] = 0.0;
        current_obs_.col(k) = as_vector(env.reset(rng));
      } else {
        current_obs_.col(k) = as_vector(s.observation);
      }
    }
    ++filled_;
    ++sync_steps_;
    ++taken;
  }
  if (full()) {
    for (int k = 0; k < num_envs_; ++k) {
      last_values_(k) = value.predict(current_obs_.col(k), value_buffer_)(0);  // V(s_n)
    }
  }
  return taken;
}

Rollout RolloutCollector::environment_rollout(int k) const {
  if (k < 0 || k >= num_envs_) {
    throw InvalidOption(
        fmt::format("RolloutCollector::environment_rollout: k = {} not in [0, {})", k, num_envs_));
  }
  Rollout r;
  fill_rollout(*this, k, r);
  return r;
}

void RolloutCollector::compute_advantages(double gamma, double lambda) {
  if (!full()) {
    throw InvalidOption(
        fmt::format("RolloutCollector::compute_advantages: the rollout has {} of {} steps", filled_,
                    num_steps_));
  }
  for (int k = 0; k < num_envs_; ++k) {
    Rollout& r = env_rollouts_[static_cast<std::size_t>(k)];
    fill_rollout(*this, k, r);
    GaeResult& g = gae_;
    gae(r, gamma, lambda, g);  // Schulman et al. 2016, eq. 16
    for (int t = 0; t < num_steps_; ++t) {
      const int j = t * num_envs_ + k;
      batch_.advantages(j) = g.advantages[static_cast<std::size_t>(t)];
      batch_.returns(j) = g.returns[static_cast<std::size_t>(t)];
    }
  }
}

double clip_joint_gradient_norm(std::initializer_list<Eigen::VectorXd*> gradients,
                                double max_norm) {
  if (!(max_norm > 0.0)) {
    throw InvalidOption(
        fmt::format("clip_joint_gradient_norm: max_norm must be > 0, got {}", max_norm));
  }
  double squares = 0.0;
  for (const Eigen::VectorXd* g : gradients) squares += g->squaredNorm();
  const double norm = std::sqrt(squares);
  if (norm > max_norm) {
    const double scale = max_norm / norm;
    for (Eigen::VectorXd* g : gradients) *g *= scale;
  }
  return norm;
}

}  // namespace rl::deep
