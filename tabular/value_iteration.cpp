// Value iteration: synchronous (optionally over several threads) or in-place sweeps over the
// packed model, one bellman_optimality_backup per state.
#include "tabular/value_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "tabular/dp_backup.hpp"
#include "tabular/dp_checks.hpp"
#include "tabular/parallel_sweep.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {

namespace {

// One synchronous sweep over the states [begin, end): out = B v there; returns max |Δ|.
double sweep_synchronous(const SweepModel& m, double gamma, const double* v, double* out, int begin,
                         int end) {
  double delta = 0.0;
  for (State s = begin; s < end; ++s) {
    const double value = bellman_optimality_backup(m, v, gamma, s);  // eq. 4.10
    delta = std::max(delta, std::abs(value - v[s]));
    out[s] = value;
  }
  return delta;
}

// One in-place sweep in the given order: each new value is used at once by later backups.
double sweep_in_place(const SweepModel& m, double gamma, double* v,
                      const std::vector<State>& order) {
  double delta = 0.0;
  for (const State s : order) {
    const double value = bellman_optimality_backup(m, v, gamma, s);  // eq. 4.10
    delta = std::max(delta, std::abs(value - v[s]));
    v[s] = value;
  }
  return delta;
}

}  // namespace

void validate(const ValueIterationOptions& options) {
  detail::check_gamma("ValueIterationOptions", options.gamma);
  detail::check_theta("ValueIterationOptions", options.theta);
  detail::check_count("ValueIterationOptions", "max_sweeps", options.max_sweeps, 1, 1'000'000'000);
  detail::check_count("ValueIterationOptions", "threads", options.threads, 1, 256);
  detail::check_tie_tolerance("ValueIterationOptions", options.tie_tolerance);
  if (options.threads > 1 && options.mode == SweepMode::InPlace) {
    throw InvalidOption(fmt::format(
        "ValueIterationOptions.threads = {} needs mode = Synchronous: an in-place sweep is "
        "sequential",
        options.threads));
  }
}

Values max_reward_values(const FiniteMdp& mdp) {
  Values v = Values::Zero(mdp.num_states());
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.pair_begin(s) == mdp.pair_end(s)) continue;
    double best = -std::numeric_limits<double>::infinity();
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k)
      best = std::max(best, mdp.pair_reward(k));
    v[s] = best;
  }
  return v;
}

Values lower_bound_values(const FiniteMdp& mdp, double gamma) {
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    throw InvalidOption(fmt::format(
        "InitialValues::LowerBound needs 0 ≤ γ < 1 (got gamma = {}): with γ = 1 returns have no "
        "lower bound in general",
        gamma));
  }
  double lowest = 0.0;
  for (int k = 0; k < mdp.num_pairs(); ++k) lowest = std::min(lowest, mdp.pair_reward(k));
  Values v = Values::Constant(mdp.num_states(), lowest / (1.0 - gamma));
  for (State t : mdp.terminal_states()) v[t] = 0.0;
  return v;
}

Values initial_values(const FiniteMdp& mdp, InitialValues initial, double gamma) {
  switch (initial) {
    case InitialValues::MaxReward:
      return max_reward_values(mdp);
    case InitialValues::LowerBound:
      return lower_bound_values(mdp, gamma);
    case InitialValues::Zero:
      break;
  }
  return Values::Zero(mdp.num_states());
}

ValueIteration::ValueIteration(const FiniteMdp& mdp, const ValueIterationOptions& options)
    : ValueIteration(mdp, options, initial_values(mdp, options.initial, options.gamma)) {}

ValueIteration::ValueIteration(const FiniteMdp& mdp, const ValueIterationOptions& options,
                               Values initial)
    : options_(options), model_(mdp), v_(std::move(initial)) {
  validate(options);
  if (v_.size() != mdp.num_states()) {
    throw InvalidModel(fmt::format("value_iteration: initial values have {} entries, expected {}",
                                   v_.size(), mdp.num_states()));
  }
  for (State t : mdp.terminal_states()) v_[t] = 0.0;
  if (options.mode == SweepMode::Synchronous) {
    next_ = v_;
    parallel_ = std::make_unique<ParallelSweep>(model_.state_pair_begin, options.threads);
  } else {
    order_ = sweep_order(mdp, options.order);
  }
}

ValueIteration::~ValueIteration() = default;

double ValueIteration::sweep() {
  const double gamma = options_.gamma;
  double delta = 0.0;
  if (options_.mode == SweepMode::InPlace) {
    delta = sweep_in_place(model_, gamma, v_.data(), order_);
  } else {
    // v_{k+1} from v_k, split by state ranges over options.threads threads (one range on one).
    const double* v = v_.data();
    double* out = next_.data();
    delta = parallel_->run(
        [&](int begin, int end) { return sweep_synchronous(model_, gamma, v, out, begin, end); });
    v_.swap(next_);
  }
  ++sweeps_;
  return delta;
}

ValueIterationResult value_iteration(const FiniteMdp& mdp, const ValueIterationOptions& options,
                                     const SweepObserver& observer) {
  validate(options);
  return value_iteration(mdp, options, initial_values(mdp, options.initial, options.gamma),
                         observer);
}

ValueIterationResult value_iteration(const FiniteMdp& mdp, const ValueIterationOptions& options,
                                     Values initial, const SweepObserver& observer) {
  ValueIteration vi(mdp, options, std::move(initial));
  ValueIterationResult result;
  result.backups_per_sweep = vi.backups_per_sweep();
  result.residuals.reserve(static_cast<std::size_t>(std::min(options.max_sweeps, 4096)));
  while (result.sweeps < options.max_sweeps) {
    const double delta = vi.sweep();
    ++result.sweeps;
    result.delta = delta;
    result.residuals.push_back(delta);
    if (observer)
      observer(
          SweepInfo{.iteration = 0, .sweep = result.sweeps, .delta = delta, .values = vi.values()});
    if (!std::isfinite(delta)) break;  // diverged: report non-convergence at once
    if (delta < options.theta) {
      result.converged = true;
      break;
    }
  }
  result.values = vi.values();

  // The greedy policy with respect to the final values (eq. 4.9), keeping all tied actions.
  if (result.values.allFinite()) {
    result.q = action_values(mdp, result.values, options.gamma);
    GreedyPolicy greedy = greedy_policy(mdp, result.q, options.tie_tolerance);
    result.policy = std::move(greedy.policy);
    result.optimal_actions = std::move(greedy.actions);
  }
  return result;
}

Values bellman_optimality_backup(const FiniteMdp& mdp, const Values& v, double gamma) {
  detail::check_gamma("bellman_optimality_backup", gamma);
  if (v.size() != mdp.num_states()) {
    throw InvalidModel(fmt::format("bellman_optimality_backup: v has {} entries, expected {}",
                                   v.size(), mdp.num_states()));
  }
  const SweepModel model(mdp);
  Values in = v;  // v(terminal) = 0 by definition, whatever the vector holds there
  for (State t : mdp.terminal_states()) in[t] = 0.0;
  Values out = Values::Zero(mdp.num_states());
  sweep_synchronous(model, gamma, in.data(), out.data(), 0, mdp.num_states());
  return out;
}

double theta_for_epsilon(double epsilon, double gamma) {
  if (!(epsilon > 0.0 && std::isfinite(epsilon))) {
    throw InvalidOption(
        fmt::format("theta_for_epsilon: epsilon = {} is out of range: expected ε > 0", epsilon));
  }
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    throw InvalidOption(fmt::format(
        "theta_for_epsilon: gamma = {} is out of range [0, 1): with γ = 1 there is no bound",
        gamma));
  }
  if (gamma == 0.0) return std::numeric_limits<double>::infinity();
  return epsilon * (1.0 - gamma) / (2.0 * gamma);
}

}  // namespace rl::tabular
