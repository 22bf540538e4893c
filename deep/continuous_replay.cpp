#include "deep/continuous_replay.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

int checked_positive(const char* who, const char* what, int value) {
  if (value < 1) throw InvalidOption(fmt::format("{}: {} must be >= 1, got {}", who, what, value));
  return value;
}

Eigen::Map<const Eigen::VectorXd> column(std::span<const double> v) {
  return {v.data(), static_cast<Eigen::Index>(v.size())};
}

}  // namespace

ContinuousReplayBatch::ContinuousReplayBatch(int obs_size, int action_size, int batch_size)
    : obs(Eigen::MatrixXd::Zero(
          checked_positive("ContinuousReplayBatch", "obs_size", obs_size),
          checked_positive("ContinuousReplayBatch", "batch_size", batch_size))),
      actions(Eigen::MatrixXd::Zero(
          checked_positive("ContinuousReplayBatch", "action_size", action_size), batch_size)),
      rewards(Eigen::VectorXd::Zero(batch_size)),
      next_obs(Eigen::MatrixXd::Zero(obs_size, batch_size)),
      terminated(Eigen::VectorXd::Zero(batch_size)),
      truncated(Eigen::VectorXd::Zero(batch_size)),
      indices(static_cast<std::size_t>(batch_size), 0) {}

ContinuousReplayBuffer::ContinuousReplayBuffer(int capacity, int obs_size, int action_size)
    : capacity_(checked_positive("ContinuousReplayBuffer", "capacity", capacity)),
      obs_size_(checked_positive("ContinuousReplayBuffer", "obs_size", obs_size)),
      action_size_(checked_positive("ContinuousReplayBuffer", "action_size", action_size)),
      records_(Eigen::MatrixXd::Zero(2 * obs_size + action_size + 3, capacity)) {}

int ContinuousReplayBuffer::add(const ContinuousTransition& t) {
  if (static_cast<int>(t.obs.size()) != obs_size_ ||
      static_cast<int>(t.next_obs.size()) != obs_size_ ||
      static_cast<int>(t.action.size()) != action_size_) {
    throw std::invalid_argument(fmt::format(
        "ContinuousReplayBuffer::add: s, s′ and a must have {}, {} and {} entries, got {}, {}, {}",
        obs_size_, obs_size_, action_size_, t.obs.size(), t.next_obs.size(), t.action.size()));
  }
  const int slot = next_;
  auto record = records_.col(slot);
  record.head(obs_size_) = column(t.obs);
  record.segment(obs_size_, obs_size_) = column(t.next_obs);
  record.segment(action_row(), action_size_) = column(t.action);
  record(reward_row()) = t.reward;
  record(terminated_row()) = t.terminated ? 1.0 : 0.0;
  record(truncated_row()) = t.truncated ? 1.0 : 0.0;
  next_ = next_ + 1 == capacity_ ? 0 : next_ + 1;  // the ring: overwrite the oldest when full
  if (size_ < capacity_) ++size_;
  ++added_;
  return slot;
}

void ContinuousReplayBuffer::clear() {
  size_ = 0;
  next_ = 0;
  added_ = 0;
}

void ContinuousReplayBuffer::sample(ContinuousReplayBatch& batch, Rng& rng) const {
  if (size_ == 0) throw std::logic_error("ContinuousReplayBuffer::sample: the buffer is empty");
  for (int& i : batch.indices) i = uniform_int(rng, size_);
  gather(batch);
}

void ContinuousReplayBuffer::gather(ContinuousReplayBatch& batch) const {
  if (batch.obs.rows() != obs_size_ || batch.actions.rows() != action_size_) {
    throw std::invalid_argument(fmt::format(
        "ContinuousReplayBuffer: the batch holds {} observations and {} actions; the buffer {} "
        "and {}",
        batch.obs.rows(), batch.actions.rows(), obs_size_, action_size_));
  }
  for (int j = 0; j < batch.size(); ++j) {
    const auto record = records_.col(batch.indices[static_cast<std::size_t>(j)]);
    batch.obs.col(j) = record.head(obs_size_);
    batch.next_obs.col(j) = record.segment(obs_size_, obs_size_);
    batch.actions.col(j) = record.segment(action_row(), action_size_);
    batch.rewards(j) = record(reward_row());
    batch.terminated(j) = record(terminated_row());
    batch.truncated(j) = record(truncated_row());
  }
}

ContinuousTransition ContinuousReplayBuffer::at(int slot) const {
  if (slot < 0 || slot >= size_) {
    throw std::out_of_range(
        fmt::format("ContinuousReplayBuffer::at: slot {} is outside [0, {})", slot, size_));
  }
  const auto n = static_cast<std::size_t>(obs_size_);
  const double* record = records_.col(slot).data();
  return {.obs = {record, n},
          .action = {record + action_row(), static_cast<std::size_t>(action_size_)},
          .reward = record[reward_row()],
          .next_obs = {record + n, n},
          .terminated = record[terminated_row()] != 0.0,
          .truncated = record[truncated_row()] != 0.0};
}

}  // namespace rl::deep
