#include "deep/prioritized_replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

const PrioritizedReplayOptions& checked(const PrioritizedReplayOptions& o) {
  auto fail = [](const std::string& what) {
    throw InvalidOption("PrioritizedReplayOptions: " + what);
  };
  if (!(o.alpha >= 0.0) || !std::isfinite(o.alpha)) {
    fail("alpha must be finite and >= 0, got " + std::to_string(o.alpha));
  }
  if (!(o.beta_start >= 0.0 && o.beta_start <= 1.0)) {
    fail("beta_start must be in [0, 1], got " + std::to_string(o.beta_start));
  }
  if (o.beta_steps < 1) fail("beta_steps must be >= 1, got " + std::to_string(o.beta_steps));
  if (!(o.epsilon > 0.0) || !std::isfinite(o.epsilon)) {
    fail("epsilon must be finite and > 0, got " + std::to_string(o.epsilon));
  }
  return o;
}

}  // namespace

double annealed_beta(const PrioritizedReplayOptions& options, long long step) {
  const double progress = std::min(
      1.0, static_cast<double>(std::max(0LL, step)) / static_cast<double>(options.beta_steps));
  return options.beta_start + (1.0 - options.beta_start) * progress;
}

PrioritizedReplay::PrioritizedReplay(int capacity, int obs_size, PrioritizedReplayOptions options)
    : options_(checked(options)),
      buffer_(capacity, obs_size),
      tree_(capacity),
      priorities_(static_cast<std::size_t>(capacity), 0.0) {}

int PrioritizedReplay::add(const Transition& t, double discount) {
  const int slot = buffer_.add(t, discount);
  priorities_[static_cast<std::size_t>(slot)] = max_priority_;
  tree_.update(slot, std::pow(max_priority_, options_.alpha));
  return slot;
}

void PrioritizedReplay::sample(ReplayBatch& batch, Rng& rng, double beta) const {
  if (buffer_.empty()) throw std::logic_error("PrioritizedReplay::sample: the buffer is empty");
  const int b = batch.size();
  const double total = tree_.total();
  const double segment = total / b;
  const double n = buffer_.size();
  double max_weight = 0.0;
  for (int j = 0; j < b; ++j) {
    const double u = (j + uniform01(rng)) * segment;  // uniform in segment j
    const int i = tree_.find(u);
    batch.indices[static_cast<std::size_t>(j)] = i;
    const double p = tree_.priority(i) / total;  // P(i)
    batch.weights(j) = std::pow(n * p, -beta);   // (N·P(i))^−β
    max_weight = std::max(max_weight, batch.weights(j));
  }
  batch.weights /= max_weight;  // normalised so the largest weight is 1
  buffer_.gather(batch);
}

void PrioritizedReplay::update_priorities(std::span<const int> slots,
                                          const Eigen::Ref<const Eigen::VectorXd>& td) {
  if (static_cast<Eigen::Index>(slots.size()) != td.size()) {
    throw std::invalid_argument(
        "PrioritizedReplay::update_priorities: " + std::to_string(slots.size()) + " slots but " +
        std::to_string(td.size()) + " TD errors");
  }
  for (std::size_t j = 0; j < slots.size(); ++j) {
    const int slot = slots[j];
    if (slot < 0 || slot >= buffer_.size()) {
      throw std::out_of_range("PrioritizedReplay::update_priorities: slot " + std::to_string(slot) +
                              " is not filled");
    }
    const double p =
        std::abs(td(static_cast<Eigen::Index>(j))) + options_.epsilon;  // p_i = |δ_i| + ε
    if (!std::isfinite(p)) {
      throw std::invalid_argument("PrioritizedReplay::update_priorities: TD error is not finite");
    }
    max_priority_ = std::max(max_priority_, p);
    priorities_[static_cast<std::size_t>(slot)] = p;
    tree_.update(slot, std::pow(p, options_.alpha));
  }
}

}  // namespace rl::deep
