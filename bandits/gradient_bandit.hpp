// The gradient bandit algorithm (Sutton & Barto §2.8): learn a preference H(a) per arm, act by the
// soft-max of the preferences and move them by stochastic gradient ascent on the expected reward.
//
//   π_t(a) = e^{H_t(a)} / Σ_b e^{H_t(b)}                                   (eq. 2.11)
//   H_{t+1}(A_t) = H_t(A_t) + α (R_t − R̄_t) (1 − π_t(A_t))
//   H_{t+1}(a)   = H_t(a)   − α (R_t − R̄_t) π_t(a)        for all a ≠ A_t  (eq. 2.12)
//
// The baseline R̄_t is the average of the rewards up to but not including time t, with R̄_1 = R_1
// (the wording of the book's second edition). Without a baseline, R̄_t = 0.
#pragma once

#include <string>
#include <vector>

#include "bandits/agent.hpp"
#include "core/types.hpp"

namespace rl::bandits {

struct GradientBanditOptions {
  double alpha = 0.1;    // step size α > 0
  bool baseline = true;  // use R̄_t (true) or 0 (false)
};

class GradientBandit {
 public:
  GradientBandit(int arms, GradientBanditOptions options = {});  // validates

  int select(Rng& rng) const;  // a sample from π
  // Eq. 2.12; returns the pulled arm's preference before/after and the baseline used.
  ArmUpdate update(int arm, double reward);
  void reset();
  std::string name() const;  // "gradient alpha=0.1" or "gradient alpha=0.1 no baseline"

  int arms() const { return static_cast<int>(h_.size()); }
  int steps() const { return t_; }
  const std::vector<double>& estimates() const { return h_; }       // H(a)
  const std::vector<double>& preferences() const { return h_; }     // H(a)
  const std::vector<double>& probabilities() const { return pi_; }  // π(a)
  double average_reward() const { return mean_reward_; }            // mean of R_1..R_t
  const GradientBanditOptions& options() const { return options_; }

 private:
  void compute_probabilities();  // π ← softmax(H), eq. 2.11

  GradientBanditOptions options_;
  std::vector<double> h_;
  std::vector<double> pi_;
  double mean_reward_ = 0.0;
  int t_ = 0;
};

}  // namespace rl::bandits
