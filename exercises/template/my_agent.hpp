// ε_t-greedy (Auer, Cesa-Bianchi & Fischer 2002, §3): ε-greedy whose exploration rate falls as
//   ε_t = min(1, c k / (d² t))
// with k arms, a constant c > 0 and d in (0, 1). With d no larger than the gap between the best
// and the second-best mean (and c large enough) its regret grows like log T, where a constant ε
// gives regret linear in T; on a horizon of a few thousand steps a larger d, exploring less,
// does better (c = d = 0.5 is ε_t = 20/t for 10 arms).
//
// It satisfies the toolkit's BanditAgent concept (bandits/agent.hpp), so run_experiment runs it
// next to the built-in agents. Change it, or write another agent beside it.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bandits/agent.hpp"

class DecayingEpsilonGreedy {
 public:
  DecayingEpsilonGreedy(int arms, double c, double d) : c_(c), d_(d), q_(arms, 0.0), n_(arms, 0) {}

  // ε_t for the step about to be taken, t = steps() + 1.
  double epsilon() const { return std::min(1.0, c_ * arms() / (d_ * d_ * (t_ + 1))); }
  int select(rl::Rng& rng) const {
    if (rl::uniform01(rng) < epsilon()) return rl::uniform_int(rng, arms());
    return rl::bandits::argmax_random_tie(q_, rng);
  }
  rl::bandits::ArmUpdate update(int arm, double reward) {
    ++t_;
    const double old = q_[arm];
    q_[arm] += (reward - old) / ++n_[arm];  // sample average, S&B eq. 2.3
    return {.arm = arm,
            .reward = reward,
            .old_estimate = old,
            .new_estimate = q_[arm],
            .step_size = 1.0 / n_[arm]};
  }
  void reset() { *this = DecayingEpsilonGreedy(arms(), c_, d_); }
  std::string name() const { return fmt::format("eps_t-greedy c={:g} d={:g}", c_, d_); }
  const std::vector<double>& estimates() const { return q_; }
  int arms() const { return static_cast<int>(q_.size()); }
  int steps() const { return t_; }

 private:
  double c_;
  double d_;
  std::vector<double> q_;
  std::vector<int> n_;
  int t_ = 0;
};
