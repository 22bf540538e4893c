// A synchronous sweep split by state ranges over a few threads.
//
// A synchronous sweep reads only v_k and writes each v_{k+1}(s) once, so splitting it by state
// ranges gives bit-for-bit the same values as one thread, and max |Δ| is the max of the ranges'
// maxima. The ranges depend only on the model and the number of threads, not on which thread
// runs which range.
#pragma once

#include <functional>
#include <vector>

#include "mdp/worker_team.hpp"

namespace rl::tabular {

class ParallelSweep {
 public:
  // Splits the rows [0, S) of a model with row offsets `row_begin` (S+1 entries, as in
  // SweepModel and PolicyChain) into ranges of about equal work for `threads` threads.
  ParallelSweep(const std::vector<int>& row_begin, int threads);

  int threads() const { return team_.size(); }
  // The ranges a sweep is split into: 1 when the model is too small to be worth splitting.
  int ranges() const { return static_cast<int>(delta_.size()); }

  // sweep_range(begin, end) on every range, in parallel; each call returns the max |Δ| of its
  // states. Returns the max over all ranges. With one thread: sweep_range(0, S), inline.
  double run(const std::function<double(int begin, int end)>& sweep_range);

 private:
  // One slot per range for its max |Δ|, each on its own cache line (no false sharing).
  struct alignas(64) RangeDelta {
    double value = 0.0;
  };

  WorkerTeam team_;
  std::vector<int> bounds_;  // range i is [bounds_[i], bounds_[i+1])
  std::vector<RangeDelta> delta_;
};

}  // namespace rl::tabular
