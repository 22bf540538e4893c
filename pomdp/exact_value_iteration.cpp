#include "pomdp/exact_value_iteration.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

namespace {

// A ⊕ B, each sum tagged with the action both sides share.
std::vector<AlphaVector> cross_sum(const std::vector<AlphaVector>& a,
                                   const std::vector<AlphaVector>& b) {
  std::vector<AlphaVector> sums;
  sums.reserve(a.size() * b.size());
  for (const AlphaVector& x : a) {
    for (const AlphaVector& y : b) sums.push_back({x.alpha + y.alpha, x.action});
  }
  return sums;
}

struct TooManyVectors {};

}  // namespace

ValueFunction exact_backup(const FinitePomdp& pomdp, const ValueFunction& previous,
                           double prune_tolerance, ExactSweepInfo* info, int max_vectors) {
  const int num_obs = pomdp.num_observations();
  PruneStats stats;
  std::vector<AlphaVector> all;
  for (Action a = 0; a < pomdp.num_actions(); ++a) {
    const Eigen::VectorXd share = pomdp.rewards().col(a) / num_obs;
    std::vector<AlphaVector> gamma_a;
    for (Observation o = 0; o < num_obs; ++o) {
      // Γ^{a,o} = { R(·,a)/|O| + γ g^{a,o}_α : α ∈ V }
      std::vector<AlphaVector> gamma_ao;
      gamma_ao.reserve(previous.vectors.size());
      for (const AlphaVector& alpha : previous.vectors) {
        gamma_ao.push_back({share + pomdp.gamma() * back_project(pomdp, alpha.alpha, a, o), a});
      }
      gamma_ao = prune(std::move(gamma_ao), prune_tolerance, &stats);
      if (o == 0) {
        gamma_a = std::move(gamma_ao);
      } else {
        if (gamma_a.size() * gamma_ao.size() > static_cast<std::size_t>(max_vectors)) {
          throw TooManyVectors{};
        }
        gamma_a = prune(cross_sum(gamma_a, gamma_ao), prune_tolerance, &stats);
      }
    }
    for (AlphaVector& v : gamma_a) all.push_back(std::move(v));
  }
  ValueFunction next{prune(std::move(all), prune_tolerance, &stats)};
  if (info != nullptr) {
    info->vectors = next.size();
    info->candidates = stats.candidates;
    info->lps = stats.lps;
  }
  return next;
}

ExactValueIterationResult exact_value_iteration(
    const FinitePomdp& pomdp, const ExactValueIterationOptions& options,
    const std::function<void(const ExactSweepInfo&)>& observer) {
  if (options.horizon < 0) {
    throw_invalid_option("ExactValueIterationOptions.horizon", fmt::format("{}", options.horizon),
                         "≥ 0");
  }
  if (!(options.epsilon >= 0.0) || !std::isfinite(options.epsilon)) {
    throw_invalid_option("ExactValueIterationOptions.epsilon", fmt::format("{}", options.epsilon),
                         "a finite number ≥ 0");
  }
  if (!(options.prune_tolerance > 0.0) || !std::isfinite(options.prune_tolerance)) {
    throw_invalid_option("ExactValueIterationOptions.prune_tolerance",
                         fmt::format("{}", options.prune_tolerance), "a finite number > 0");
  }
  if (options.max_vectors < 1) {
    throw_invalid_option("ExactValueIterationOptions.max_vectors",
                         fmt::format("{}", options.max_vectors), "≥ 1");
  }
  if (pomdp.gamma() >= 1.0 && options.epsilon > 0.0) {
    throw_invalid_option("ExactValueIterationOptions.epsilon", fmt::format("{}", options.epsilon),
                         "0 (a fixed horizon) when gamma = 1: the values need not converge");
  }
  ExactValueIterationResult result;
  result.value.vectors.push_back({Eigen::VectorXd::Zero(pomdp.num_states()), -1});  // V_0 = {0}
  if (options.keep_history) result.history.push_back(result.value);
  for (int t = 1; t <= options.horizon; ++t) {
    ExactSweepInfo info;
    info.horizon = t;
    ValueFunction next;
    try {
      next = exact_backup(pomdp, result.value, options.prune_tolerance, &info, options.max_vectors);
    } catch (const TooManyVectors&) {
      result.exploded = true;
      break;
    }
    info.difference = max_difference(next, result.value);
    result.value = std::move(next);
    result.horizon = t;
    result.difference = info.difference;
    if (options.keep_history) result.history.push_back(result.value);
    if (observer) observer(info);
    if (options.epsilon > 0.0 && info.difference <= options.epsilon) {
      result.converged = true;
      break;
    }
  }
  return result;
}

}  // namespace rl::pomdp
