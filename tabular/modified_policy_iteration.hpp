// Modified policy iteration (Puterman 1994 §6.5; S&B §4.6 "generalized policy iteration"):
// policy iteration whose evaluation stops after k sweeps instead of at v_π.
//
//   π_{n+1} = greedy(v_n)                                      (eq. 4.9)
//   u₀ = B v_n = B^{π_{n+1}} v_n,   u_j = B^{π_{n+1}} u_{j−1}  (eq. 4.5), j = 1 … k−1
//   v_{n+1} = u_{k−1}
//
// The first sweep of each round is a full optimality backup, so k = 1 is value iteration and
// k → ∞ is policy iteration. The run stops when that backup changes no value by θ or more:
// ‖B v_n − v_n‖∞ < θ, the value-iteration test (theta_for_epsilon gives the ε-optimal θ).
#pragma once

#include <vector>

#include "tabular/dp_types.hpp"

namespace rl::tabular {

struct ModifiedPolicyIterationOptions {
  double gamma = 1.0;                       // discount, [0, 1]
  int sweeps = 5;                           // k: evaluation sweeps per improvement, ≥ 1
  double theta = 1e-8;                      // stop when ‖B v − v‖∞ < θ, [0, ∞)
  int max_iterations = 100'000;             // improvements at most, ≥ 1
  SweepMode mode = SweepMode::Synchronous;  // of the k − 1 evaluation sweeps
  StateOrder order = StateOrder::Index;
  double tie_tolerance = 1e-9;
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const ModifiedPolicyIterationOptions& options);

struct ModifiedPolicyIterationResult {
  Values values;
  ActionValues q;
  TabularPolicy policy{0, 0};  // greedy w.r.t. the final values, uniform over tied actions
  ActionSets optimal_actions;
  int iterations = 0;  // improvements (rounds)
  int sweeps = 0;      // all sweeps, optimality and evaluation
  bool converged = false;
  std::vector<int> sweeps_per_iteration;
  std::vector<double> residuals;  // ‖B v_n − v_n‖∞ of every round
};

// From v₀ = 0. The observer sees every sweep, tagged with its round.
ModifiedPolicyIterationResult modified_policy_iteration(
    const FiniteMdp& mdp, const ModifiedPolicyIterationOptions& options = {},
    const SweepObserver& observer = {});

}  // namespace rl::tabular
