// Model-based RL with model-predictive control (Nagabandi, Kahn, Fearing & Levine 2018, "Neural
// network dynamics for model-based deep reinforcement learning with model-free fine-tuning",
// Algorithm 1; the ensemble and the CEM planner as in PETS, Chua et al. 2018, "Deep reinforcement
// learning in a handful of trials using probabilistic dynamics models"):
//
//   D ← transitions of random actions (random_steps)
//   repeat:
//     fit the ensemble f_θ1..K to all of D           (deep/dynamics_ensemble.hpp)
//     run episodes_per_iteration episodes with MPC:  at each step, CEM through the ensemble
//       (each candidate's return averaged over the members) and apply the first action
//     D ← D ∪ the new transitions
//
// The state the model sees is the environment's observation (for Pendulum-v1 (cos θ, sin θ, θ̇));
// the reward is a known function of it (pendulum_observation_reward), as in both papers.
//
// Every iteration also measures how good the model is on data it has NOT trained on: before the
// new episodes join D, the k-step open-loop error of the current ensemble on them (start at a
// real state, feed the real actions, compare the prediction after k steps with the real state).
//
// Cost, at the defaults (3 members of {64} ReLU units, CEM with H = 15, P = 200, 3 iterations):
// one member's forward pass over the population is ≈ 2·(4·64 + 64·3)·200 ≈ 0.18 MFLOP, and a
// control step makes K·H·I = 135 of them, ≈ 24 MFLOP: ≈ 5 ms at ~5 GFLOP/s (bench-mpc: 4.4 ms in
// the dev build, 2.5 ms with -O3 -march=native). A 5,000-step run plans 4,000 steps, ≈ 25 s; the
// fits (2,000 + 500 per episode Adam steps of 64 transitions per member) take about a second in
// all. Measured on Pendulum-v1 (lesson-mpc --seeds 5): seeds 1–5 passed a mean of −300 over their
// last five planned episodes after 1,400, 1,800, 1,200, 1,200 and 1,200 steps and stood at −240,
// −129, −120, −195 and −121 after 5,000; SAC with its defaults passed −300 after 3,500–4,500 steps.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "deep/cem.hpp"
#include "deep/control_environment.hpp"
#include "deep/dynamics_ensemble.hpp"
#include "deep/pendulum.hpp"

namespace rl::deep {

// Pendulum-v1's reward from the observation (cos θ, sin θ, θ̇) and the torque u:
//   r = −(θ² + 0.1 θ̇² + 0.001 u²),   θ = atan2(sin θ, cos θ),   u clipped to ±max_torque
// (of the state before the step, as the environment computes it).
BatchReward pendulum_observation_reward(const PendulumOptions& options = {});

// The k-step open-loop error of the ensemble on one real trajectory: observations (n×(T+1)),
// actions (d×T). For each start t = 0 … T − K, every member predicts k = 1 … K steps ahead from
// the real state with the real actions, the prediction is the members' mean, and
//   error[k−1] = sqrt( mean over the starts and the n components of (ŝ_{t+k} − s_{t+k})² ).
// Throws rl::InvalidOption if T < K or the sizes do not match.
std::vector<double> open_loop_rmse(DynamicsEnsemble& ensemble,
                                   const Eigen::Ref<const Eigen::MatrixXd>& observations,
                                   const Eigen::Ref<const Eigen::MatrixXd>& actions, int max_k);

struct ModelBasedOptions {
  DynamicsEnsembleOptions ensemble = {};
  CemOptions cem = {.horizon = 15,
                    .population = 200,
                    .elite_fraction = 0.1,
                    .iterations = 3,
                    .initial_std = 1.0,
                    .smoothing = 0.0};
  long long random_steps = 1000;    // uniform random actions first (whole episodes), >= 1
  int episodes_per_iteration = 1;   // MPC episodes between two fits, >= 1
  int first_gradient_steps = 2000;  // Adam steps per member on the random data, >= 1
  int gradient_steps = 500;         // Adam steps per member after each later iteration, >= 1
  int error_horizon = 15;           // K of the k-step prediction error, >= 1
};

// What one iteration did. Iteration 0 collects the random data; iteration i ≥ 1 runs MPC.
struct ModelBasedIteration {
  int iteration = 0;
  long long steps = 0;  // environment steps in total at the end of this iteration
  std::vector<double> episode_returns;
  std::vector<long long> episode_ends;  // the total step count when each episode ended
  // The k-step error (k = 1 … error_horizon) of the model before it trained on this iteration's
  // episodes, averaged over them; empty for iteration 0 (no model yet).
  std::vector<double> prediction_rmse;
  EnsembleTraining training;  // the fit after this iteration's data joined the dataset
  int dataset_size = 0;
};

class ModelBasedRl {
 public:
  // Needs an environment with continuous actions (action_size() >= 1). Validates the options
  // (rl::InvalidOption naming the option) and initialises the ensemble from rng.
  ModelBasedRl(std::unique_ptr<ControlEnvironment> env, BatchReward reward,
               const ModelBasedOptions& options, Rng& rng);

  // One iteration: collects (random actions the first time, MPC after), measures the error of the
  // current model on the new episodes, adds them to the dataset and fits the ensemble.
  ModelBasedIteration iterate(Rng& rng);
  // Iterations until at least `steps` environment steps have been taken in total (whole
  // episodes), with `on_iteration` called after each.
  std::vector<ModelBasedIteration> run(
      long long steps, Rng& rng,
      const std::function<void(const ModelBasedIteration&)>& on_iteration = {});

  long long steps_done() const { return steps_; }
  int iterations_done() const { return iteration_; }
  const ModelBasedOptions& options() const { return options_; }
  DynamicsEnsemble& ensemble() { return ensemble_; }
  EnsembleModel& model() { return model_; }
  CemPlanner& planner() { return planner_; }
  const TransitionDataset& dataset() const { return data_; }
  ControlEnvironment& environment() { return *env_; }

 private:
  // One episode, random or by MPC, its trajectory kept in obs_/act_. Returns its return.
  double episode(bool random, Rng& rng, int& length);

  ModelBasedOptions options_;
  std::unique_ptr<ControlEnvironment> env_;
  int n_, d_;
  ActionBox box_;
  DynamicsEnsemble ensemble_;
  EnsembleModel model_;
  CemPlanner planner_;
  TransitionDataset data_;
  long long steps_ = 0;
  int iteration_ = 0;
  Eigen::MatrixXd obs_, act_;  // the last episode: n×(T+1), d×T
  Eigen::VectorXd state_;
  std::vector<double> action_;
};

}  // namespace rl::deep
