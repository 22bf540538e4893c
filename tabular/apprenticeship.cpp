// Apprenticeship learning by the projection method (Abbeel & Ng 2004, §3.1).
#include "tabular/apprenticeship.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {

void validate(const ApprenticeshipOptions& options) {
  if (!(options.gamma >= 0.0 && options.gamma < 1.0)) {
    throw_invalid_option("ApprenticeshipOptions.gamma", fmt::format("{}", options.gamma), "[0, 1)");
  }
  if (!(options.epsilon > 0.0 && std::isfinite(options.epsilon))) {
    throw_invalid_option("ApprenticeshipOptions.epsilon", fmt::format("{}", options.epsilon),
                         "a finite number > 0");
  }
  if (options.max_iterations < 1 || options.max_iterations > 100000) {
    throw_invalid_option("ApprenticeshipOptions.max_iterations",
                         std::to_string(options.max_iterations), "1 to 100000");
  }
  if (!(options.feature_tolerance > 0.0 && options.feature_tolerance < 1.0)) {
    throw_invalid_option("ApprenticeshipOptions.feature_tolerance",
                         fmt::format("{}", options.feature_tolerance), "(0, 1)");
  }
  if (!(options.solver_theta > 0.0 && options.solver_theta < 1.0)) {
    throw_invalid_option("ApprenticeshipOptions.solver_theta",
                         fmt::format("{}", options.solver_theta), "(0, 1)");
  }
}

Eigen::VectorXd discounted_feature_expectations(const mdp::FiniteMdp& mdp,
                                                const mdp::TabularPolicy& policy,
                                                const Eigen::MatrixXd& features,
                                                const Eigen::VectorXd& d0, double gamma,
                                                double tolerance) {
  validate_features(mdp, features, "discounted_feature_expectations");
  policy.validate(mdp);
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    throw_invalid_option("discounted_feature_expectations: gamma", fmt::format("{}", gamma),
                         "[0, 1)");
  }
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    throw_invalid_option("discounted_feature_expectations: tolerance", fmt::format("{}", tolerance),
                         "(0, 1)");
  }
  if (d0.size() != mdp.num_states() || (d0.array() < 0.0).any() ||
      std::abs(d0.sum() - 1.0) > 1e-9) {
    throw InvalidModel(
        fmt::format("discounted_feature_expectations: d0 has {} entries summing to {}: allowed: a "
                    "distribution over the {} states",
                    d0.size(), d0.sum(), mdp.num_states()));
  }
  Eigen::VectorXd d = d0;  // d_t(s), the probability of being in non-terminal s at time t
  for (State t : mdp.terminal_states()) d[t] = 0.0;
  Eigen::VectorXd next = Eigen::VectorXd::Zero(mdp.num_states());
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(features.cols());
  Eigen::VectorXd step_features(features.cols());
  double discount = 1.0;  // γ^t
  while (discount * d.sum() / (1.0 - gamma) >= tolerance) {
    step_features.noalias() = features.transpose() * d;  // Σ_s d_t(s) φ(s)
    mu += discount * step_features;                      // γ^t Σ_s d_t(s) φ(s)
    next.setZero();
    for (State s = 0; s < mdp.num_states(); ++s) {
      if (d[s] == 0.0) continue;
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
        const double mass = d[s] * policy.prob(s, mdp.pair_action(k));
        if (mass == 0.0) continue;
        for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
          if (!o.terminal) next[o.next] += mass * o.prob;  // a terminal state ends the sum
        }
      }
    }
    d.swap(next);
    discount *= gamma;
  }
  return mu;
}

Eigen::VectorXd empirical_discounted_features(const mdp::FiniteMdp& mdp,
                                              const Eigen::MatrixXd& features,
                                              std::span<const Demonstration> demos, double gamma) {
  validate_features(mdp, features, "empirical_discounted_features");
  validate_demonstrations(mdp, demos, 0, "empirical_discounted_features");
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(features.cols());
  for (const Demonstration& d : demos) {
    double discount = 1.0;
    for (const State s : d.states) {
      if (mdp.is_terminal(s)) break;
      mu += discount * features.row(s).transpose();
      discount *= gamma;
    }
  }
  return mu / static_cast<double>(demos.size());
}

ApprenticeshipResult apprenticeship_projection(const mdp::FiniteMdp& mdp,
                                               const Eigen::MatrixXd& features,
                                               std::span<const Demonstration> demos,
                                               const ApprenticeshipOptions& options) {
  validate(options);
  validate_features(mdp, features, "apprenticeship_projection");
  validate_demonstrations(mdp, demos, 0, "apprenticeship_projection");
  const Eigen::VectorXd d0 = empirical_start_distribution(mdp.num_states(), demos);
  auto mu_of = [&](const mdp::TabularPolicy& pi) {
    return discounted_feature_expectations(mdp, pi, features, d0, options.gamma,
                                           options.feature_tolerance);
  };

  ApprenticeshipResult result;
  result.expert_mu = empirical_discounted_features(mdp, features, demos, options.gamma);
  const Eigen::VectorXd& mu_e = result.expert_mu;

  // π⁽⁰⁾: uniform; μ̄⁽⁰⁾ = μ⁽⁰⁾.
  {
    ApprenticeshipIteration first;
    first.iteration = 0;
    first.weights = Eigen::VectorXd::Zero(features.cols());
    first.policy = mdp::TabularPolicy::uniform(mdp);
    first.mu = mu_of(first.policy);
    first.mu_bar = first.mu;
    first.margin = (mu_e - first.mu).norm();
    first.distance = first.margin;
    result.iterations.push_back(std::move(first));
    result.mixture = {1.0};
  }

  for (int i = 1; i <= options.max_iterations; ++i) {
    const Eigen::VectorXd mu_bar = result.iterations.back().mu_bar;
    ApprenticeshipIteration it;
    it.iteration = i;
    it.weights = mu_e - mu_bar;  // w⁽ⁱ⁾ = μ_E − μ̄⁽ⁱ⁻¹⁾
    it.margin = it.weights.norm();
    if (it.margin <= options.epsilon) {
      result.converged = true;
      break;
    }
    // π⁽ⁱ⁾: optimal for r(s) = w⁽ⁱ⁾ᵀφ(s).
    const mdp::FiniteMdp reward_mdp = state_reward_mdp(mdp, features * it.weights);
    ValueIterationResult solved =
        value_iteration(reward_mdp, {.gamma = options.gamma, .theta = options.solver_theta});
    it.policy = std::move(solved.policy);
    it.mu = mu_of(it.policy);
    // Project μ_E onto the segment from μ̄⁽ⁱ⁻¹⁾ to μ⁽ⁱ⁾.
    const Eigen::VectorXd step = it.mu - mu_bar;
    const double length2 = step.squaredNorm();
    const double alpha =
        length2 > 0.0 ? std::clamp(step.dot(mu_e - mu_bar) / length2, 0.0, 1.0) : 0.0;
    it.mu_bar = mu_bar + alpha * step;
    it.distance = (mu_e - it.mu_bar).norm();
    for (double& lambda : result.mixture) lambda *= 1.0 - alpha;
    result.mixture.push_back(alpha);
    result.iterations.push_back(std::move(it));
    if (result.iterations.back().distance <= options.epsilon) {
      result.converged = true;
      break;
    }
  }

  double best = std::numeric_limits<double>::infinity();
  for (const ApprenticeshipIteration& it : result.iterations) {
    const double d = (mu_e - it.mu).norm();
    if (d < best) {
      best = d;
      result.closest = it.iteration;
    }
  }
  return result;
}

}  // namespace rl::tabular
