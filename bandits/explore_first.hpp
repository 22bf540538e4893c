// Explore-first, also called explore-then-commit (course notes, "Explore-First Algorithm"):
//   1. pull every arm N times, round robin (steps 1 .. N·K);
//   2. commit to the arm with the highest sample average μ̂(a) for all remaining steps
//      (ties broken at random, once).
// With rewards in [0, 1], Hoeffding's inequality gives |μ̂(a) − μ(a)| ≤ sqrt(2 ln T / N) for every
// arm with probability ≥ 1 − 2/T⁴; choosing N ~ (T/K)^(2/3) (ln T)^(1/3) makes the regret
// O(T^(2/3) (K ln T)^(1/3)). A fixed N that is too small commits to a wrong arm with constant
// probability, and then the regret grows linearly.
#pragma once

#include <string>
#include <vector>

#include "bandits/agent.hpp"
#include "core/types.hpp"

namespace rl::bandits {

struct ExploreFirstOptions {
  int pulls_per_arm = 10;  // N ≥ 1
};

class ExploreFirst {
 public:
  ExploreFirst(int arms, ExploreFirstOptions options = {});  // validates

  // Not const: the first call after the exploration phase picks the arm to commit to.
  int select(Rng& rng);
  ArmUpdate update(int arm, double reward);  // sample average, eq. 2.4
  void reset();
  std::string name() const;  // "explore-first N=10"

  bool exploring() const { return t_ < exploration_steps(); }
  long long exploration_steps() const {
    return static_cast<long long>(options_.pulls_per_arm) * arms();
  }
  int committed_arm() const { return committed_; }  // −1 until committed

  int arms() const { return static_cast<int>(q_.size()); }
  int steps() const { return static_cast<int>(t_); }
  const std::vector<double>& estimates() const { return q_; }
  const std::vector<int>& counts() const { return n_; }
  const ExploreFirstOptions& options() const { return options_; }

 private:
  ExploreFirstOptions options_;
  std::vector<double> q_;  // μ̂(a)
  std::vector<int> n_;
  long long t_ = 0;
  int committed_ = -1;
};

}  // namespace rl::bandits
