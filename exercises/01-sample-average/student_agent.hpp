// The student's two functions as a bandit agent (the toolkit's BanditAgent concept), so that
// run_experiment runs it next to the built-in ones. Nothing to edit here.
#pragma once

#include <string>
#include <vector>

#include <fmt/format.h>

#include "bandits/agent.hpp"
#include "exercises/01-sample-average/sample_average.hpp"

namespace rl::exercises {

class StudentEpsilonGreedy {
 public:
  StudentEpsilonGreedy(int arms, double epsilon) : epsilon_(epsilon), q_(arms, 0.0), n_(arms, 0) {}

  int select(Rng& rng) const { return epsilon_greedy(q_, epsilon_, rng); }
  bandits::ArmUpdate update(int arm, double reward) {
    const double old = q_[arm];
    q_[arm] = sample_average_update(old, reward, ++n_[arm]);
    return {.arm = arm,
            .reward = reward,
            .old_estimate = old,
            .new_estimate = q_[arm],
            .step_size = 1.0 / n_[arm]};
  }
  void reset() { *this = StudentEpsilonGreedy(arms(), epsilon_); }
  std::string name() const { return fmt::format("yours, eps = {:g}", epsilon_); }
  const std::vector<double>& estimates() const { return q_; }
  int arms() const { return static_cast<int>(q_.size()); }

 private:
  double epsilon_;
  std::vector<double> q_;
  std::vector<int> n_;
};

}  // namespace rl::exercises
