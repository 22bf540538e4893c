// Exercise 20, solved the way the toolkit does it: rl::deep::td_errors and rl::deep::gae
// (deep/advantages.cpp), on a rollout whose episodes end only at terminal states.
#include "deep/advantages.hpp"
#include "exercises/20-gae/gae.hpp"

namespace rl::exercises {

namespace {

deep::Rollout as_rollout(const std::vector<double>& rewards, const std::vector<double>& values,
                         const std::vector<bool>& dones, double last_value) {
  return {.rewards = rewards,
          .values = values,
          .terminated = dones,
          .truncated = std::vector<bool>(rewards.size(), false),
          .last_value = last_value,
          .next_values = {}};
}

}  // namespace

std::vector<double> gae_td_residuals(const std::vector<double>& rewards,
                                     const std::vector<double>& values,
                                     const std::vector<bool>& dones, double last_value,
                                     double gamma) {
  return deep::td_errors(as_rollout(rewards, values, dones, last_value), gamma);
}

std::vector<double> gae_advantages(const std::vector<double>& rewards,
                                   const std::vector<double>& values,
                                   const std::vector<bool>& dones, double last_value, double gamma,
                                   double lambda) {
  return deep::gae(as_rollout(rewards, values, dones, last_value), gamma, lambda).advantages;
}

}  // namespace rl::exercises
