// Value iteration (Sutton & Barto §4.4): repeat the Bellman optimality backup (S&B eq. 4.10)
//   v_{k+1}(s) = max_a [ r(s,a) + γ Σ_s' p(s'|s,a) v_k(s') ]
// until max_s |v_{k+1}(s) − v_k(s)| < θ, then act greedily with respect to v.
//
// The backup B is a γ-contraction in the max norm, ‖Bu − Bv‖∞ ≤ γ ‖u − v‖∞, so for γ < 1 the
// iterates converge to v* from any start. If a sweep changes no value by ε(1−γ)/(2γ) or more, the
// greedy policy is ε-optimal (Williams & Baird 1993; Puterman Thm 6.3.1): see theta_for_epsilon.
#pragma once

#include <memory>
#include <vector>

#include "tabular/dp_backup.hpp"
#include "tabular/dp_types.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {

class ParallelSweep;

struct ValueIterationOptions {
  double gamma = 1.0;        // discount, [0, 1]
  double theta = 1e-8;       // stop when max |Δ| of a sweep is below θ, [0, ∞)
  int max_sweeps = 100'000;  // give up (converged = false) after this many sweeps, ≥ 1
  SweepMode mode = SweepMode::Synchronous;
  StateOrder order = StateOrder::Index;  // the in-place visiting order
  InitialValues initial = InitialValues::Zero;
  int threads = 1;  // synchronous sweeps split over this many threads (same result), 1 to 256
  double tie_tolerance = 1e-9;  // for the greedy action sets (see greedy_policy)
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const ValueIterationOptions& options);

struct ValueIterationResult {
  Values values;                    // v after the last sweep
  ActionValues q;                   // q(s,a) from v (eq. 4.6)
  TabularPolicy policy{0, 0};       // greedy w.r.t. v, uniform over tied actions
  ActionSets optimal_actions;       // the greedy actions of each state
  int sweeps = 0;                   // one sweep per iteration
  double delta = 0.0;               // max |Δ| of the last sweep
  bool converged = false;           // delta < θ within max_sweeps
  std::vector<double> residuals;    // max |Δ| of every sweep
  long long backups_per_sweep = 0;  // state-action pairs per sweep
};

// Value iteration one sweep at a time (for lessons that pause between sweeps, and benchmarks).
// Packs the model once; the FiniteMdp need not outlive it.
class ValueIteration {
 public:
  ValueIteration(const FiniteMdp& mdp, const ValueIterationOptions& options);  // V₀ per options
  ValueIteration(const FiniteMdp& mdp, const ValueIterationOptions& options, Values initial);
  ~ValueIteration();
  ValueIteration(const ValueIteration&) = delete;
  ValueIteration& operator=(const ValueIteration&) = delete;

  // One sweep of eq. 4.10 over every state; returns max |v_{k+1}(s) − v_k(s)|.
  double sweep();
  const Values& values() const { return v_; }
  int sweeps() const { return sweeps_; }
  long long backups_per_sweep() const { return model_.num_pairs(); }

 private:
  ValueIterationOptions options_;
  SweepModel model_;
  Values v_;
  Values next_;                              // v_{k+1} of a synchronous sweep
  std::vector<State> order_;                 // in-place visiting order
  std::unique_ptr<ParallelSweep> parallel_;  // synchronous sweeps: the state ranges, the threads
  int sweeps_ = 0;
};

// Value iteration from V₀ as chosen in options.initial, or from `initial` (terminal entries are
// set to 0). Without convergence (γ = 1 and returns that grow without end, or max_sweeps too
// small) it stops after max_sweeps, or as soon as a value is no longer finite, with
// converged = false (q, policy and optimal_actions are left empty when values are not finite).
ValueIterationResult value_iteration(const FiniteMdp& mdp,
                                     const ValueIterationOptions& options = {},
                                     const SweepObserver& observer = {});
ValueIterationResult value_iteration(const FiniteMdp& mdp, const ValueIterationOptions& options,
                                     Values initial, const SweepObserver& observer = {});

// V₀(s) = max_a r(s,a) (0 in terminal states), the course notes' start for value iteration.
Values max_reward_values(const FiniteMdp& mdp);

// V₀(s) = min(0, min r(s,a)) / (1 − γ) (0 in terminal states): no return can be lower.
// Throws InvalidOption unless 0 ≤ γ < 1.
Values lower_bound_values(const FiniteMdp& mdp, double gamma);

// V₀ as chosen by `initial`.
Values initial_values(const FiniteMdp& mdp, InitialValues initial, double gamma);

// One synchronous optimality backup B v (eq. 4.10 applied once to every state; the backup of one
// state is in tabular/dp_backup.hpp).
Values bellman_optimality_backup(const FiniteMdp& mdp, const Values& v, double gamma);

// θ = ε(1−γ)/(2γ): stopping when max |Δ| < θ makes the greedy policy ε-optimal and the values
// ε/2-close to v*. Infinite for γ = 0 (one sweep is exact). Throws InvalidOption unless ε > 0
// and 0 ≤ γ < 1 (with γ = 1 there is no such bound).
double theta_for_epsilon(double epsilon, double gamma);

}  // namespace rl::tabular
