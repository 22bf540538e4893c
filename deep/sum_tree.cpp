#include "deep/sum_tree.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace rl::deep {

SumTree::SumTree(int capacity) : capacity_(capacity), leaves_(1) {
  if (capacity < 1) {
    throw InvalidOption("SumTree: capacity must be >= 1, got " + std::to_string(capacity));
  }
  while (leaves_ < capacity) leaves_ *= 2;
  nodes_.assign(static_cast<std::size_t>(2 * leaves_), 0.0);
}

void SumTree::update(int index, double priority) {
  if (index < 0 || index >= capacity_) {
    throw std::out_of_range("SumTree::update: index " + std::to_string(index) + " is outside [0, " +
                            std::to_string(capacity_) + ")");
  }
  if (!(priority >= 0.0) || !std::isfinite(priority)) {
    throw std::invalid_argument("SumTree::update: priority must be finite and >= 0, got " +
                                std::to_string(priority));
  }
  int node = leaves_ + index;
  nodes_[static_cast<std::size_t>(node)] = priority;
  // Recompute each ancestor from its two children (rather than adding a difference), so the sums
  // never drift however many updates are made.
  for (node /= 2; node >= 1; node /= 2) {
    nodes_[static_cast<std::size_t>(node)] =
        nodes_[static_cast<std::size_t>(2 * node)] + nodes_[static_cast<std::size_t>(2 * node + 1)];
  }
}

int SumTree::find(double prefix_sum) const {
  double u = prefix_sum < 0.0 ? 0.0 : prefix_sum;
  int node = 1;
  while (node < leaves_) {
    const double left = nodes_[static_cast<std::size_t>(2 * node)];
    const double right = nodes_[static_cast<std::size_t>(2 * node + 1)];
    // Go left when u falls in the left subtree's range, or when the right subtree is empty (u at
    // or past the total by rounding); then u ≥ left, and the descent ends at the last non-empty
    // leaf of the left subtree.
    if (u < left || right <= 0.0) {
      node = 2 * node;
    } else {
      u -= left;
      node = 2 * node + 1;
    }
  }
  return node - leaves_;
}

}  // namespace rl::deep
