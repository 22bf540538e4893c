// The cross-entropy method (CEM) for model-predictive control: Rubinstein (1999), "The
// cross-entropy method for combinatorial and continuous optimization"; as an MPC planner in
// Botev et al. (2013) and in PETS (Chua, Calandra, McAllister & Levine 2018, "Deep reinforcement
// learning in a handful of trials using probabilistic dynamics models").
//
// A diagonal Gaussian over action sequences, mean μ_t and standard deviation σ_t for every step
// t < H and action component. Each iteration:
//
//   a⁽ⁱ⁾_t = clip(μ_t + σ_t ⊙ ε⁽ⁱ⁾_t, low, high),  ε ~ N(0, I),   i = 1 … P
//   R⁽ⁱ⁾   = predicted return of a⁽ⁱ⁾ through the model (deep/mpc_model.hpp)
//   E      = the ⌈ρ P⌉ candidates with the largest R (the elites; ties: the lower index)
//   μ_t    ← α μ_t + (1 − α) mean_{i∈E} a⁽ⁱ⁾_t,   σ_t ← α σ_t + (1 − α) std_{i∈E} a⁽ⁱ⁾_t
//
// After the last iteration the controller applies μ_0 and keeps the plan for the next step:
// warm start μ_t ← μ_{t+1}, the last step re-initialised to the middle of the box, and every
// σ_t back to the initial σ (the sequence is one step older, its spread is not trusted).
//
// With the defaults (H = 30, P = 300, 5 iterations: 45,000 simulated steps per control step) and
// Pendulum-v1's own dynamics (deep/pendulum_model.hpp), 20 episodes from random starts scored a
// mean return of −131 (lesson-mpc --episodes 20), at 2.3 ms of one core per control step in the
// dev build (bench-mpc; the same with -O3 -march=native), against the 50 ms of Pendulum's dt.
//
// Everything is drawn from the caller's Rng in a fixed order (candidate by candidate, step by
// step, component by component), so a seed gives one plan. No allocation per simulated step: the
// population and its buffers are members, sized once.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "deep/mpc_model.hpp"

namespace rl::deep {

struct CemOptions {
  int horizon = 30;             // H, steps planned ahead, >= 1
  int population = 300;         // P, candidate sequences per iteration, >= 2
  double elite_fraction = 0.1;  // ρ in (0, 1]: ⌈ρ P⌉ elites (at least 1)
  int iterations = 5;           // refinements of the Gaussian per control step, >= 1
  // σ at the start of each plan, as a fraction of the box's half-width (high − low)/2: finite, > 0.
  double initial_std = 1.0;
  double smoothing = 0.0;  // α in [0, 1): weight of the old μ, σ in each update (PETS: 0.1)
};

// What one iteration did.
struct CemIteration {
  double elite_mean_return = 0.0;    // mean predicted return of the elites
  double best_return = 0.0;          // the best candidate's predicted return
  Eigen::VectorXd elite_first_mean;  // mean of the elites' first actions (d)
  Eigen::VectorXd elite_first_std;   // their standard deviation (d): the distribution shrinking
};

// What one plan (one control step) did.
struct CemPlan {
  std::vector<CemIteration> iterations;
  Eigen::VectorXd action;  // μ_0 after the last iteration: the action applied
  Eigen::VectorXd mean;    // the final μ, (d·H), action t in entries [t·d, (t+1)·d)
};

class CemPlanner final : public MpcPlanner {
 public:
  // Validates the options and the box (rl::InvalidOption naming the option and its range).
  CemPlanner(const CemOptions& options, const ActionBox& box);

  std::string name() const override { return "CEM"; }
  int horizon() const override { return options_.horizon; }
  // plan(...).action as a span.
  std::span<const double> act(BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& state,
                              Rng& rng) override;
  void reset() override;  // μ to the middle of the box, σ to the initial σ

  // One control step's search from `state`, starting from the current (warm-started) μ, σ.
  // Leaves the warm-started μ, σ for the next call. The record is valid until the next plan().
  const CemPlan& plan(BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng);
  // μ_t ← μ_{t+1}, μ_{H−1} ← middle of the box, σ ← initial σ (plan() calls it at its end).
  void shift();

  const CemOptions& options() const { return options_; }
  const ActionBox& box() const { return box_; }
  int elites() const { return elites_; }
  const Eigen::VectorXd& mean() const { return mean_; }  // μ (d·H), the warm start of the next plan
  const Eigen::VectorXd& stddev() const { return std_; }         // σ (d·H)
  void set_mean(const Eigen::Ref<const Eigen::VectorXd>& mean);  // (d·H) entries, e.g. for tests
  // The last iteration's population ((d·H)×P) and predicted returns (P).
  const Eigen::MatrixXd& population() const { return population_; }
  const Eigen::VectorXd& returns() const { return returns_; }

 private:
  CemOptions options_;
  ActionBox box_;
  int d_;
  int elites_;
  Eigen::VectorXd middle_, initial_std_;  // per step and component (d·H)
  Eigen::VectorXd mean_, std_;
  Eigen::MatrixXd population_;
  Eigen::VectorXd returns_;
  std::vector<int> order_;
  Eigen::VectorXd elite_mean_, elite_var_;
  SequenceEvaluator evaluator_;
  CemPlan plan_;
};

}  // namespace rl::deep
