// Training a PolicyLearner in a lesson: the trainer with a progress bar, the learning curves as
// chart series, and one row of the on-/off-policy comparison table in the thesis's format
// (steps to a threshold, best test score ± std, steps per second). Shared by lesson-pg and
// lesson-actor-critic.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "deep/policy_trainer.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/table.hpp"

namespace rl::cli {

struct PolicyRun {
  std::string name;  // the learner's name, e.g. "PPO-clip"
  std::string task;  // e.g. "CartPole-v1"
  bool on_policy = true;
  deep::TrainerResult result;
  double seconds = 0.0;  // wall time including the tests
};

// train_policy with a progress bar on a terminal (silent with --quick or when piped), and with
// --csv DIR the trainer's per-epoch log written to DIR/<file_stem>-training.csv.
PolicyRun run_policy_training(Output& out, deep::PolicyLearner& learner,
                              deep::ControlEnvironment& test_env, Rng& rng,
                              const deep::TrainerOptions& options, const std::string& task,
                              bool on_policy, const std::string& file_stem);

// The --trace line of one train() call: its label, the learner's step count, the number of
// updates and every statistic the learner reports (NaN ones left out), and a test mean if not NaN.
std::string trace_line(const std::string& label, long long steps, const deep::UpdateStats& stats,
                       double test_mean);

// Mean of the last `width` values up to each point (fewer at the start).
std::vector<double> moving_average(const std::vector<double>& y, int width);

// The moving average of the training episodes' returns against the step at which each ended.
text::Series training_curve(const std::string& name, const deep::TrainerResult& result, int width);
// The test mean after each epoch against the learner's step count.
text::Series test_curve(const std::string& name, const deep::TrainerResult& result);

// The comparison table, one row per run (name the task in the title): policy (on/off), steps to
// `threshold` (or "never"), the best test mean and the std of that epoch's test episodes, the
// last test mean, training steps per second (tests excluded), wall seconds.
text::Table comparison_table(const std::string& title, const std::vector<PolicyRun>& runs,
                             double threshold);

// One row per seed and one column per learner: when each first reached the threshold, as
// `first_reaching(learner index, run)` says (a step or an episode count; ≤ 0: never), and a last
// row "<reached_label>" with "k of N".
text::Table per_seed_table(
    const std::string& title, const std::vector<std::vector<PolicyRun>>& per_seed,
    const std::function<long long(std::size_t, const PolicyRun&)>& first_reaching,
    const std::string& reached_label);

}  // namespace rl::cli
