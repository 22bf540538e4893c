// Experience replay (Lin 1992; Mnih et al. 2015): the agent stores each transition
// (s, a, r, s′, terminated, truncated) and learns from mini-batches drawn at random from the
// most recent `capacity` of them, which breaks the correlation between consecutive steps and
// reuses every step many times.
//
// Storage is one contiguous Eigen matrix with a column per transition, in the network's layout
// (column per sample, deep/mlp.hpp):
//   rows [0, n)    s            rows [n, 2n)  s′           (n = obs_size)
//   row 2n         reward       row 2n+1      discount
//   row 2n+2       terminated   row 2n+3      truncated    (1.0 or 0.0)
//   row 2n+4       action       (an int, exact as a double)
// so drawing a transition reads 2·n + 5 adjacent numbers (two cache lines for CartPole) rather
// than seven scattered arrays. A full buffer overwrites its oldest transition (a ring). sample()
// writes into a ReplayBatch allocated once, so training allocates nothing.
//
// Each transition also stores its bootstrap discount: γ for a one-step transition, γ^k for an
// n-step one (deep/n_step.hpp). The DQN target of sample j is then
//   y_j = r_j + discount_j · (1 − terminated_j) · max_a Q_target(s′_j, a).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace rl::deep {

using rl::Rng;

// One environment step, as views (nothing is copied until ReplayBuffer::add).
struct Transition {
  std::span<const double> obs;       // s
  int action = 0;                    // a
  double reward = 0.0;               // r (for an n-step transition: R^(n))
  std::span<const double> next_obs;  // s′ (for an n-step transition: s_{t+k})
  bool terminated = false;           // s′ is terminal: no bootstrap
  bool truncated = false;  // the time limit ended the episode at s′: bootstrap from s′
};

// A mini-batch, one column (or entry) per sample. Allocated once with the batch size.
struct ReplayBatch {
  ReplayBatch(int obs_size, int batch_size);
  int size() const { return static_cast<int>(indices.size()); }

  Eigen::MatrixXd obs;         // obs_size×B
  std::vector<int> actions;    // B
  Eigen::VectorXd rewards;     // B
  Eigen::MatrixXd next_obs;    // obs_size×B
  Eigen::VectorXd terminated;  // B, 1.0 or 0.0 (so the target is one vector expression)
  Eigen::VectorXd truncated;   // B, 1.0 or 0.0 (for inspection: the target ignores it)
  Eigen::VectorXd discounts;   // B, γ^k
  Eigen::VectorXd weights;     // B, importance-sampling weights (1 for uniform sampling)
  std::vector<int> indices;    // B, the buffer slots drawn (prioritized replay updates them)
};

class ReplayBuffer {
 public:
  // capacity ≥ 1, obs_size ≥ 1 (rl::InvalidOption otherwise). Allocates all storage now.
  ReplayBuffer(int capacity, int obs_size);

  int capacity() const { return capacity_; }
  int obs_size() const { return obs_size_; }
  int size() const { return size_; }          // transitions held, ≤ capacity
  long long added() const { return added_; }  // transitions ever added
  int next_slot() const { return next_; }     // the slot the next add() writes
  bool empty() const { return size_ == 0; }

  // Stores t with its bootstrap discount (γ, or γ^k for an n-step transition) in slot
  // next_slot(), overwriting the oldest transition when full. Returns the slot. Throws
  // std::invalid_argument if an observation has the wrong size.
  int add(const Transition& t, double discount);
  void clear();

  // Draws batch.size() slots uniformly with replacement (as DQN does) and gathers them; the
  // weights are all 1. Throws std::logic_error if the buffer is empty.
  void sample(ReplayBatch& batch, Rng& rng) const;
  // Copies the transitions in batch.indices into the batch (weights untouched).
  void gather(ReplayBatch& batch) const;

  // Slot i (0 ≤ i < size()), for tests and lessons. The spans view the buffer's storage.
  Transition at(int slot) const;
  double discount(int slot) const { return records_(discount_row(), slot); }

 private:
  int capacity_;
  int obs_size_;
  int size_ = 0;
  int next_ = 0;
  long long added_ = 0;
  // Rows of records_ after the two observations.
  int reward_row() const { return 2 * obs_size_; }
  int discount_row() const { return 2 * obs_size_ + 1; }
  int terminated_row() const { return 2 * obs_size_ + 2; }
  int truncated_row() const { return 2 * obs_size_ + 3; }
  int action_row() const { return 2 * obs_size_ + 4; }

  Eigen::MatrixXd records_;  // (2·obs_size + 5)×capacity, layout above
};

}  // namespace rl::deep
