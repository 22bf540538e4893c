#include "deep/model_based_rl.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/option_check.hpp"

namespace rl::deep {

BatchReward pendulum_observation_reward(const PendulumOptions& options) {
  const double max_torque = options.max_torque;
  return [max_torque](const Eigen::Ref<const Eigen::MatrixXd>& obs,
                      const Eigen::Ref<const Eigen::MatrixXd>& actions,
                      const Eigen::Ref<const Eigen::MatrixXd>& /*next*/,
                      Eigen::Ref<Eigen::VectorXd> rewards) {
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      const double theta = std::atan2(obs(1, j), obs(0, j));
      const double theta_dot = obs(2, j);
      const double u = std::clamp(actions(0, j), -max_torque, max_torque);
      rewards(j) = -(theta * theta + 0.1 * theta_dot * theta_dot + 0.001 * u * u);
    }
  };
}

std::vector<double> open_loop_rmse(DynamicsEnsemble& ensemble,
                                   const Eigen::Ref<const Eigen::MatrixXd>& observations,
                                   const Eigen::Ref<const Eigen::MatrixXd>& actions, int max_k) {
  const Eigen::Index n = ensemble.state_size(), d = ensemble.action_size();
  const Eigen::Index length = actions.cols();
  if (observations.rows() != n || actions.rows() != d || observations.cols() != length + 1 ||
      max_k < 1 || length < max_k)
    throw InvalidOption(fmt::format(
        "open_loop_rmse: observations {}x{} and actions {}x{} (need {}x(T+1) and {}x T, T >= "
        "max_k = {})",
        observations.rows(), observations.cols(), actions.rows(), actions.cols(), n, d, max_k));
  const Eigen::Index starts = length - max_k + 1;
  std::vector<Eigen::MatrixXd> mean(static_cast<std::size_t>(max_k),
                                    Eigen::MatrixXd::Zero(n, starts));
  Eigen::MatrixXd s(n, starts), next(n, starts);
  for (int k = 0; k < ensemble.members(); ++k) {
    s = observations.leftCols(starts);
    for (int step = 0; step < max_k; ++step) {
      ensemble.predict(k, s, actions.middleCols(step, starts), next);
      s.swap(next);
      mean[static_cast<std::size_t>(step)] += s;
    }
  }
  std::vector<double> rmse;
  for (int step = 0; step < max_k; ++step) {
    const Eigen::MatrixXd error = mean[static_cast<std::size_t>(step)] / ensemble.members() -
                                  observations.middleCols(step + 1, starts);
    rmse.push_back(std::sqrt(error.squaredNorm() / static_cast<double>(error.size())));
  }
  return rmse;
}

namespace {

const ModelBasedOptions& validated(const ModelBasedOptions& o) {
  const OptionCheck check("ModelBasedOptions");
  check.at_least("random_steps", o.random_steps, 1);
  check.at_least("episodes_per_iteration", o.episodes_per_iteration, 1);
  check.at_least("first_gradient_steps", o.first_gradient_steps, 1);
  check.at_least("gradient_steps", o.gradient_steps, 1);
  check.at_least("error_horizon", o.error_horizon, 1);
  return o;
}

ActionBox box_of(const ControlEnvironment& env) {
  if (env.action_size() < 1)
    throw InvalidOption(fmt::format("ModelBasedRl: {} has no continuous actions", env.name()));
  ActionBox box{.low = Eigen::VectorXd(env.action_size()),
                .high = Eigen::VectorXd(env.action_size())};
  for (int i = 0; i < env.action_size(); ++i) {
    box.low(i) = env.action_low(i);
    box.high(i) = env.action_high(i);
  }
  return box;
}

ControlEnvironment& checked(const std::unique_ptr<ControlEnvironment>& env) {
  if (!env) throw InvalidOption("ModelBasedRl: no environment");
  return *env;
}

}  // namespace

ModelBasedRl::ModelBasedRl(std::unique_ptr<ControlEnvironment> env, BatchReward reward,
                           const ModelBasedOptions& options, Rng& rng)
    : options_(validated(options)),
      env_(std::move(env)),
      n_(checked(env_).observation_size()),
      d_(env_->action_size()),
      box_(box_of(*env_)),
      ensemble_(n_, d_, options.ensemble, rng),
      model_(ensemble_, std::move(reward)),
      planner_(options.cem, box_),
      data_(n_, d_),
      obs_(n_, env_->time_limit() + 1),
      act_(d_, env_->time_limit()),
      state_(n_),
      action_(static_cast<std::size_t>(d_)) {}

double ModelBasedRl::episode(bool random, Rng& rng, int& length) {
  std::span<const double> obs = env_->reset(rng);
  planner_.reset();
  double total = 0.0;
  length = 0;
  obs_.col(0) = as_vector(obs);
  for (;;) {
    state_ = as_vector(obs);
    if (random) {
      for (int i = 0; i < d_; ++i)
        action_[static_cast<std::size_t>(i)] =
            box_.low(i) + (box_.high(i) - box_.low(i)) * uniform01(rng);
    } else {
      const std::span<const double> a = planner_.act(model_, state_, rng);
      std::copy(a.begin(), a.end(), action_.begin());
    }
    const ControlStep s = env_->step_continuous(action_, rng);
    data_.add({state_.data(), static_cast<std::size_t>(n_)}, action_, s.observation);
    act_.col(length) = Eigen::Map<const Eigen::VectorXd>(action_.data(), d_);
    ++length;
    obs_.col(length) = as_vector(s.observation);
    total += s.reward;
    ++steps_;
    if (s.terminated || s.truncated) break;
    obs = s.observation;
  }
  return total;
}

ModelBasedIteration ModelBasedRl::iterate(Rng& rng) {
  ModelBasedIteration it;
  it.iteration = iteration_;
  const bool random = iteration_ == 0;
  std::vector<double> error_sum;
  int measured = 0;
  for (int e = 0; random ? steps_ < options_.random_steps : e < options_.episodes_per_iteration;
       ++e) {
    int length = 0;
    it.episode_returns.push_back(episode(random, rng, length));
    it.episode_ends.push_back(steps_);
    if (!random && length >= options_.error_horizon) {
      const std::vector<double> err = open_loop_rmse(ensemble_, obs_.leftCols(length + 1),
                                                     act_.leftCols(length), options_.error_horizon);
      if (error_sum.empty()) error_sum.assign(err.size(), 0.0);
      for (std::size_t k = 0; k < err.size(); ++k) error_sum[k] += err[k];
      ++measured;
    }
  }
  for (double& e : error_sum) e /= measured;
  it.prediction_rmse = std::move(error_sum);
  it.training =
      ensemble_.train(data_, random ? options_.first_gradient_steps : options_.gradient_steps, rng);
  it.steps = steps_;
  it.dataset_size = data_.size();
  ++iteration_;
  return it;
}

std::vector<ModelBasedIteration> ModelBasedRl::run(
    long long steps, Rng& rng,
    const std::function<void(const ModelBasedIteration&)>& on_iteration) {
  std::vector<ModelBasedIteration> out;
  while (steps_ < steps) {
    out.push_back(iterate(rng));
    if (on_iteration) on_iteration(out.back());
  }
  return out;
}

}  // namespace rl::deep
