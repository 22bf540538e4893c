// Experience replay for continuous actions (DDPG, TD3, SAC): the discrete-action ReplayBuffer of
// deep/replay_buffer.hpp with an action vector a ∈ ℝ^D instead of an action index.
//
// Storage is one contiguous Eigen matrix with a column per transition (column per sample, as the
// networks, deep/mlp.hpp):
//   rows [0, n)        s            rows [n, 2n)   s′          (n = obs_size)
//   rows [2n, 2n + D)  a            (D = action_size)
//   row 2n + D         reward       row 2n + D + 1 terminated  row 2n + D + 2 truncated (1 or 0)
// so drawing a transition reads 2n + D + 3 adjacent numbers (7 for Pendulum-v1's 3 + 3 + 1 + 3).
// A full buffer overwrites its oldest transition (a ring). sample() writes into a
// ContinuousReplayBatch allocated once, so training allocates nothing.
//
// The off-policy targets use only `terminated`:
//   y_j = r_j + γ (1 − terminated_j) · (the bootstrap value of s′_j)
// and a time limit (`truncated`) still bootstraps from s′ (Pardo et al. 2018).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace rl::deep {

using rl::Rng;

// One environment step, as views (nothing is copied until ContinuousReplayBuffer::add).
struct ContinuousTransition {
  std::span<const double> obs;       // s
  std::span<const double> action;    // a, D numbers (in the environment's units)
  double reward = 0.0;               // r
  std::span<const double> next_obs;  // s′
  bool terminated = false;           // s′ is terminal: no bootstrap
  bool truncated = false;  // the time limit ended the episode at s′: bootstrap from s′
};

// A mini-batch, one column (or entry) per sample. Allocated once with the batch size.
struct ContinuousReplayBatch {
  ContinuousReplayBatch(int obs_size, int action_size, int batch_size);
  int size() const { return static_cast<int>(indices.size()); }

  Eigen::MatrixXd obs;         // obs_size×B
  Eigen::MatrixXd actions;     // action_size×B
  Eigen::VectorXd rewards;     // B
  Eigen::MatrixXd next_obs;    // obs_size×B
  Eigen::VectorXd terminated;  // B, 1.0 or 0.0 (so a target is one vector expression)
  Eigen::VectorXd truncated;   // B, 1.0 or 0.0 (for inspection: the targets ignore it)
  std::vector<int> indices;    // B, the buffer slots drawn
};

class ContinuousReplayBuffer {
 public:
  // capacity, obs_size, action_size ≥ 1 (rl::InvalidOption otherwise). Allocates all storage now.
  ContinuousReplayBuffer(int capacity, int obs_size, int action_size);

  int capacity() const { return capacity_; }
  int obs_size() const { return obs_size_; }
  int action_size() const { return action_size_; }
  int size() const { return size_; }          // transitions held, ≤ capacity
  long long added() const { return added_; }  // transitions ever added
  int next_slot() const { return next_; }     // the slot the next add() writes
  bool empty() const { return size_ == 0; }

  // Stores t in slot next_slot(), overwriting the oldest transition when full. Returns the slot.
  // Throws std::invalid_argument if an observation or the action has the wrong size.
  int add(const ContinuousTransition& t);
  void clear();

  // Draws batch.size() slots uniformly with replacement and gathers them. Throws
  // std::logic_error if the buffer is empty, std::invalid_argument if the batch has other sizes.
  void sample(ContinuousReplayBatch& batch, Rng& rng) const;
  // Copies the transitions in batch.indices into the batch.
  void gather(ContinuousReplayBatch& batch) const;

  // Slot i (0 ≤ i < size()), for tests and lessons. The spans view the buffer's storage.
  ContinuousTransition at(int slot) const;

 private:
  int action_row() const { return 2 * obs_size_; }
  int reward_row() const { return 2 * obs_size_ + action_size_; }
  int terminated_row() const { return reward_row() + 1; }
  int truncated_row() const { return reward_row() + 2; }

  int capacity_;
  int obs_size_;
  int action_size_;
  int size_ = 0;
  int next_ = 0;
  long long added_ = 0;
  Eigen::MatrixXd records_;  // (2·obs_size + action_size + 3)×capacity, layout above
};

}  // namespace rl::deep
