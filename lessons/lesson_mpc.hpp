// What lesson-mpc computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "deep/cem.hpp"
#include "deep/model_based_rl.hpp"
#include "deep/pendulum.hpp"
#include "lessons/cli/policy_training.hpp"

namespace rl::lessons {

// The bar of the model-based section: a mean return of −300 on Pendulum-v1.
inline constexpr double kModelBasedThreshold = -300.0;

// ---- planning with Pendulum-v1's own dynamics ------------------------------------------------

struct TrueModelSettings {
  std::string planner = "cem";  // "cem" or "random" (random shooting)
  int horizon = 30;
  int population = 300;  // CEM's P; random shooting evaluates population × iterations candidates
  int iterations = 5;    // CEM's iterations
  int episodes = 5;      // episode e starts from the reset of make_rng(seed, 100 + e)
  int episode_steps = 200;  // Pendulum's time limit
  std::uint64_t seed = 1;
};

struct TrueModelEpisodes {
  std::vector<double> returns;  // one per episode
  std::vector<deep::Pendulum::State> starts;
  double mean = 0.0;
  double stddev = 0.0;  // population standard deviation over the episodes
  double min = 0.0;
  long long control_steps = 0;  // plans made (episodes × episode_steps)
};

// Receding-horizon control of Pendulum-v1 with its own dynamics (deep/pendulum_model.hpp). Every
// planner sees the same start states. Throws rl::InvalidOption for an unknown planner.
TrueModelEpisodes true_model_episodes(const TrueModelSettings& settings);

// ---- CEM's distribution at one state -----------------------------------------------------------

struct CemShrinking {
  deep::Pendulum::State state{};
  std::vector<double> elite_return;  // per iteration: the elites' mean predicted return
  std::vector<double> first_mean;    // the elites' mean first torque
  std::vector<double> first_std;     // and its standard deviation
  double action = 0.0;               // the torque applied
};

// One CEM plan (one control step, from a fresh planner) at `state` with the true model.
CemShrinking cem_shrinking(const deep::CemOptions& options, const deep::Pendulum::State& state,
                           std::uint64_t seed);

// ---- model-based RL against SAC ----------------------------------------------------------------

struct ModelBasedSettings {
  long long budget = 5000;          // environment steps, whole episodes
  deep::ModelBasedOptions options;  // the ensemble, CEM, random steps, fits
  std::uint64_t seed = 1;           // seed number k runs from derive_seed(seed, k − 1)
  int seed_number = 1;
  int average_over = 5;  // the score: the mean return of the last this many MPC episodes
};

struct ModelBasedRun {
  std::vector<deep::ModelBasedIteration> iterations;
  std::vector<double> returns;        // every episode's return, the random ones first
  std::vector<long long> ends;        // the step at which each ended
  std::vector<double> score;          // per MPC episode: the mean of the last ≤ average_over MPC
  std::vector<long long> score_at;    // episodes' returns, and the step it was reached at
  double final_score = 0.0;           // score.back()
  long long steps_to_threshold = -1;  // first score_at with score ≥ −300, or −1
};

ModelBasedRun model_based_run(const ModelBasedSettings& settings);

struct SacSettings {
  long long budget = 5000;
  int eval_every = 500;  // a test of the mean action every this many steps
  int eval_episodes = 10;
  long long warmup = 1000;  // SAC's random steps before the first update
  std::uint64_t seed = 1;
  int seed_number = 1;
};

struct SacRun {
  cli::PolicyRun run;
  double final_score = 0.0;           // the last test mean
  long long steps_to_threshold = -1;  // the first test mean ≥ −300, or −1
};

// SAC (deep/sac.hpp) with its defaults on Pendulum-v1, tested every eval_every steps.
SacRun sac_run(const SacSettings& settings);

}  // namespace rl::lessons
