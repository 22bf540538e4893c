#include "lessons/cli/policy_training.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <utility>

#include "lessons/text/progress.hpp"

namespace rl::cli {

PolicyRun run_policy_training(Output& out, deep::PolicyLearner& learner,
                              deep::ControlEnvironment& test_env, Rng& rng,
                              const deep::TrainerOptions& options, const std::string& task,
                              bool on_policy, const std::string& file_stem) {
  PolicyRun run{.name = learner.name(), .task = task, .on_policy = on_policy, .result = {}};
  deep::TrainerOptions o = options;
  if (!out.options().csv_dir.empty())
    o.csv_path =
        (std::filesystem::path(out.options().csv_dir) / (file_stem + "-training.csv")).string();
  text::ProgressBar bar(fmt::format("{} on {}", run.name, task),
                        static_cast<long long>(o.epochs) * o.steps_per_epoch, !out.quick(),
                        out.style().unicode);
  const auto start = std::chrono::steady_clock::now();
  run.result = deep::train_policy(learner, test_env, rng, o, [&](const deep::EpochRecord& e) {
    bar.advance(o.steps_per_epoch);
    if (out.trace())
      out.line(trace_line(fmt::format("{} epoch {}", run.name, e.epoch), e.steps, e.stats,
                          e.test.mean_return));
  });
  bar.finish();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

std::string trace_line(const std::string& label, long long steps, const deep::UpdateStats& s,
                       double test_mean) {
  std::string line = fmt::format("  {}  step {:>7}  updates {:>6}", label, steps, s.updates);
  const std::pair<const char*, double> fields[] = {
      {"policy loss", s.policy_loss},   {"value loss", s.value_loss},
      {"entropy", s.entropy},           {"approx KL", s.approx_kl},
      {"clip frac", s.clip_fraction},   {"beta", s.kl_coefficient},
      {"alpha", s.entropy_coefficient}, {"test", test_mean}};
  for (const auto& [name, value] : fields)
    if (!std::isnan(value)) line += fmt::format("  {} {:.4g}", name, value);
  return line;
}

std::vector<double> moving_average(const std::vector<double>& y, int width) {
  std::vector<double> out(y.size());
  const std::size_t w = static_cast<std::size_t>(std::max(width, 1));
  double sum = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    sum += y[i];
    if (i >= w) sum -= y[i - w];
    out[i] = sum / static_cast<double>(std::min(i + 1, w));
  }
  return out;
}

text::Series training_curve(const std::string& name, const deep::TrainerResult& result, int width) {
  text::Series s{.name = name, .y = moving_average(result.episode_returns, width), .x = {}};
  for (const long long end : result.episode_ends) s.x.push_back(static_cast<double>(end));
  return s;
}

text::Series test_curve(const std::string& name, const deep::TrainerResult& result) {
  text::Series s{.name = name, .y = {}, .x = {}};
  for (const deep::EpochRecord& e : result.epochs) {
    s.x.push_back(static_cast<double>(e.steps));
    s.y.push_back(e.test.mean_return);
  }
  return s;
}

text::Table comparison_table(const std::string& title, const std::vector<PolicyRun>& runs,
                             double threshold) {
  text::Table t;
  t.title = title;
  t.row_label_header = "method";
  t.columns = {
      "policy", fmt::format("steps to {}", threshold), "best test", "std", "last test", "steps/s",
      "seconds"};
  t.precision = {0, 0, 1, 1, 1, 0, 1};
  for (const PolicyRun& r : runs) {
    const long long first = r.result.first_step_reaching(threshold);
    const double last = r.result.epochs.empty() ? 0.0 : r.result.epochs.back().test.mean_return;
    t.add_row(
        r.name,
        {std::string(r.on_policy ? "on" : "off"),
         first >= 0 ? text::Cell(static_cast<double>(first)) : text::Cell(std::string("never")),
         r.result.best_mean, r.result.best_std, last, r.result.steps_per_second, r.seconds});
  }
  return t;
}

text::Table per_seed_table(
    const std::string& title, const std::vector<std::vector<PolicyRun>>& per_seed,
    const std::function<long long(std::size_t, const PolicyRun&)>& first_reaching,
    const std::string& reached_label) {
  text::Table t;
  t.title = title;
  t.row_label_header = "seed";
  if (per_seed.empty()) return t;
  for (const PolicyRun& r : per_seed.front()) t.columns.push_back(r.name);
  t.precision = std::vector<int>(t.columns.size(), 0);
  std::vector<int> reached(t.columns.size(), 0);
  for (std::size_t k = 0; k < per_seed.size(); ++k) {
    std::vector<text::Cell> row;
    for (std::size_t i = 0; i < per_seed[k].size() && i < t.columns.size(); ++i) {
      const long long at = first_reaching(i, per_seed[k][i]);
      row.push_back(at > 0 ? text::Cell(static_cast<double>(at))
                           : text::Cell(std::string("never")));
      if (at > 0) ++reached[i];
    }
    t.add_row(fmt::format("{}", k + 1), row);
  }
  std::vector<text::Cell> row;
  for (const int n : reached) row.push_back(fmt::format("{} of {}", n, per_seed.size()));
  t.add_row(reached_label, row);
  return t;
}

}  // namespace rl::cli
