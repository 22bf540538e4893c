// The student's soft-max and preference update as a bandit agent (the toolkit's BanditAgent
// concept), so that run_experiment runs it next to the built-in ones. The baseline R̄_t and the
// sampling from π are done here as rl::bandits::GradientBandit does them. Nothing to edit here.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bandits/agent.hpp"
#include "core/rng.hpp"
#include "exercises/03-gradient-bandit/gradient_bandit.hpp"

namespace rl::exercises {

class StudentGradientBandit {
 public:
  StudentGradientBandit(int arms, double alpha, bool baseline)
      : alpha_(alpha),
        baseline_(baseline),
        h_(arms, 0.0),
        pi_(checked(softmax_policy(h_), "softmax_policy")) {}

  // A sample from π: the first arm whose cumulative probability exceeds u ~ U[0, 1).
  int select(Rng& rng) const {
    const double u = uniform01(rng);
    double cumulative = 0.0;
    for (int a = 0; a + 1 < arms(); ++a) {
      cumulative += pi_[static_cast<std::size_t>(a)];
      if (u < cumulative) return a;
    }
    return arms() - 1;
  }

  bandits::ArmUpdate update(int arm, double reward) {
    bandits::check_arm(arm, arms(), "StudentGradientBandit");
    ++t_;
    // R̄_t: the mean of R_1 .. R_{t−1}, with R̄_1 = R_1 (as bandits/gradient_bandit.cpp); or 0.
    double baseline = 0.0;
    if (baseline_) baseline = t_ == 1 ? reward : mean_reward_;
    const double old = h_[static_cast<std::size_t>(arm)];
    h_ = checked(gradient_bandit_update(h_, pi_, arm, reward, baseline, alpha_),
                 "gradient_bandit_update");
    mean_reward_ += (reward - mean_reward_) / t_;  // now the mean of R_1 .. R_t
    pi_ = checked(softmax_policy(h_), "softmax_policy");
    return {.arm = arm,
            .reward = reward,
            .old_estimate = old,
            .new_estimate = h_[static_cast<std::size_t>(arm)],
            .step_size = alpha_,
            .baseline = baseline};
  }
  void reset() { *this = StudentGradientBandit(arms(), alpha_, baseline_); }
  std::string name() const {
    return fmt::format("yours, alpha={:g}{}", alpha_, baseline_ ? "" : " no baseline");
  }
  const std::vector<double>& estimates() const { return h_; }
  const std::vector<double>& preferences() const { return h_; }
  const std::vector<double>& probabilities() const { return pi_; }
  int arms() const { return static_cast<int>(h_.size()); }

 private:
  // One value per arm, or a clear error instead of a wild read.
  std::vector<double> checked(std::vector<double> v, const char* function) const {
    if (v.size() != h_.size()) {
      throw std::length_error(
          fmt::format("{} returned {} values for {} arms", function, v.size(), h_.size()));
    }
    return v;
  }

  double alpha_;
  bool baseline_;
  std::vector<double> h_;
  std::vector<double> pi_;
  double mean_reward_ = 0.0;
  int t_ = 0;
};

}  // namespace rl::exercises
