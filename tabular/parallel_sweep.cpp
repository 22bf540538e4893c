// ParallelSweep: state ranges of about equal work, one max |Δ| slot per range.
#include "tabular/parallel_sweep.hpp"

#include <algorithm>

#include "tabular/sweep_model.hpp"

namespace rl::tabular {

namespace {

// Ranges per thread. More ranges than threads let a thread whose core is busy elsewhere take
// fewer of them (the others take the rest), at the cost of a few more hand-outs per sweep.
constexpr int kRangesPerThread = 4;

}  // namespace

ParallelSweep::ParallelSweep(const std::vector<int>& row_begin, int threads) : team_(threads) {
  const int ranges = threads == 1 ? 1 : threads * kRangesPerThread;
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
