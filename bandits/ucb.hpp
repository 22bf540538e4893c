// Upper-confidence-bound action selection (Sutton & Barto §2.7, eq. 2.10):
//   A_t = argmax_a [ Q_t(a) + c · sqrt( ln t / N_t(a) ) ]
// An arm with N_t(a) = 0 counts as maximizing, so every arm is pulled once (in random order)
// before the bound is used. Q is the sample average. With c = √2 this is UCB1 (Auer et al. 2002),
// μ̂(a) + sqrt(2 ln t / N(a)): by Hoeffding's inequality the true mean of an arm with rewards in
// [0, 1] lies below the bound with probability ≥ 1 − t⁻⁴, and the regret grows like log T.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bandits/agent.hpp"
#include "core/types.hpp"

namespace rl::bandits {

struct UcbOptions {
  double c = 2.0;  // exploration weight c ≥ 0; Fig 2.4 uses 2, UCB1 is √2
};

class Ucb {
 public:
  Ucb(int arms, UcbOptions options = {});  // validates
  static Ucb ucb1(int arms) { return Ucb(arms, {.c = std::sqrt(2.0)}); }

  int select(Rng& rng) const;
  ArmUpdate update(int arm, double reward);  // sample average, eq. 2.4
  void reset();
  std::string name() const;  // "UCB1" or "UCB c=2"

  // Q_t(a) + c sqrt(ln t / N_t(a)) at the step about to be taken, t = steps() + 1; +inf when
  // N_t(a) = 0. select() takes the arg-max of these.
  double bound(int arm) const {
    return bound(arm, options_.c * std::sqrt(std::log(steps() + 1.0)));
  }

  int arms() const { return static_cast<int>(q_.size()); }
  int steps() const { return t_; }
  const std::vector<double>& estimates() const { return q_; }
  const std::vector<int>& counts() const { return n_; }
  const UcbOptions& options() const { return options_; }

 private:
  // Eq. 2.10 for one arm, with the factor c sqrt(ln t) passed in:
  //   c sqrt(ln t / N(a)) = [c sqrt(ln t)] · [1 / sqrt N(a)]
  // select() computes the first factor once per step and update() the second once per pull, so
  // a step takes one logarithm and one square root, not one of each per arm.
  double bound(int arm, double c_sqrt_ln_t) const {
    const auto a = static_cast<std::size_t>(arm);
    if (n_[a] == 0) return std::numeric_limits<double>::infinity();  // untried: maximizing
    return q_[a] + c_sqrt_ln_t * inv_sqrt_n_[a];                     // eq. 2.10
  }

  UcbOptions options_;
  std::vector<double> q_;
  std::vector<int> n_;
  std::vector<double> inv_sqrt_n_;  // 1 / sqrt N(a), updated with N(a)
  int t_ = 0;
};

}  // namespace rl::bandits
