// A sum tree: priorities p_0 … p_{N−1} at the leaves of a binary tree whose inner nodes hold the
// sum of their children, so that
//
//   update(i, p)   sets p_i                                    O(log N)
//   total()        Σ_i p_i (the root)                          O(1)
//   find(u)        the i with p_0 + … + p_{i−1} ≤ u < p_0 + … + p_i, for 0 ≤ u < total()
//                                                              O(log N)
//
// Drawing u uniformly from [0, total()) and taking find(u) samples i with probability p_i / Σ p,
// which is how prioritized replay draws transitions (Schaul et al. 2016, §3.3 and Appendix B.2.1).
//
// Layout: the classic implicit heap in one array. Node 1 is the root, node k has children 2k and
// 2k+1, and leaf i is node L + i, where L (the number of leaves) is N rounded up to a power of two.
// The padding leaves hold 0 and are never found.
#pragma once

#include <vector>

namespace rl::deep {

class SumTree {
 public:
  explicit SumTree(int capacity);  // capacity N ≥ 1; every priority starts at 0

  int capacity() const { return capacity_; }
  // Sets p_i (finite, ≥ 0) and the sums above it. Throws std::out_of_range for a bad index and
  // std::invalid_argument for a negative or non-finite priority.
  void update(int index, double priority);
  double priority(int index) const { return nodes_[static_cast<std::size_t>(leaves_ + index)]; }
  double total() const { return nodes_[1]; }
  // The leaf whose cumulative range [p_0 + … + p_{i−1}, p_0 + … + p_i) contains `prefix_sum`.
  // Values outside [0, total()) are clamped, and a leaf with priority 0 is never returned (so
  // rounding in the sums cannot pick an empty slot). Requires total() > 0.
  int find(double prefix_sum) const;

 private:
  int capacity_;
  int leaves_;                 // capacity rounded up to a power of two
  std::vector<double> nodes_;  // 2·leaves_ entries; nodes_[0] unused
};

}  // namespace rl::deep
