// ParallelSweep: state ranges of about equal work, one max |Δ| slot per range.
#include "tabular/parallel_sweep.hpp"

#include <algorithm>

#include "tabular/sweep_model.hpp"

namespace rl::tabular {

namespace {

// Ranges per thread. More ranges than threads let a thread whose core is busy elsewhere take
// fewer of them (the others take the rest), at the cost of a few more hand-outs per sweep.
constexpr int kRangesPerThread = 4;

// A sweep of fewer rows than this per thread runs on the calling thread alone: handing a range
// to a worker and waiting for it costs some microseconds, as much as sweeping ~10,000 rows, and
// on a machine whose other core is busy a 2-thread sweep of a 100 × 100 grid (40,000 rows)
// would be slower than 1 thread (bench-dp's Busy benchmarks). The values are the same either way.
constexpr int kMinRowsPerThread = 32'768;

}  // namespace

ParallelSweep::ParallelSweep(const std::vector<int>& row_begin, int threads) : team_(threads) {
  const long long rows = row_begin.empty() ? 0 : row_begin.back();
  const bool worth_splitting =
      threads > 1 && rows >= static_cast<long long>(threads) * kMinRowsPerThread;
  const int ranges = worth_splitting ? threads * kRangesPerThread : 1;
  bounds_ = split_rows(row_begin, ranges);
  delta_.assign(static_cast<std::size_t>(ranges), RangeDelta{});
}

double ParallelSweep::run(const std::function<double(int begin, int end)>& sweep_range) {
  const int ranges = static_cast<int>(delta_.size());
  if (ranges == 1) return sweep_range(bounds_[0], bounds_[1]);
  team_.run(ranges, [&](int range) {
    const auto i = static_cast<std::size_t>(range);
    delta_[i].value = sweep_range(bounds_[i], bounds_[i + 1]);
  });
  double delta = 0.0;
  for (const RangeDelta& range : delta_) delta = std::max(delta, range.value);
  return delta;
}

}  // namespace rl::tabular
