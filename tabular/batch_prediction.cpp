// Batch TD(0) and batch Monte Carlo (Sutton & Barto §6.3).
#include "tabular/batch_prediction.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace rl::tabular {

BatchPrediction::BatchPrediction(int num_states, BatchPredictionOptions options)
    : options_(options) {
  require_at_least("BatchPrediction: num_states", num_states, 1);
  require_range_open_low("BatchPredictionOptions.alpha", options_.alpha, 0.0, 1.0);
  require_range("BatchPredictionOptions.gamma", options_.gamma, 0.0, 1.0);
  if (!(options_.theta > 0.0) || !std::isfinite(options_.theta)) {
    throw InvalidOption(fmt::format(
        "BatchPredictionOptions.theta = {:g} is out of range: allowed 0 < theta, finite",
        options_.theta));
  }
  require_at_least("BatchPredictionOptions.max_sweeps", options_.max_sweeps, 1);
  require_finite("BatchPredictionOptions.initial_value", options_.initial_value);
  v_ = Values::Constant(num_states, options_.initial_value);
  increment_ = Values::Zero(num_states);
}

void BatchPrediction::add(State state, double reward, State next) {
  const auto key = std::make_tuple(state, reward, next);
  const auto found = index_.find(key);
  if (found != index_.end()) {
    entries_[found->second].count += 1.0;
    return;
  }
  index_.emplace(key, entries_.size());
  entries_.push_back({state, reward, next, 1.0});
}

void BatchPrediction::add_episode(const mdp::Episode& episode) {
  const int n = num_states();
  if (episode.states.size() != episode.rewards.size()) {
    throw std::invalid_argument(fmt::format(
        "BatchPrediction::add_episode: the episode has {} states S_0..S_(T-1) but {} rewards",
        episode.states.size(), episode.rewards.size()));
  }
  for (const State s : episode.states) require_state("BatchPrediction::add_episode", "state", s, n);
  const int T = episode.length();
  if (!episode.terminated && T > 0) {
    require_state("BatchPrediction::add_episode", "final_state", episode.final_state, n);
  }

  if (options_.method == BatchMethod::Td) {
    // (S_t, R_{t+1}, S_{t+1}); the last step of a terminated episode has no S_{t+1} to bootstrap.
    for (int t = 0; t < T; ++t) {
      const bool last = t == T - 1;
      const State next = !last ? episode.states[static_cast<std::size_t>(t) + 1]
                               : (episode.terminated ? -1 : episode.final_state);
      add(episode.states[static_cast<std::size_t>(t)], episode.rewards[static_cast<std::size_t>(t)],
          next);
    }
  } else {
    if (!episode.terminated) return;  // no complete returns
    // (S_t, G_t) with G_t = R_{t+1} + γ G_{t+1}, G_T = 0   (eq. 3.9)
    returns_.resize(static_cast<std::size_t>(T));
    double g = 0.0;
    for (int t = T - 1; t >= 0; --t) {
      g = episode.rewards[static_cast<std::size_t>(t)] + options_.gamma * g;
      returns_[static_cast<std::size_t>(t)] = g;
    }
    for (int t = 0; t < T; ++t) {
      add(episode.states[static_cast<std::size_t>(t)], returns_[static_cast<std::size_t>(t)], -1);
    }
  }
  ++episodes_;
  steps_ += T;
}

double BatchPrediction::sweep() {
  // ΔV(S_t) = Σ_t α [ target_t − V(S_t) ], each distinct step weighted by its count.
  increment_.setZero();
  for (const Entry& e : entries_) {
    const double bootstrap = e.next >= 0 ? options_.gamma * v_(e.next) : 0.0;
    increment_(e.state) += options_.alpha * e.count * (e.reward + bootstrap - v_(e.state));
  }
  v_ += increment_;  // V changes once per sweep, by the sum of the increments
  return increment_.cwiseAbs().maxCoeff();
}

BatchResult BatchPrediction::solve() {
  BatchResult result;
  while (result.sweeps < options_.max_sweeps) {
    result.delta = sweep();
    ++result.sweeps;
    if (result.delta < options_.theta) {
      result.converged = true;
      break;
    }
    if (!std::isfinite(result.delta)) break;  // α too large for this batch: diverged
  }
  return result;
}

}  // namespace rl::tabular
