// What lesson-actor-critic computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "deep/control_environment.hpp"
#include "deep/policy_trainer.hpp"
#include "lessons/cli/policy_training.hpp"

namespace rl::lessons {

// Pendulum-v1 counts as learned at a test mean ≥ −200.
inline constexpr double kPendulumThreshold = -200.0;

// How a learner is trained and timed: the lesson passes cli::run_policy_training with its output
// (a progress bar, --trace, --csv); empty: deep::train_policy alone, timed.
using PendulumTrainer = std::function<cli::PolicyRun(
    deep::PolicyLearner& learner, deep::ControlEnvironment& test_env, Rng& rng,
    const deep::TrainerOptions& options, bool on_policy, const std::string& file_stem)>;

// ---- DDPG, TD3 and SAC with test checkpoints --------------------------------------------------

struct OffPolicySettings {
  // By name: "ddpg" (Lillicrap et al. 2016), "td3" (Fujimoto et al. 2018), "sac" (Haarnoja et
  // al. 2018). Each keeps its defaults apart from the options below.
  std::vector<std::string> learners = {"ddpg", "td3", "sac"};
  int steps = 12000;        // rounded up to whole eval_every intervals
  int eval_every = 1000;    // a test of the mean action (no noise) every this many steps
  int eval_episodes = 100;  // episodes of each test
  double gamma = 0.99;
  double tau = 0.005;  // Polyak step of the target networks
  int batch = 64;
  long long warmup = 1000;  // random actions, and no update, for this many steps
  std::uint64_t seed = 1;   // seed number k trains from derive_seed(seed, k − 1)
  int seeds = 1;
};

// One trained off-policy learner: its run, and the actor μ(s) and critic Q(s, a) it learned.
struct OffPolicyLearner {
  cli::PolicyRun run;
  std::shared_ptr<deep::PolicyLearner> learner;
  std::function<void(std::span<const double> obs, std::span<double> action)> mean_action;
  std::function<double(std::span<const double> obs, std::span<const double> action)> q_value;
};

// Each learner trained on Pendulum-v1, one list per seed number (1, 2, ...). Throws
// rl::InvalidOption for an unknown learner name.
std::vector<std::vector<OffPolicyLearner>> off_policy_runs(const OffPolicySettings& settings,
                                                           const PendulumTrainer& trainer = {});

// ---- PPO (on-policy) on the same task ---------------------------------------------------------

struct PpoPendulumSettings {
  int steps = 12000;
  int eval_every = 1000;
  int eval_episodes = 100;
  int rollout = 1024;      // steps of each of the 4 environments per rollout
  std::uint64_t seed = 1;  // trains from derive_seed(seed, 0), as the off-policy seed number 1
};

// PPO-clip with the RL Zoo's Pendulum settings (γ 0.9, lr 1e-3, 10 epochs, 4 environments).
cli::PolicyRun ppo_pendulum(const PpoPendulumSettings& settings,
                            const PendulumTrainer& trainer = {});

// ---- the comparison table (steps to −200, best test ± std, steps/s) ------------------------

struct PendulumComparison {
  std::vector<cli::PolicyRun> runs;     // seed 1's off-policy learners, then PPO if run
  std::vector<long long> steps_to_200;  // each run's first test ≥ −200, or −1
};

PendulumComparison pendulum_comparison(const std::vector<OffPolicyLearner>& off_policy,
                                       const std::optional<cli::PolicyRun>& ppo);

// ---- V(s) = Q(s, μ(s)) and μ(s) over (θ, θ̇) ------------------------------------------------

struct PendulumGrid {
  std::vector<double> omegas;   // θ̇ of each row, the largest first (−8 … 8 rad/s, 9 cells)
  std::vector<double> thetas;   // θ of each column (−π … π, 13 cells; 0 is upright)
  std::vector<double> values;   // Q(s, μ(s)), row by row
  std::vector<double> torques;  // μ(s), row by row
};

// The learner's V(s) = Q(s, μ(s)) and torque μ(s) at the cell centres, s = (cos θ, sin θ, θ̇).
PendulumGrid pendulum_grid(const OffPolicyLearner& learner);

}  // namespace rl::lessons
