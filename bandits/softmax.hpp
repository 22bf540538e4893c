// Softmax (Boltzmann) action selection over action-value estimates:
//   π(a) = e^{Q(a)/τ} / Σ_b e^{Q(b)/τ}
//   Q(A) ← Q(A) + β [R − Q(A)],   β = 1/N(A) (sample average) or a constant α
// A high temperature τ explores almost uniformly; τ → 0 becomes greedy (with ties shared
// equally). Unlike ε-greedy, a bad arm is tried less the worse its estimate looks.
#pragma once

#include <string>
#include <vector>

#include "bandits/agent.hpp"
#include "core/types.hpp"

namespace rl::bandits {

struct SoftmaxOptions {
  double temperature = 0.1;    // τ > 0
  double alpha = 0.0;          // 0: sample averages; in (0, 1]: constant step size
  double initial_value = 0.0;  // Q_1(a)
};

class Softmax {
 public:
  Softmax(int arms, SoftmaxOptions options = {});  // validates

  int select(Rng& rng) const;  // a sample from π
  ArmUpdate update(int arm, double reward);
  void reset();
  std::string name() const;  // "softmax tau=0.1"

  int arms() const { return static_cast<int>(q_.size()); }
  int steps() const { return t_; }
  const std::vector<double>& estimates() const { return q_; }
  const std::vector<double>& probabilities() const { return pi_; }
  const std::vector<int>& counts() const { return n_; }
  const SoftmaxOptions& options() const { return options_; }

 private:
  void compute_probabilities();

  SoftmaxOptions options_;
  std::vector<double> q_;
  std::vector<int> n_;
  std::vector<double> pi_;
  int t_ = 0;
};

}  // namespace rl::bandits
