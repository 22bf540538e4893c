// Policy evaluation (Sutton & Barto §4.1): the value function v_π of a fixed policy π.
//
// Exact: the Bellman expectation equation (S&B eq. 4.4) is linear in v, so solve it directly:
//   (I − γ P^π) v = r^π                       (sparse LU; terminal states have v = 0)
// Iterative: repeat the expected update (S&B eq. 4.5)
//   v_{k+1}(s) = Σ_a π(a|s) Σ_s' p(s'|s,a) [ r + γ v_k(s') ] = r^π(s) + γ Σ_s' P^π(s,s') v_k(s')
// until max_s |v_{k+1}(s) − v_k(s)| < θ, either synchronously (v_{k+1} from v_k alone) or in place.
#pragma once

#include <memory>
#include <vector>

#include "tabular/dp_types.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {

class ParallelSweep;

struct EvaluationOptions {
  double gamma = 1.0;        // discount, [0, 1]
  double theta = 1e-8;       // stop when max |Δ| of a sweep is below θ, [0, ∞)
  int max_sweeps = 100'000;  // give up (converged = false) after this many sweeps, ≥ 1
  SweepMode mode = SweepMode::Synchronous;
  StateOrder order = StateOrder::Index;  // the in-place visiting order
  int threads = 1;  // synchronous sweeps split over this many threads (same result), 1 to 256
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const EvaluationOptions& options);

struct EvaluationResult {
  Values values;
  int sweeps = 0;
  double delta = 0.0;               // max |Δ| of the last sweep
  bool converged = false;           // delta < θ within max_sweeps
  std::vector<double> residuals;    // max |Δ| of every sweep
  long long backups_per_sweep = 0;  // state-action pairs updated per sweep
};

// v_π by a sparse LU solve of (I − γP^π) v = r^π. Throws InvalidModel when the system is
// singular, saying why: with γ = 1, a state from which π never reaches a terminal state.
// Throws InvalidOption for γ outside [0, 1], InvalidModel for a policy that does not fit the MDP.
Values evaluate_policy_exact(const FiniteMdp& mdp, const TabularPolicy& policy, double gamma);

// Iterative policy evaluation one sweep at a time (for lessons that pause between sweeps, and
// benchmarks). Packs the policy's chain once; the FiniteMdp need not outlive it.
class IterativePolicyEvaluation {
 public:
  IterativePolicyEvaluation(const FiniteMdp& mdp, const TabularPolicy& policy,
                            const EvaluationOptions& options);  // from v₀ = 0
  IterativePolicyEvaluation(const FiniteMdp& mdp, const TabularPolicy& policy,
                            const EvaluationOptions& options, Values initial);
  // The same with the in-place visiting order given, as sweep_order(mdp, options.order) computes
  // it (for callers that evaluate many policies of one MDP, such as policy iteration).
  IterativePolicyEvaluation(const FiniteMdp& mdp, const TabularPolicy& policy,
                            const EvaluationOptions& options, Values initial,
                            std::vector<State> order);
  ~IterativePolicyEvaluation();
  IterativePolicyEvaluation(const IterativePolicyEvaluation&) = delete;
  IterativePolicyEvaluation& operator=(const IterativePolicyEvaluation&) = delete;

  // One sweep of eq. 4.5 over every state; returns max |v_{k+1}(s) − v_k(s)|.
  double sweep();
  const Values& values() const {
    sync_values();
    return v_;
  }
  Values& values() {  // the caller may change v: the next in-place sweep starts from it
    sync_values();
    values_changed_ = true;
    return v_;
  }
  int sweeps() const { return sweeps_; }
  long long backups_per_sweep() const { return chain_.num_backups; }

 private:
  EvaluationOptions options_;
  PolicyChain chain_;
  mutable Values v_;
  Values next_;               // v_{k+1} of a synchronous sweep
  std::vector<State> order_;  // in-place visiting order
  // In place: the chain renumbered in order_, and v in that order. Between sweeps w_ holds the
  // newest values; v_ is brought up to date only when values() is asked for.
  OrderedChain ordered_;
  std::vector<double> w_;
  mutable bool values_stale_ = false;  // w_ is newer than v_
  bool values_changed_ = true;         // v_ may differ from w_ (start, or values() handed out)
  void sync_values() const;
  std::unique_ptr<ParallelSweep> parallel_;  // synchronous sweeps: the state ranges, the threads
  int sweeps_ = 0;
};

// Iterative policy evaluation from v₀ = 0, or from `initial` (terminal entries are set to 0).
// A policy that never terminates under γ = 1 does not converge: the run stops after max_sweeps
// with converged = false (or earlier, as soon as a value is no longer finite).
EvaluationResult evaluate_policy(const FiniteMdp& mdp, const TabularPolicy& policy,
                                 const EvaluationOptions& options = {},
                                 const SweepObserver& observer = {});
EvaluationResult evaluate_policy(const FiniteMdp& mdp, const TabularPolicy& policy,
                                 const EvaluationOptions& options, Values initial,
                                 const SweepObserver& observer = {});

// One in-place sweep of eq. 4.5 over the chain in `order`, each new value used at once by later
// backups; returns max |Δ|. The plain version, for reading and for tests.
double sweep_in_place(const PolicyChain& chain, double gamma, Values& v,
                      const std::vector<State>& order);
// The same sweep on the chain renumbered in its order (OrderedChain), with w[i] the value of
// chain.state[i]: the same values, faster. IterativePolicyEvaluation sweeps in place this way.
double sweep_in_place(const OrderedChain& chain, double gamma, double* w);

// One synchronous expected update B^π v (eq. 4.5 applied once to every state).
Values bellman_expectation_backup(const FiniteMdp& mdp, const TabularPolicy& policy,
                                  const Values& v, double gamma);

// The states from which π reaches no terminal state (with positive probability), in index order.
// With γ = 1 these are exactly the states whose v_π is undefined (the returns never end).
std::vector<State> states_never_terminating(const FiniteMdp& mdp, const TabularPolicy& policy);

}  // namespace rl::tabular
