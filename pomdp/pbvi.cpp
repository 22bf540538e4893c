#include "pomdp/pbvi.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "pomdp/belief.hpp"

namespace rl::pomdp {

namespace {

void validate(const FinitePomdp& pomdp, const PbviOptions& o) {
  if (o.expansions < 0) {
    throw_invalid_option("PbviOptions.expansions", fmt::format("{}", o.expansions), "≥ 0");
  }
  if (o.backups < 1) {
    throw_invalid_option("PbviOptions.backups", fmt::format("{}", o.backups), "≥ 1");
  }
  if (!(o.epsilon >= 0.0) || !std::isfinite(o.epsilon)) {
    throw_invalid_option("PbviOptions.epsilon", fmt::format("{}", o.epsilon),
                         "a finite number ≥ 0");
  }
  if (o.max_beliefs < 1) {
    throw_invalid_option("PbviOptions.max_beliefs", fmt::format("{}", o.max_beliefs), "≥ 1");
  }
  if (!(pomdp.gamma() < 1.0)) {
    throw_invalid_option("the POMDP's gamma", fmt::format("{}", pomdp.gamma()),
                         "[0, 1) for PBVI (its lower bound is min R / (1 − γ))");
  }
}

double distance_to_set(const Belief& b, const std::vector<Belief>& set) {
  double best = std::numeric_limits<double>::infinity();
  for (const Belief& x : set) best = std::min(best, (b - x).lpNorm<1>());
  return best;
}

}  // namespace

ValueFunction point_based_backup(const FinitePomdp& pomdp, const ValueFunction& v,
                                 const std::vector<Belief>& beliefs) {
  const int num_actions = pomdp.num_actions();
  const int num_obs = pomdp.num_observations();
  // g^{a,o}_α for every α ∈ V, computed once for all beliefs.
  std::vector<Eigen::MatrixXd> g(static_cast<std::size_t>(num_actions * num_obs));
  for (Action a = 0; a < num_actions; ++a) {
    for (Observation o = 0; o < num_obs; ++o) {
      Eigen::MatrixXd& m = g[static_cast<std::size_t>(a * num_obs + o)];
      m.resize(pomdp.num_states(), v.size());
      for (int i = 0; i < v.size(); ++i) {
        m.col(i) = back_project(pomdp, v.vectors[static_cast<std::size_t>(i)].alpha, a, o);
      }
    }
  }
  ValueFunction next;
  for (const Belief& b : beliefs) {
    AlphaVector best{Eigen::VectorXd(), -1};
    double best_value = -std::numeric_limits<double>::infinity();
    for (Action a = 0; a < num_actions; ++a) {
      // α^a_b = R(·,a) + γ Σ_o argmax_g g·b
      Eigen::VectorXd alpha = pomdp.rewards().col(a);
      for (Observation o = 0; o < num_obs; ++o) {
        const Eigen::MatrixXd& m = g[static_cast<std::size_t>(a * num_obs + o)];
        Eigen::Index top = 0;
        (m.transpose() * b).maxCoeff(&top);
        alpha += pomdp.gamma() * m.col(top);
      }
      const double value = alpha.dot(b);
      if (value > best_value) {
        best_value = value;
        best = {std::move(alpha), a};
      }
    }
    const bool seen = std::any_of(next.vectors.begin(), next.vectors.end(), [&](const auto& x) {
      return x.action == best.action && x.alpha == best.alpha;
    });
    if (!seen) next.vectors.push_back(std::move(best));
  }
  return next;
}

PbviResult pbvi(const FinitePomdp& pomdp, const PbviOptions& options,
                const std::function<void(const PbviRound&)>& observer) {
  validate(pomdp, options);
  PbviResult result;
  result.beliefs.push_back(pomdp.initial_belief());
  const double lower = pomdp.rewards().minCoeff() / (1.0 - pomdp.gamma());
  result.value.vectors.push_back({Eigen::VectorXd::Constant(pomdp.num_states(), lower), 0});
  Rng rng(options.seed);
  for (int round = 0; round <= options.expansions; ++round) {
    if (round > 0) {
      // Stochastic simulation with explorative action: one successor per belief of B.
      std::vector<Belief> added;
      const std::size_t size = result.beliefs.size();
      for (std::size_t i = 0; i < size; ++i) {
        if (result.beliefs.size() + added.size() >= static_cast<std::size_t>(options.max_beliefs)) {
          break;
        }
        Belief farthest;
        double farthest_distance = 0.0;
        for (Action a = 0; a < pomdp.num_actions(); ++a) {
          const State s = sample_state(result.beliefs[i], rng);
          const State next = sample_next_state(pomdp, s, a, rng);
          const Observation o = sample_observation(pomdp, a, next, rng);
          Belief successor = update_belief(pomdp, result.beliefs[i], a, o).belief;
          const double d = std::min(distance_to_set(successor, result.beliefs),
                                    distance_to_set(successor, added));
          if (d > farthest_distance) {
            farthest_distance = d;
            farthest = std::move(successor);
          }
        }
        if (farthest_distance > 1e-12) added.push_back(std::move(farthest));
      }
      for (Belief& b : added) result.beliefs.push_back(std::move(b));
    }
    PbviRound info;
    info.beliefs = static_cast<int>(result.beliefs.size());
    for (int k = 0; k < options.backups; ++k) {
      ValueFunction next = point_based_backup(pomdp, result.value, result.beliefs);
      double change = 0.0;
      for (const Belief& b : result.beliefs) {
        change = std::max(change, std::abs(next.value(b) - result.value.value(b)));
      }
      result.value = std::move(next);
      ++info.backups;
      if (change <= options.epsilon) break;
    }
    info.vectors = result.value.size();
    info.value_at_start = result.value.value(pomdp.initial_belief());
    result.rounds.push_back(info);
    if (observer) observer(info);
  }
  return result;
}

}  // namespace rl::pomdp
