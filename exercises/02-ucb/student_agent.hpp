// The student's UCB selection as a bandit agent (the toolkit's BanditAgent concept), with sample
// averages as in rl::bandits::Ucb, so that run_experiment runs it next to the built-in ones.
// Nothing to edit here.
#pragma once

#include <string>
#include <vector>

#include <fmt/format.h>

#include "bandits/agent.hpp"
#include "exercises/02-ucb/ucb.hpp"

namespace rl::exercises {

class StudentUcb {
 public:
  StudentUcb(int arms, double c) : c_(c), q_(arms, 0.0), n_(arms, 0) {}

  // Step t = steps() + 1 is about to be taken.
  int select(Rng& rng) const { return ucb_select(q_, n_, t_ + 1, c_, rng); }
  bandits::ArmUpdate update(int arm, double reward) {
    bandits::check_arm(arm, arms(), "ucb_select");  // arms are 0 .. k − 1
    const auto a = static_cast<std::size_t>(arm);
    ++t_;
    const double old = q_[a];
    const double step = 1.0 / ++n_[a];
    q_[a] = old + step * (reward - old);  // the sample average, eq. 2.4
    return {.arm = arm,
            .reward = reward,
            .old_estimate = old,
            .new_estimate = q_[a],
            .step_size = step};
  }
  void reset() { *this = StudentUcb(arms(), c_); }
  std::string name() const { return fmt::format("yours, UCB c = {:g}", c_); }
  const std::vector<double>& estimates() const { return q_; }
  const std::vector<int>& counts() const { return n_; }
  int steps() const { return t_; }
  int arms() const { return static_cast<int>(q_.size()); }

 private:
  double c_;
  std::vector<double> q_;
  std::vector<int> n_;
  int t_ = 0;
};

}  // namespace rl::exercises
