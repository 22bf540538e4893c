#include "bandits/experiment.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {

namespace {

Estimate estimate(double sum, double sum_sq, int n) {
  Estimate e;
  e.mean = sum / n;
  if (n > 1) {
    const double variance = std::max(0.0, (sum_sq - sum * e.mean) / (n - 1));
    e.std_error = std::sqrt(variance / n);
  }
  return e;
}

void validate(const ExperimentOptions& o) {
  if (o.runs < 1 || o.runs > 100'000'000) {
    throw InvalidOption(
        fmt::format("ExperimentOptions.runs = {}: allowed: a whole number in [1, 1e8]", o.runs));
  }
  if (o.steps < 1 || o.steps > 1'000'000'000) {
    throw InvalidOption(
        fmt::format("ExperimentOptions.steps = {}: allowed: a whole number in [1, 1e9]", o.steps));
  }
  if (o.threads < 1 || o.threads > 256) {
    throw InvalidOption(fmt::format(
        "ExperimentOptions.threads = {}: allowed: a whole number in [1, 256]", o.threads));
  }
  for (std::size_t i = 0; i < o.record_steps.size(); ++i) {
    const int s = o.record_steps[i];
    const int previous = i == 0 ? 0 : o.record_steps[i - 1];
    if (s <= previous || s > o.steps) {
      throw InvalidOption(
          fmt::format("ExperimentOptions.record_steps[{}] = {}: allowed: strictly increasing steps "
                      "in [1, steps = {}]",
                      i, s, o.steps));
    }
  }
}

}  // namespace

std::vector<int> log_spaced_steps(int steps, int points) {
  std::vector<int> out;
  if (steps < 1) return out;
  out.push_back(1);
  const int n = std::max(points, 2);
  for (int i = 1; i < n; ++i) {
    const double x = std::exp(std::log(static_cast<double>(steps)) * i / (n - 1));
    const int s = std::clamp(static_cast<int>(std::lround(x)), 1, steps);
    if (s > out.back()) out.push_back(s);
  }
  if (out.back() != steps) out.push_back(steps);
  return out;
}

ExperimentResult run_experiment(const TestbedOptions& testbed, const std::vector<Agent>& agents,
                                const ExperimentOptions& options) {
  validate(options);
  validate(testbed);
  if (agents.empty()) throw InvalidOption("agents is empty; allowed: at least one agent");
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (arms(agents[i]) != testbed.arms) {
      throw InvalidOption(fmt::format("agent {} ('{}') has {} arms but the testbed has {}", i,
                                      name(agents[i]), arms(agents[i]), testbed.arms));
    }
    if (needs_unit_rewards(agents[i]) && testbed.kind != ArmKind::Bernoulli) {
      throw InvalidOption(fmt::format(
          "agent '{}' needs rewards in [0, 1]; allowed testbed: Bernoulli arms", name(agents[i])));
    }
  }

  std::vector<int> record = options.record_steps;
  const long long recorded = record.empty() ? options.steps : static_cast<long long>(record.size());
  if (recorded * static_cast<long long>(agents.size()) > 20'000'000) {
    throw InvalidOption(fmt::format(
        "recording {} steps for {} agents needs about {} MB per thread; allowed: at most 2e7 "
        "step-agent pairs (pass record_steps, e.g. log_spaced_steps(steps, 100))",
        recorded, agents.size(), recorded * static_cast<long long>(agents.size()) * 56 / 1000000));
  }
  if (record.empty()) {
    record.resize(static_cast<std::size_t>(options.steps));
    for (int t = 1; t <= options.steps; ++t) record[static_cast<std::size_t>(t - 1)] = t;
  }

  // Fixed blocks of runs (their size depends only on the run count, never on the threads); each
  // block's sums are added to the total in block order.
  const int runs = options.runs;
  const int block_runs = std::max(1, runs / 64);
  const int blocks = (runs + block_runs - 1) / block_runs;
  const int threads = std::min(options.threads, blocks);

  std::vector<RunSums> total(agents.size());
  for (RunSums& s : total) s.at.resize(record.size());

  std::atomic<int> next_block{0};
  std::mutex mutex;
  std::condition_variable merged_cv;
  int merged = 0;  // blocks already added to `total`
  bool failed = false;
  std::exception_ptr error;

  auto worker = [&]() {
    try {
      std::vector<Agent> mine = agents;  // this thread's copies
      std::vector<RunSums> sums = total;
      while (true) {
        const int block = next_block.fetch_add(1);
        if (block >= blocks) break;
        for (RunSums& s : sums) s.clear();
        const int first = block * block_runs;
        const int last = std::min(runs, first + block_runs);
        for (int run = first; run < last; ++run) {
          const std::uint64_t run_seed = derive_seed(options.seed, static_cast<std::uint64_t>(run));
          Rng testbed_rng(derive_seed(run_seed, 0));
          const Testbed instance = make_testbed(testbed, testbed_rng);
          const Rng reward_start(derive_seed(run_seed, 1));
          for (std::size_t i = 0; i < mine.size(); ++i) {
            Testbed bed = instance;
            Rng reward_rng = reward_start;
            Rng agent_rng(derive_seed(run_seed, 2 + i));
            mine[i].play(bed, agent_rng, reward_rng, options.steps, record, sums[i]);
          }
        }
        std::unique_lock<std::mutex> lock(mutex);
        merged_cv.wait(lock, [&] { return merged == block || failed; });
        if (failed) return;
        for (std::size_t i = 0; i < total.size(); ++i) total[i].add(sums[i]);
        ++merged;
        if (options.progress) options.progress(last);
        merged_cv.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failed) error = std::current_exception();
      failed = true;
      merged_cv.notify_all();
    }
  };

  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // fewer threads take the blocks: the same result, only slower
    }
  }
  worker();  // the calling thread works too
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  ExperimentResult result;
  result.steps = record;
  result.runs = runs;
  result.pulls =
      static_cast<long long>(runs) * options.steps * static_cast<long long>(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    AgentResult r;
    r.name = name(agents[i]);
    for (const StepSums& m : total[i].at) {
      auto push = [&](Curve& c, double sum, double sum_sq) {
        const Estimate e = estimate(sum, sum_sq, runs);
        c.mean.push_back(e.mean);
        c.std_error.push_back(e.std_error);
      };
      push(r.reward, m.reward, m.reward_sq);
      push(r.optimal, m.optimal, m.optimal);  // a 0/1 value is its own square
      push(r.regret, m.regret, m.regret_sq);
      push(r.pseudo_regret, m.pseudo, m.pseudo_sq);
    }
    r.average_reward = estimate(total[i].average, total[i].average_sq, runs);
    result.agents.push_back(std::move(r));
  }
  return result;
}

}  // namespace rl::bandits
