// Proportional prioritized experience replay (Schaul, Quan, Antonoglou & Silver 2016, §3.3–3.4,
// Algorithm 1): transition i is drawn with probability
//
//   P(i) = p_i^α / Σ_k p_k^α,      p_i = |δ_i| + ε                          (eq. 1)
//
// where δ_i is its last TD error, and the bias this introduces is corrected by the
// importance-sampling weights
//
//   w_i = (N · P(i))^−β / max_j w_j                                          (§3.4)
//
// (N = transitions held; the max is over the sampled batch, so the largest weight is 1 and the
// weights only ever scale the update down). β is annealed linearly from beta_start to 1 over
// beta_steps steps: full correction matters most at the end of learning. A new transition gets
// the largest priority seen so far, so it is replayed at least once soon.
//
// Sampling is stratified as in the paper (Appendix B.2.1): [0, Σ p^α) is split into B equal
// segments and one value is drawn uniformly in each, then mapped to a transition by the sum tree.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "deep/replay_buffer.hpp"
#include "deep/sum_tree.hpp"

namespace rl::deep {

struct PrioritizedReplayOptions {
  double alpha = 0.6;             // priority exponent α ≥ 0 (0: uniform sampling)
  double beta_start = 0.4;        // β at step 0, in [0, 1]
  long long beta_steps = 100000;  // steps over which β reaches 1, ≥ 1
  double epsilon = 1e-6;          // ε > 0 added to |δ| so that no transition has probability 0
};

// β after `step` steps: beta_start + (1 − beta_start)·min(1, step / beta_steps).
double annealed_beta(const PrioritizedReplayOptions& options, long long step);

class PrioritizedReplay {
 public:
  // Throws rl::InvalidOption naming the option out of range.
  PrioritizedReplay(int capacity, int obs_size, PrioritizedReplayOptions options = {});

  // Stores t (see ReplayBuffer::add) with priority max_priority(). Returns the slot.
  int add(const Transition& t, double discount);
  // Draws batch.size() transitions by priority (stratified) and fills their importance weights
  // for the given β. Throws std::logic_error if the buffer is empty.
  void sample(ReplayBatch& batch, Rng& rng, double beta) const;
  // Sets p_i = |δ_i| + ε for the slots sampled (batch.indices) from their new TD errors.
  void update_priorities(std::span<const int> slots, const Eigen::Ref<const Eigen::VectorXd>& td);

  double probability(int slot) const { return tree_.priority(slot) / tree_.total(); }      // P(i)
  double priority(int slot) const { return priorities_[static_cast<std::size_t>(slot)]; }  // p_i
  double max_priority() const { return max_priority_; }
  int size() const { return buffer_.size(); }
  int capacity() const { return buffer_.capacity(); }
  const ReplayBuffer& buffer() const { return buffer_; }
  const SumTree& tree() const { return tree_; }  // holds p_i^α
  const PrioritizedReplayOptions& options() const { return options_; }

 private:
  PrioritizedReplayOptions options_;
  ReplayBuffer buffer_;
  SumTree tree_;
  std::vector<double> priorities_;  // p_i of each slot (the tree holds p_i^α)
  double max_priority_ = 1.0;       // the largest p_i so far (the paper's initial value, p_1 = 1)
};

}  // namespace rl::deep
