#include "deep/replay_buffer.hpp"

#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

int checked_positive(const char* what, int value) {
  if (value < 1) {
    throw InvalidOption(std::string("ReplayBuffer: ") + what + " must be >= 1, got " +
                        std::to_string(value));
  }
  return value;
}

Eigen::Map<const Eigen::VectorXd> column(std::span<const double> v) {
  return {v.data(), static_cast<Eigen::Index>(v.size())};
}

}  // namespace

ReplayBatch::ReplayBatch(int obs_size, int batch_size)
    : obs(obs_size, batch_size),
      actions(static_cast<std::size_t>(batch_size), 0),
      rewards(batch_size),
      next_obs(obs_size, batch_size),
      terminated(batch_size),
      truncated(batch_size),
      discounts(batch_size),
      weights(Eigen::VectorXd::Ones(batch_size)),
      indices(static_cast<std::size_t>(batch_size), 0) {
  if (obs_size < 1 || batch_size < 1) {
    throw InvalidOption("ReplayBatch: obs_size and batch_size must be >= 1, got " +
                        std::to_string(obs_size) + " and " + std::to_string(batch_size));
  }
  obs.setZero();
  next_obs.setZero();
  rewards.setZero();
  terminated.setZero();
  truncated.setZero();
  discounts.setZero();
}

ReplayBuffer::ReplayBuffer(int capacity, int obs_size)
    : capacity_(checked_positive("capacity", capacity)),
      obs_size_(checked_positive("obs_size", obs_size)),
      records_(Eigen::MatrixXd::Zero(2 * obs_size + 5, capacity)) {}

int ReplayBuffer::add(const Transition& t, double discount) {
  if (static_cast<int>(t.obs.size()) != obs_size_ ||
      static_cast<int>(t.next_obs.size()) != obs_size_) {
    throw std::invalid_argument("ReplayBuffer::add: observations must have " +
                                std::to_string(obs_size_) + " entries, got " +
                                std::to_string(t.obs.size()) + " and " +
                                std::to_string(t.next_obs.size()));
  }
  const int slot = next_;
  auto record = records_.col(slot);
  record.head(obs_size_) = column(t.obs);
  record.segment(obs_size_, obs_size_) = column(t.next_obs);
  record(reward_row()) = t.reward;
  record(discount_row()) = discount;
  record(terminated_row()) = t.terminated ? 1.0 : 0.0;
  record(truncated_row()) = t.truncated ? 1.0 : 0.0;
  record(action_row()) = t.action;
  next_ = next_ + 1 == capacity_ ? 0 : next_ + 1;  // the ring: overwrite the oldest when full
  if (size_ < capacity_) ++size_;
  ++added_;
  return slot;
}

void ReplayBuffer::clear() {
  size_ = 0;
  next_ = 0;
  added_ = 0;
}

void ReplayBuffer::sample(ReplayBatch& batch, Rng& rng) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sample: the buffer is empty");
  for (int& i : batch.indices) i = uniform_int(rng, size_);
  batch.weights.setOnes();
  gather(batch);
}

void ReplayBuffer::gather(ReplayBatch& batch) const {
  for (int j = 0; j < batch.size(); ++j) {
    const auto record = records_.col(batch.indices[static_cast<std::size_t>(j)]);
    batch.obs.col(j) = record.head(obs_size_);
    batch.next_obs.col(j) = record.segment(obs_size_, obs_size_);
    batch.rewards(j) = record(reward_row());
    batch.discounts(j) = record(discount_row());
    batch.terminated(j) = record(terminated_row());
    batch.truncated(j) = record(truncated_row());
    batch.actions[static_cast<std::size_t>(j)] = static_cast<int>(record(action_row()));
  }
}

Transition ReplayBuffer::at(int slot) const {
  if (slot < 0 || slot >= size_) {
    throw std::out_of_range("ReplayBuffer::at: slot " + std::to_string(slot) + " is outside [0, " +
                            std::to_string(size_) + ")");
  }
  const auto n = static_cast<std::size_t>(obs_size_);
  const double* record = records_.col(slot).data();
  return {.obs = {record, n},
          .action = static_cast<int>(record[action_row()]),
          .reward = record[reward_row()],
          .next_obs = {record + n, n},
          .terminated = record[terminated_row()] != 0.0,
          .truncated = record[truncated_row()] != 0.0};
}

}  // namespace rl::deep
