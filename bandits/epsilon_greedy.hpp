// ε-greedy action-value methods (Sutton & Barto §2.2–2.6).
//
//   A_t = argmax_a Q_t(a)           with probability 1 − ε_t   (ties broken at random)
//         a uniformly random arm    with probability ε_t
//   Q(A) ← Q(A) + β [R − Q(A)],     β = 1/N(A) (sample average, eq. 2.3/2.4)
//                                   or β = α   (constant step size, eq. 2.5: recency weighted)
//
// Optimistic initial values (§2.6, Fig 2.3) are the same agent with Q_1(a) = initial_value > 0,
// usually with ε = 0 and α = 0.1: every untried arm looks better than it is, so a greedy agent
// still tries them all. ε = 1 is uniform exploration.
//
// The exploration rate ε_t at step t = 1, 2, ... is ε·d_t, with the schedule's factor d_t ≤ 1:
//   Constant      d_t = 1
//   InverseTime   d_t = min(1, τ / t)                   (ε until t = τ, then falls like 1/t)
//   Linear        d_t = max(0, 1 − (t − 1) / τ)         (ε at t = 1, 0 from t = τ + 1 on)
//   CourseNotes   d_t = min(1, (K ln t / t)^(1/3))       (with ε = 1: the course notes' schedule,
//                                                         regret O(T^(2/3) (K log T)^(1/3)))
#pragma once

#include <string>
#include <vector>

#include "bandits/agent.hpp"
#include "core/types.hpp"

namespace rl::bandits {

enum class EpsilonDecay { Constant, InverseTime, Linear, CourseNotes };

struct EpsilonGreedyOptions {
  double epsilon = 0.1;  // ε in [0, 1]: the rate, or the starting rate of a decaying schedule
  EpsilonDecay schedule = EpsilonDecay::Constant;
  int decay_steps = 1000;      // τ ≥ 1, for InverseTime and Linear
  double alpha = 0.0;          // 0: sample averages; in (0, 1]: constant step size α
  double initial_value = 0.0;  // Q_1(a), any finite number; 5 is the optimistic one of Fig 2.3
};

class EpsilonGreedy {
 public:
  EpsilonGreedy(int arms, EpsilonGreedyOptions options = {});  // validates

  int select(Rng& rng) const;
  ArmUpdate update(int arm, double reward);
  void reset();
  std::string name() const;  // "eps-greedy 0.1", "greedy Q1=5 alpha=0.1", ...

  // ε_t for step t ≥ 1 (the step about to be taken is steps() + 1).
  double epsilon_at(int t) const;

  int arms() const { return static_cast<int>(q_.size()); }
  int steps() const { return t_; }  // updates so far
  const std::vector<double>& estimates() const { return q_; }
  const std::vector<int>& counts() const { return n_; }
  const EpsilonGreedyOptions& options() const { return options_; }

 private:
  EpsilonGreedyOptions options_;
  std::vector<double> q_;  // Q(a)
  std::vector<int> n_;     // N(a)
  int t_ = 0;
};

std::string to_string(EpsilonDecay schedule);  // "constant", "1/t", "linear", "course-notes"

}  // namespace rl::bandits
