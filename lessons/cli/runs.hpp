// The multi-run harness of the lessons: many independent runs of one experiment, spread over
// threads, averaged index by index (an episode, a step, a parameter value).
//
//   std::vector<Curve> runs = for_each_run<Curve>(100, threads, [&](int r) {
//     Rng rng = make_rng(stream, r);           // run r's own stream: the same on any thread
//     return one_run(rng);
//   });
//   RunMean m = mean_over_runs(per_episode);   // mean and standard error at each index
//
// Run r always draws from its own stream and the results are kept in run order, so the
// averages are the same bit for bit on 1, 2 or 16 threads. The runs are handed out one at a
// time to threads that sleep when idle (rl::WorkerTeam), so a busy core slows nothing down.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

#include "mdp/worker_team.hpp"

namespace rl::cli {

// run(r) for r = 0 .. runs−1 on up to `threads` threads; the results in run order.
template <class Result, class Run>
std::vector<Result> for_each_run(int runs, int threads, Run&& run) {
  std::vector<Result> results(static_cast<std::size_t>(std::max(runs, 0)));
  if (runs <= 0) return results;
  WorkerTeam team(std::clamp(threads, 1, runs));
  team.run(runs, [&](int r) { results[static_cast<std::size_t>(r)] = run(r); });
  return results;
}

// The vectors that fill(r, result) writes for r = 0 .. runs−1 (each `size` entries, zeroed).
std::vector<std::vector<double>> fill_each_run(
    int runs, int size, int threads, const std::function<void(int, std::vector<double>&)>& fill);

// Mean and standard error s/√n at each index, over runs of equal length (summed in run order).
struct RunMean {
  std::vector<double> mean;
  std::vector<double> std_error;  // 0 with a single run
};
RunMean mean_over_runs(const std::vector<std::vector<double>>& per_run);

// The mean alone: Σ_r x_r[i] / runs.
std::vector<double> mean_of(const std::vector<std::vector<double>>& per_run);

// The mean of the vectors fill(r, result) writes: fill_each_run, then mean_of.
std::vector<double> mean_of_runs(int runs, int size, int threads,
                                 const std::function<void(int, std::vector<double>&)>& fill);

// The mean of y over a centred window of `width` points (shorter at the ends).
std::vector<double> smooth(const std::vector<double>& y, int width);

// The mean of y[from .. to).
double mean_of_range(const std::vector<double>& y, std::size_t from, std::size_t to);

}  // namespace rl::cli
