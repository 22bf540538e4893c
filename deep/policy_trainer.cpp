#include "deep/policy_trainer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/flush_denormals.hpp"

namespace rl::deep {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check_options(const TrainerOptions& o) {
  if (o.epochs < 1) throw InvalidOption(fmt::format("trainer: epochs = {} must be ≥ 1", o.epochs));
  if (o.steps_per_epoch < 1)
    throw InvalidOption(
        fmt::format("trainer: steps_per_epoch = {} must be ≥ 1", o.steps_per_epoch));
  if (o.test_episodes < 1)
    throw InvalidOption(fmt::format("trainer: test_episodes = {} must be ≥ 1", o.test_episodes));
  if (std::isnan(o.stop_at_score))
    throw InvalidOption("trainer: stop_at_score is NaN (use +infinity to never stop early)");
}

// A field of the CSV: empty for NaN, else the shortest exact representation.
std::string field(double x) {
  return std::isnan(x) ? std::string() : fmt::format("{}", x);
}

}  // namespace

PolicyEvaluation evaluate_policy(PolicyLearner& learner, ControlEnvironment& env, int episodes,
                                 Rng& rng) {
  if (episodes < 1)
    throw InvalidOption(fmt::format("evaluate_policy: episodes = {} must be ≥ 1", episodes));
  const bool continuous = learner.continuous_actions();
  if (continuous && env.action_size() < 1)
    throw InvalidOption(
        fmt::format("evaluate_policy: {} acts with continuous actions, but {} has none",
                    learner.name(), env.name()));
  std::vector<double> action(static_cast<size_t>(std::max(env.action_size(), 1)), 0.0);
  std::span<double> action_view(action.data(), static_cast<size_t>(env.action_size()));

  PolicyEvaluation eval;
  eval.returns.reserve(static_cast<size_t>(episodes));
  double total_length = 0.0;
  for (int e = 0; e < episodes; ++e) {
    std::span<const double> obs = env.reset(rng);
    double total = 0.0;
    for (;;) {
      const int a = learner.test_action(obs, action_view);
      const ControlStep s = continuous ? env.step_continuous(action_view, rng) : env.step(a, rng);
      total += s.reward;
      if (s.terminated || s.truncated) break;
      obs = s.observation;
    }
    total_length += env.elapsed_steps();
    eval.returns.push_back(total);
  }
  const double n = static_cast<double>(episodes);
  eval.mean_return = std::accumulate(eval.returns.begin(), eval.returns.end(), 0.0) / n;
  double squares = 0.0;
  for (double g : eval.returns) squares += (g - eval.mean_return) * (g - eval.mean_return);
  eval.std_return = std::sqrt(squares / n);
  eval.min_return = *std::min_element(eval.returns.begin(), eval.returns.end());
  eval.max_return = *std::max_element(eval.returns.begin(), eval.returns.end());
  eval.mean_length = total_length / n;
  return eval;
}

long long TrainerResult::first_step_reaching(double threshold) const {
  for (const EpochRecord& e : epochs)
    if (e.test.mean_return >= threshold) return e.steps;
  return -1;
}

std::string training_csv_header() {
  return "epoch,steps,train_episodes,train_return_mean,test_mean,test_std,test_min,test_max,"
         "policy_loss,value_loss,entropy,approx_kl,clip_fraction,kl_coefficient,"
         "entropy_coefficient,updates,train_seconds,steps_per_second";
}

std::string training_csv_row(const EpochRecord& r) {
  const UpdateStats& s = r.stats;
  return fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.epoch, r.steps, r.train_episodes,
      field(r.train_return_mean), field(r.test.mean_return), field(r.test.std_return),
      field(r.test.min_return), field(r.test.max_return), field(s.policy_loss), field(s.value_loss),
      field(s.entropy), field(s.approx_kl), field(s.clip_fraction), field(s.kl_coefficient),
      field(s.entropy_coefficient), s.updates, field(r.train_seconds), field(r.steps_per_second));
}

TrainerResult train_policy(PolicyLearner& learner, ControlEnvironment& test_env, Rng& rng,
                           const TrainerOptions& options,
                           const std::function<void(const EpochRecord&)>& on_epoch) {
  check_options(options);
  std::ofstream csv;
  if (!options.csv_path.empty()) {
    csv.open(options.csv_path);
    if (!csv)
      throw std::runtime_error(
          fmt::format("trainer: cannot write the CSV log '{}'", options.csv_path));
    csv << training_csv_header() << '\n';
  }

  const FlushDenormals no_denormals;  // as train_dqn: subnormal floats slow Eigen down tenfold
  TrainerResult result;
  result.best_mean = -std::numeric_limits<double>::infinity();
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    EpochRecord record;
    record.epoch = epoch;

    const auto start = std::chrono::steady_clock::now();
    TrainingChunk chunk = learner.train(options.steps_per_epoch, rng);
    record.train_seconds = seconds_since(start);

    record.steps = learner.steps_done();
    record.stats = chunk.stats;
    record.train_episodes = static_cast<int>(chunk.episode_returns.size());
    if (!chunk.episode_returns.empty())
      record.train_return_mean =
          std::accumulate(chunk.episode_returns.begin(), chunk.episode_returns.end(), 0.0) /
          static_cast<double>(chunk.episode_returns.size());
    record.steps_per_second =
        record.train_seconds > 0.0 ? static_cast<double>(chunk.steps) / record.train_seconds : 0.0;
    result.episode_returns.insert(result.episode_returns.end(), chunk.episode_returns.begin(),
                                  chunk.episode_returns.end());
    result.episode_ends.insert(result.episode_ends.end(), chunk.episode_ends.begin(),
                               chunk.episode_ends.end());
    result.train_seconds += record.train_seconds;

    // Testing uses its own generator, so it never shifts the training stream.
    Rng test_rng = make_rng(options.test_seed, static_cast<std::uint64_t>(epoch));
    record.test = evaluate_policy(learner, test_env, options.test_episodes, test_rng);
    if (record.test.mean_return > result.best_mean) {
      result.best_mean = record.test.mean_return;
      result.best_std = record.test.std_return;
      result.best_epoch = epoch;
    }
    if (csv.is_open()) {
      csv << training_csv_row(record) << '\n';
      if (!csv)
        throw std::runtime_error(
            fmt::format("trainer: writing the CSV log '{}' failed", options.csv_path));
    }
    result.epochs.push_back(record);
    if (on_epoch) on_epoch(result.epochs.back());
    if (record.test.mean_return >= options.stop_at_score) break;
  }
  result.steps_per_second = result.train_seconds > 0.0
                                ? static_cast<double>(learner.steps_done()) / result.train_seconds
                                : 0.0;
  return result;
}

}  // namespace rl::deep
