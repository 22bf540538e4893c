// What every bandit agent has in common: the interface (a C++20 concept), the record of one
// update, and the arg-max with uniformly random tie breaking that every agent uses.
//
// An agent is any class with
//   int select(Rng& rng);                        // the arm A_t to pull at this step
//   ArmUpdate update(int arm, double reward);       // learn from R_t, say what changed
//   void reset();                                // forget everything (a fresh run)
//   std::string name() const;                    // e.g. "eps-greedy 0.1"
//   const std::vector<double>& estimates() const;  // what it believes about each arm
//   int arms() const;
// The experiment runner is a template over this concept, so a pull costs no virtual call.
#pragma once

#include <concepts>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "core/types.hpp"

namespace rl::bandits {

// What one update did. For the value-estimating agents it has the form of S&B eq. 2.4,
//   new_estimate = old_estimate + step_size · (reward − old_estimate),
// where the estimate is the pulled arm's Q (or posterior mean for Thompson sampling). For the
// gradient bandit the estimate is the preference H(A), and `baseline` holds the R̄_t it used.
struct ArmUpdate {
  int arm = 0;
  double reward = 0.0;
  double old_estimate = 0.0;
  double new_estimate = 0.0;
  double step_size = 0.0;
  double baseline = 0.0;  // gradient bandit only: R̄_t; 0 for every other agent
};

template <class A>
concept BanditAgent = requires(A agent, const A& const_agent, Rng& rng, int arm, double reward) {
  { agent.select(rng) } -> std::convertible_to<int>;
  { agent.update(arm, reward) } -> std::convertible_to<ArmUpdate>;
  agent.reset();
  { const_agent.name() } -> std::convertible_to<std::string>;
  { const_agent.estimates() } -> std::convertible_to<const std::vector<double>&>;
  { const_agent.arms() } -> std::convertible_to<int>;
};

// Arg-max in one pass, ties broken uniformly at random by reservoir sampling: the k-th arm found
// equal to the best so far replaces the current choice with probability 1/k, so each of the m
// tied arms ends up chosen with probability 1/m. Random numbers are drawn only when ties occur.
//
//   ArgmaxTies best;
//   for (int a = 0; a < k; ++a) best.offer(a, value[a], rng);
//   return best.arm();
class ArgmaxTies {
 public:
  void offer(int arm, double value, Rng& rng) {
    if (ties_ == 0 || value > best_) {
      best_ = value;
      arm_ = arm;
      ties_ = 1;
    } else if (value == best_) {
      ++ties_;
      if (uniform_int(rng, ties_) == 0) arm_ = arm;
    }
  }
  int arm() const { return arm_; }
  double value() const { return best_; }

 private:
  double best_ = 0.0;
  int arm_ = 0;
  int ties_ = 0;
};

// The arm with the largest value, ties broken uniformly at random.
inline int argmax_random_tie(const std::vector<double>& values, Rng& rng) {
  ArgmaxTies best;
  for (int a = 0; a < static_cast<int>(values.size()); ++a) best.offer(a, values[a], rng);
  return best.arm();
}

[[noreturn]] void throw_bad_arm(int arm, int arms, const char* agent);

// Throws std::out_of_range when `arm` is not in [0, arms): a clear error instead of a wild write.
inline void check_arm(int arm, int arms, const char* agent) {
  if (arm < 0 || arm >= arms) [[unlikely]] {
    throw_bad_arm(arm, arms, agent);
  }
}

}  // namespace rl::bandits
