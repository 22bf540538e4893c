#include "deep/n_step.hpp"

#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace rl::deep {

NStepAccumulator::NStepAccumulator(int obs_size, int n, double gamma)
    : obs_size_(obs_size), n_(n), gamma_(gamma) {
  if (obs_size < 1) {
    throw InvalidOption("NStepAccumulator: obs_size must be >= 1, got " + std::to_string(obs_size));
  }
  if (n < 1) throw InvalidOption("NStepAccumulator: n must be >= 1, got " + std::to_string(n));
  if (!(gamma >= 0.0 && gamma <= 1.0)) {
    throw InvalidOption("NStepAccumulator: gamma must be in [0, 1], got " + std::to_string(gamma));
  }
  const auto size = static_cast<std::size_t>(n);
  obs_ = Eigen::MatrixXd::Zero(obs_size, n);
  out_obs_ = Eigen::MatrixXd::Zero(obs_size, n);
  next_obs_ = Eigen::VectorXd::Zero(obs_size);
  actions_.assign(size, 0);
  rewards_.assign(size, 0.0);
  out_actions_.assign(size, 0);
  out_reward_.assign(size, 0.0);
  out_discount_.assign(size, 0.0);
  out_steps_.assign(size, 0);
}

// Emits the pending step `age` (0 = oldest) with the discounted sum of its `steps` rewards.
void NStepAccumulator::emit(int age, int steps) {
  const auto e = static_cast<std::size_t>(emitted_count_++);
  const int first = slot(age);
  double ret = 0.0;
  double discount = 1.0;
  for (int k = 0; k < steps; ++k) {  // R = Σ_k γ^k r_{t+k+1}
    ret += discount * rewards_[static_cast<std::size_t>(slot(age + k))];
    discount *= gamma_;
  }
  out_obs_.col(static_cast<Eigen::Index>(e)) = obs_.col(first);
  out_actions_[e] = actions_[static_cast<std::size_t>(first)];
  out_reward_[e] = ret;
  out_discount_[e] = discount;  // γ^steps
  out_steps_[e] = steps;
}

int NStepAccumulator::push(const Transition& t) {
  if (static_cast<int>(t.obs.size()) != obs_size_ ||
      static_cast<int>(t.next_obs.size()) != obs_size_) {
    throw std::invalid_argument("NStepAccumulator::push: observations must have " +
                                std::to_string(obs_size_) + " entries");
  }
  emitted_count_ = 0;
  const int s = slot(count_);
  obs_.col(s) = Eigen::Map<const Eigen::VectorXd>(t.obs.data(), obs_size_);
  actions_[static_cast<std::size_t>(s)] = t.action;
  rewards_[static_cast<std::size_t>(s)] = t.reward;
  ++count_;
  next_obs_ = Eigen::Map<const Eigen::VectorXd>(t.next_obs.data(), obs_size_);
  const bool end = t.terminated || t.truncated;
  terminated_ = end && t.terminated;
  truncated_ = end && t.truncated;
  if (end) {
    // Flush: every pending step gets the rewards up to the end of the episode.
    for (int age = 0; age < count_; ++age) emit(age, count_ - age);
    count_ = 0;
    head_ = 0;
  } else if (count_ == n_) {
    // The oldest pending step now has its n rewards; s_{t+n} is this step's next observation.
    emit(0, n_);
    head_ = slot(1);
    --count_;
  }
  return emitted_count_;
}

Transition NStepAccumulator::emitted(int i) const {
  if (i < 0 || i >= emitted_count_) {
    throw std::out_of_range("NStepAccumulator::emitted: index " + std::to_string(i) +
                            " is outside [0, " + std::to_string(emitted_count_) + ")");
  }
  const auto e = static_cast<std::size_t>(i);
  const auto size = static_cast<std::size_t>(obs_size_);
  return {.obs = {out_obs_.col(i).data(), size},
          .action = out_actions_[e],
          .reward = out_reward_[e],
          .next_obs = {next_obs_.data(), size},
          .terminated = terminated_,
          .truncated = truncated_};
}

}  // namespace rl::deep
