// Sampling a FiniteMdp: inverse CDF over precomputed cumulative probabilities.
#include "mdp/mdp_environment.hpp"

#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::mdp {

MdpEnvironment::MdpEnvironment(const FiniteMdp& mdp, MdpEnvironmentOptions options)
    : mdp_(&mdp), options_(options) {
  precompute();
}

MdpEnvironment::MdpEnvironment(FiniteMdp&& mdp, MdpEnvironmentOptions options)
    : MdpEnvironment(std::make_shared<const FiniteMdp>(std::move(mdp)), options) {}

MdpEnvironment::MdpEnvironment(std::shared_ptr<const FiniteMdp> mdp, MdpEnvironmentOptions options)
    : owned_(std::move(mdp)), mdp_(owned_.get()), options_(options) {
  if (mdp_ == nullptr) throw InvalidModel("MdpEnvironment: the model pointer is null");
  precompute();
}

void MdpEnvironment::precompute() {
  if (options_.time_limit < 0) {
    throw InvalidOption(fmt::format(
        "MdpEnvironment: time_limit {} is negative (allowed: 0 for none, or >= 1 steps)",
        options_.time_limit));
  }
  const FiniteMdp& mdp = *mdp_;
  const int num_actions = mdp.num_actions();
  pair_range_.assign(
      static_cast<std::size_t>(mdp.num_states()) * static_cast<std::size_t>(num_actions),
      Range{0, 0});
  branches_.reserve(static_cast<std::size_t>(mdp.num_outcomes()));
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      const int begin = static_cast<int>(branches_.size());
      double cumulative = 0.0;
      int last_positive = begin;
      for (const Outcome& o : mdp.pair_outcomes(k)) {
        cumulative += o.prob;
        if (o.prob > 0.0) last_positive = static_cast<int>(branches_.size());
        branches_.push_back(Branch{cumulative, o.next, o.reward, o.terminal});
      }
      // The sum is 1 only up to rounding: make sure every u in [0, 1) lands on a positive branch.
      for (auto i = static_cast<std::size_t>(last_positive); i < branches_.size(); ++i) {
        branches_[i].cdf = 2.0;
      }
      const std::size_t index =
          static_cast<std::size_t>(s) * static_cast<std::size_t>(num_actions) +
          static_cast<std::size_t>(mdp.pair_action(k));
      pair_range_[index] = Range{begin, static_cast<int>(branches_.size())};
    }
  }

  start_states_.clear();
  start_cdf_.clear();
  double cumulative = 0.0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    const double p = mdp.start_distribution()[s];
    if (p <= 0.0) continue;
    cumulative += p;
    start_states_.push_back(s);
    start_cdf_.push_back(cumulative);
  }
  start_cdf_.back() = 2.0;  // d0 is validated by MdpBuilder: at least one state has mass
}

State MdpEnvironment::reset(Rng& rng) {
  std::size_t i = 0;
  if (start_states_.size() > 1) {
    const double u = uniform01(rng);
    while (start_cdf_[i] <= u) ++i;
  }
  state_ = start_states_[i];
  steps_ = 0;
  done_ = false;
  return state_;
}

StepResult MdpEnvironment::step(Action action, Rng& rng) {
  const int num_actions = mdp_->num_actions();
  if (done_ || action < 0 || action >= num_actions) throw_bad_step(action);
  const Range range =
      pair_range_[static_cast<std::size_t>(state_) * static_cast<std::size_t>(num_actions) +
                  static_cast<std::size_t>(action)];
  if (range.begin == range.end) throw_bad_step(action);

  // Inverse CDF: the first branch whose cumulative probability exceeds u ~ U[0, 1).
  int k = range.begin;
  if (range.end - range.begin > 1) {
    const double u = uniform01(rng);
    while (branches_[static_cast<std::size_t>(k)].cdf <= u) ++k;
  }
  const Branch& b = branches_[static_cast<std::size_t>(k)];

  state_ = b.next;
  ++steps_;
  const bool truncated = !b.terminal && options_.time_limit > 0 && steps_ >= options_.time_limit;
  done_ = b.terminal || truncated;
  return StepResult{b.next, b.reward, b.terminal, truncated};
}

void MdpEnvironment::throw_bad_step(Action action) const {
  if (state_ < 0) throw std::logic_error("MdpEnvironment::step: called before reset()");
  if (done_) {
    throw std::logic_error(
        fmt::format("MdpEnvironment::step: the episode has ended ({} after {} steps); call reset()",
                    mdp_->is_terminal(state_) ? "terminated" : "truncated", steps_));
  }
  std::string legal;
  for (Action a : mdp_->legal_actions(state_)) {
    if (!legal.empty()) legal += ", ";
    legal += fmt::format("{} ({})", a, mdp_->action_name(a));
  }
  if (action < 0 || action >= mdp_->num_actions()) {
    throw InvalidModel(fmt::format("MdpEnvironment::step: action {} is out of range [0, {})",
                                   action, mdp_->num_actions()));
  }
  throw InvalidModel(fmt::format(
      "MdpEnvironment::step: action {} ({}) is not legal in state {} ({}); legal actions: {}",
      action, mdp_->action_name(action), state_, mdp_->state_name(state_), legal));
}

}  // namespace rl::mdp
