// The k-armed bandit problem (Sutton & Barto §2.1–2.3): k arms, each with its own reward
// distribution; the agent does not know the means q*(a) and must find the best arm by pulling.
//
// Arms come in two kinds, and either kind can be non-stationary:
//   Gaussian   R ~ N(q*(a), σ²)                        (the 10-armed testbed of Fig 2.2)
//   Bernoulli  R = 1 with probability q*(a), else 0   (rewards in [0, 1], as in regret bounds)
//   random walk: after every step each q*(a) ← q*(a) + N(0, σ_walk²)   (S&B Exercise 2.5)
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "bandits/sampling.hpp"
#include "core/rng.hpp"
#include "core/types.hpp"

namespace rl::bandits {

enum class ArmKind { Gaussian, Bernoulli };

std::string to_string(ArmKind kind);  // "gaussian", "bernoulli"

// One bandit problem instance. Knows the optimal arm and its mean at every step (for % optimal
// action and regret).
class Testbed {
 public:
  // Throws rl::InvalidOption for no arms, non-finite means, Bernoulli means outside [0, 1] or a
  // negative reward_sd / walk_sd. walk_sd > 0 makes the testbed non-stationary; Bernoulli means
  // are then kept in [0, 1] by clamping.
  Testbed(ArmKind kind, std::vector<double> means, double reward_sd = 1.0, double walk_sd = 0.0);

  int arms() const { return static_cast<int>(means_.size()); }
  ArmKind kind() const { return kind_; }
  bool stationary() const { return walk_sd_ == 0.0; }
  double reward_sd() const { return reward_sd_; }
  double walk_sd() const { return walk_sd_; }

  // One reward from `arm`. Uses exactly the same random numbers whichever arm is pulled, so two
  // agents that share the reward stream see the same noise (common random numbers).
  double pull(int arm, Rng& rng) {
    if (kind_ == ArmKind::Gaussian) return means_[arm] + reward_sd_ * standard_normal(rng);
    return uniform01(rng) < means_[arm] ? 1.0 : 0.0;
  }
  // One time step of the random walk (nothing when stationary).
  void advance(Rng& rng) {
    if (walk_sd_ != 0.0) walk(rng);
  }

  double mean(int arm) const { return means_[arm]; }
  const std::vector<double>& means() const { return means_; }
  int optimal_arm() const { return best_arm_; }  // lowest index among equal best means
  double optimal_mean() const { return best_mean_; }
  bool is_optimal(int arm) const { return means_[arm] == best_mean_; }  // any of tied best

 private:
  void walk(Rng& rng);
  void find_best();

  ArmKind kind_;
  std::vector<double> means_;
  double reward_sd_;
  double walk_sd_;
  int best_arm_ = 0;
  double best_mean_ = 0.0;
};

// The distribution an experiment draws one testbed from per run. Defaults: S&B's 10-armed
// testbed, q*(a) ~ N(0, 1), rewards ~ N(q*(a), 1).
struct TestbedOptions {
  int arms = 10;
  ArmKind kind = ArmKind::Gaussian;
  double mean_offset = 0.0;  // Gaussian: q*(a) ~ N(mean_offset, means_sd²); Fig 2.5 uses 4
  double means_sd = 1.0;     // Gaussian: 0 makes all arms start equal (Exercise 2.5)
  double reward_sd = 1.0;    // Gaussian reward noise σ
  double walk_sd = 0.0;      // > 0: non-stationary random walk; Exercise 2.5 uses 0.01
  // Non-empty: every run uses exactly these means (size must equal `arms`). Otherwise Gaussian
  // means are drawn as above and Bernoulli means uniformly from [0, 1].
  std::vector<double> fixed_means = {};
};

// Throws rl::InvalidOption naming the option, its value and the allowed range.
void validate(const TestbedOptions& options);

// A fresh instance: the means are drawn with `rng` (or copied from fixed_means).
Testbed make_testbed(const TestbedOptions& options, Rng& rng);

// "10 Gaussian arms, q*(a) ~ N(0,1), R ~ N(q*(a),1)" and the like (ASCII).
std::string describe(const TestbedOptions& options);

}  // namespace rl::bandits
