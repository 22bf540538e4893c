// Batch TD(0) and batch Monte Carlo (Sutton & Barto §6.3, Figure 6.2).
//
// All the episodes seen so far form a batch. The batch is presented again and again; in each
// presentation (a sweep) the increments of every time step are summed, and V changes only
// once, by the sum:
//
//   batch TD(0):  ΔV(S_t) += α [ R_{t+1} + γ V(S_{t+1}) − V(S_t) ]   for every step t   (6.2)
//   batch MC:     ΔV(S_t) += α [ G_t − V(S_t) ]                      for every step t   (6.1)
//   V ← V + ΔV,   until max_s |ΔV(s)| < θ
//
// With α small enough this converges, whatever V started from (for the states in the batch):
// batch MC to the average of the returns that followed each state (every visit), and batch TD(0)
// to the certainty-equivalence estimate, the exact v of the maximum-likelihood model of the
// batch (the observed transition frequencies and mean rewards, §6.3). Convergence needs
// α · N(s) < 1 for the most visited state (N(s): the visits of s in the batch); otherwise the
// sweeps overshoot and diverge, and solve() stops and reports it.
//
// Identical steps give identical increments, so the batch keeps each distinct step — (S_t,
// R_{t+1}, S_{t+1}) for TD, (S_t, G_t) for MC — once, with the number of times it occurred: a
// sweep costs the number of distinct steps, not the length of the batch.
//
//   BatchPrediction batch(mdp.num_states(), {.method = BatchMethod::Td, .alpha = 0.001});
//   for (...) { batch.add_episode(episode); BatchResult r = batch.solve(); ... batch.v() ... }
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "mdp/policy.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/prediction_common.hpp"

namespace rl::tabular {

enum class BatchMethod : std::uint8_t { Td, MonteCarlo };

struct BatchPredictionOptions {
  BatchMethod method = BatchMethod::Td;
  double alpha = 0.001;        // step size in (0, 1]; the book's Figure 6.2 uses 0.001
  double gamma = 1.0;          // discount in [0, 1]
  double theta = 1e-6;         // stop when max |ΔV| of a sweep is below θ, θ > 0
  int max_sweeps = 1'000'000;  // give up (converged = false) after this many sweeps, ≥ 1
  double initial_value = 0.0;  // V_0(s) for every state (finite)
};

struct BatchResult {
  int sweeps = 0;          // presentations of the batch in this solve()
  double delta = 0.0;      // max |ΔV| of the last sweep
  bool converged = false;  // delta < θ within max_sweeps
};

class BatchPrediction {
 public:
  BatchPrediction(int num_states, BatchPredictionOptions options = {});

  // Adds an episode to the batch. A truncated episode's steps are kept by TD (its last step
  // bootstraps from V(S_T)) and dropped by MC (it has no complete returns). Throws
  // std::invalid_argument for a state out of range or states and rewards of different lengths.
  void add_episode(const mdp::Episode& episode);
  // Presents the batch until max |ΔV| < θ (or max_sweeps), starting from the current V.
  BatchResult solve();
  // One presentation of the batch: V ← V + ΔV. Returns max_s |ΔV(s)|.
  double sweep();

  const Values& v() const { return v_; }
  void set_v(State s, double value) { v_(s) = value; }
  int num_states() const { return static_cast<int>(v_.size()); }
  long long num_episodes() const { return episodes_; }  // episodes in the batch
  long long num_steps() const { return steps_; }        // their steps (the increments a sweep sums)
  int num_distinct_steps() const { return static_cast<int>(entries_.size()); }
  const BatchPredictionOptions& options() const { return options_; }

  // One distinct step of the batch and how often it occurred.
  struct Entry {
    State state;    // S_t
    double reward;  // TD: R_{t+1}; MC: the return G_t
    State next;     // TD: S_{t+1}, −1 when it is terminal (or for MC)
    double count;   // occurrences in the batch
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void add(State state, double reward, State next);

  BatchPredictionOptions options_;
  Values v_;
  Values increment_;  // ΔV of a sweep
  std::vector<Entry> entries_;
  std::map<std::tuple<State, double, State>, std::size_t> index_;  // entry of each distinct step
  std::vector<double> returns_;                                    // G_t of the episode being added
  long long episodes_ = 0;
  long long steps_ = 0;
};

}  // namespace rl::tabular
