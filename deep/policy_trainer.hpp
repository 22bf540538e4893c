// The trainer of the policy-gradient and actor-critic methods, in the style of the thesis
// "Deep Reinforcement Learning in Physics-Based Simulations" (§3.5): training runs for a number of
// epochs of a fixed number of environment steps; after each epoch the policy is tested, without
// exploration, on a separate environment for a number of test episodes; the best test score
// (mean ± standard deviation over the test episodes) is tracked; and every epoch is one row of a
// CSV log (returns, losses, steps per second).
//
// Any learner plugs in through PolicyLearner: REINFORCE, A2C, PPO (on-policy) and DDPG, TD3, SAC
// (off-policy) all implement it. The interface is called once per epoch and once per test step,
// never per training transition, so its virtual calls cost nothing measurable.
//
//   rl::deep::Ppo ppo(options, rng);                       // owns its training environment(s)
//   rl::deep::CartPole test_env;
//   rl::deep::TrainerOptions t{.epochs = 40, .steps_per_epoch = 5000, .test_episodes = 100};
//   rl::deep::TrainerResult r = rl::deep::train_policy(ppo, test_env, rng, t);
//   fmt::print("best {:.1f} ± {:.1f}\n", r.best_mean, r.best_std);
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "deep/control_environment.hpp"

namespace rl::deep {

// Means over the gradient updates of one train() call. NaN where a learner has no such quantity
// (REINFORCE without a baseline has no value loss, DDPG no entropy, ...).
struct UpdateStats {
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();
  long long updates = 0;         // gradient steps taken (of the actor, or of the shared network)
  double policy_loss = none;     // the actor's loss (PPO: −L^CLIP; DDPG/TD3: −Q(s, μ(s)))
  double value_loss = none;      // the critic's loss (mean of the twin critics' for TD3/SAC)
  double entropy = none;         // mean entropy of the policy (SAC: −mean log π)
  double approx_kl = none;       // PPO: mean of log π_old − log π over the last epoch's batches
  double clip_fraction = none;   // PPO-clip: fraction of samples with |r − 1| > ε
  double kl_coefficient = none;  // PPO adaptive KL: β after this call
  double entropy_coefficient = none;  // SAC: α after this call
};

// What one train() call did.
struct TrainingChunk {
  long long steps = 0;                  // environment steps taken in this call
  std::vector<double> episode_returns;  // undiscounted returns of the episodes that ended
  std::vector<long long> episode_ends;  // the learner's total step count when each ended
  UpdateStats stats;
};

class PolicyLearner {
 public:
  virtual ~PolicyLearner() = default;

  virtual std::string name() const = 0;  // e.g. "PPO-clip", "SAC"

  // Trains on the learner's own training environment(s) for `steps` more environment steps
  // (learners with K synchronous environments count K steps per synchronous step and may round
  // up to a multiple of K), updating as the algorithm prescribes. An episode or a rollout in
  // progress at the end carries over to the next call, so two calls of n steps do what one call
  // of 2n does. Episodic learners (REINFORCE) finish the episode in progress instead.
  virtual TrainingChunk train(long long steps, Rng& rng) = 0;

  virtual long long steps_done() const = 0;  // environment steps trained so far

  // True if the learner acts with continuous actions (env.step_continuous), false for discrete.
  virtual bool continuous_actions() const = 0;

  // The test-time action for observation `obs`, without exploration: the most probable action of
  // a categorical policy (returned), or the mean action of a Gaussian policy (squashed and scaled
  // to the environment's bounds if the learner does so) written to `action`, of action_size()
  // numbers (the return value is then 0). Not const: learners may use internal buffers.
  virtual int test_action(std::span<const double> obs, std::span<double> action) = 0;
};

// Test episodes of the learner's test-time policy.
struct PolicyEvaluation {
  double mean_return = 0.0;
  double std_return = 0.0;  // population standard deviation over the episodes
  double min_return = 0.0;
  double max_return = 0.0;
  double mean_length = 0.0;
  std::vector<double> returns;
};

// `episodes` ≥ 1 episodes on `env` (start states from rng). Continuous learners need an
// environment with action_size() ≥ 1. Throws rl::InvalidOption otherwise.
PolicyEvaluation evaluate_policy(PolicyLearner& learner, ControlEnvironment& env, int episodes,
                                 Rng& rng);

struct TrainerOptions {
  int epochs = 10;                   // ≥ 1
  long long steps_per_epoch = 5000;  // ≥ 1
  int test_episodes = 10;            // ≥ 1, after every epoch
  std::uint64_t test_seed = 0;       // epoch k tests on start states from make_rng(test_seed, k)
  // Stop after the first epoch whose test mean is ≥ this (e.g. 475 for CartPole-v1).
  double stop_at_score = std::numeric_limits<double>::infinity();
  std::string csv_path = {};  // if not empty: one row per epoch is written there
};

struct EpochRecord {
  int epoch = 0;           // 1-based
  long long steps = 0;     // the learner's total environment steps at the end of the epoch
  int train_episodes = 0;  // training episodes that ended during the epoch
  double train_return_mean = UpdateStats::none;  // their mean return (NaN if none ended)
  PolicyEvaluation test;
  UpdateStats stats;
  double train_seconds = 0.0;     // wall time of train() (testing excluded)
  double steps_per_second = 0.0;  // steps of this epoch / train_seconds
};

struct TrainerResult {
  std::vector<EpochRecord> epochs;
  std::vector<double> episode_returns;  // every training episode, in order
  std::vector<long long> episode_ends;  // the step at which each ended
  int best_epoch = 0;                   // 1-based epoch of the best test mean
  double best_mean = 0.0;
  double best_std = 0.0;
  double train_seconds = 0.0;
  double steps_per_second = 0.0;  // all training steps / train_seconds
  // The total step count of the first epoch whose test mean is ≥ threshold, or −1.
  long long first_step_reaching(double threshold) const;
};

// Runs options.epochs epochs (or fewer, with stop_at_score), calling on_epoch after each.
// Throws rl::InvalidOption for out-of-range options, and std::runtime_error naming the path if
// the CSV file cannot be written.
TrainerResult train_policy(PolicyLearner& learner, ControlEnvironment& test_env, Rng& rng,
                           const TrainerOptions& options = {},
                           const std::function<void(const EpochRecord&)>& on_epoch = {});

// The CSV header and rows train_policy writes:
//   epoch,steps,train_episodes,train_return_mean,test_mean,test_std,test_min,test_max,
//   policy_loss,value_loss,entropy,approx_kl,clip_fraction,kl_coefficient,entropy_coefficient,
//   updates,train_seconds,steps_per_second
// (NaN written as an empty field).
std::string training_csv_header();
std::string training_csv_row(const EpochRecord& record);

}  // namespace rl::deep
