// Q-value iteration (the action-value form of value iteration; S&B eq. 3.20 / 4.2 as an update,
// the course lecture's "Q-价值迭代", whose sampled version is Q-learning):
//   Q_{k+1}(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) max_a' Q_k(s',a')
// until max_{s,a} |Q_{k+1}(s,a) − Q_k(s,a)| < θ. Synchronous sweeps.
#pragma once

#include <vector>

#include "tabular/dp_types.hpp"

namespace rl::tabular {

struct QValueIterationOptions {
  double gamma = 1.0;        // discount, [0, 1]
  double theta = 1e-8;       // stop when max |ΔQ| of a sweep is below θ, [0, ∞)
  int max_sweeps = 100'000;  // give up (converged = false) after this many sweeps, ≥ 1
  double tie_tolerance = 1e-9;
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const QValueIterationOptions& options);

struct QValueIterationResult {
  ActionValues q;              // S × A; −∞ for illegal actions and in terminal states
  Values values;               // v(s) = max_a q(s,a), 0 in terminal states
  TabularPolicy policy{0, 0};  // greedy w.r.t. q, uniform over tied actions
  ActionSets optimal_actions;
  int sweeps = 0;
  double delta = 0.0;  // max |ΔQ| of the last sweep
  bool converged = false;
  std::vector<double> residuals;  // max |ΔQ| of every sweep
};

// From Q₀ = 0. The observer sees v = max_a Q after every sweep.
QValueIterationResult q_value_iteration(const FiniteMdp& mdp,
                                        const QValueIterationOptions& options = {},
                                        const SweepObserver& observer = {});

}  // namespace rl::tabular
