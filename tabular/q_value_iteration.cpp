// Q-value iteration over the packed model, one Q entry per legal state-action pair.
#include "tabular/q_value_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tabular/dp_checks.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {

void validate(const QValueIterationOptions& options) {
  detail::check_gamma("QValueIterationOptions", options.gamma);
  detail::check_theta("QValueIterationOptions", options.theta);
  detail::check_count("QValueIterationOptions", "max_sweeps", options.max_sweeps, 1, 1'000'000'000);
  detail::check_tie_tolerance("QValueIterationOptions", options.tie_tolerance);
}

QValueIterationResult q_value_iteration(const FiniteMdp& mdp, const QValueIterationOptions& options,
                                        const SweepObserver& observer) {
  validate(options);
  const SweepModel m(mdp);
  const double gamma = options.gamma;
  const int num_states = m.num_states();
  std::vector<double> q(static_cast<std::size_t>(m.num_pairs()), 0.0);  // Q(s,a) per pair
  Values v = Values::Zero(num_states);  // max_a' Q(s',a'), 0 for terminal states

  const int* pair_begin = m.state_pair_begin.data();
  const int* outcome_begin = m.pair_outcome_begin.data();
  const double* reward = m.pair_reward.data();
  const double* prob = m.outcome_prob.data();
  const State* next = m.outcome_next.data();

  QValueIterationResult result;
  while (result.sweeps < options.max_sweeps) {
    double delta = 0.0;
    for (int k = 0; k < m.num_pairs(); ++k) {
      // Q_{k+1}(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) max_a' Q_k(s',a'),  with v = max_a' Q_k
      double expected = 0.0;
      if (m.deterministic) {
        expected = v[next[k]];  // one successor, p = 1
      } else {
        for (int j = outcome_begin[k]; j < outcome_begin[k + 1]; ++j)
          expected += prob[j] * v[next[j]];
      }
      const double updated = reward[k] + gamma * expected;
      delta = std::max(delta, std::abs(updated - q[static_cast<std::size_t>(k)]));
      q[static_cast<std::size_t>(k)] = updated;
    }
    // v = max_a Q_{k+1}(·, a), read by the next sweep (terminal states keep 0).
    for (State s = 0; s < num_states; ++s) {
      if (pair_begin[s] == pair_begin[s + 1]) continue;
      v[s] = *std::max_element(q.begin() + pair_begin[s], q.begin() + pair_begin[s + 1]);
    }
    ++result.sweeps;
    result.delta = delta;
    result.residuals.push_back(delta);
    if (observer)
      observer(SweepInfo{.iteration = 0, .sweep = result.sweeps, .delta = delta, .values = v});
    if (!std::isfinite(delta)) break;
    if (delta < options.theta) {
      result.converged = true;
      break;
    }
  }

  result.q = ActionValues::Constant(num_states, mdp.num_actions(),
                                    -std::numeric_limits<double>::infinity());
  for (State s = 0; s < num_states; ++s) {
    for (int k = pair_begin[s]; k < pair_begin[s + 1]; ++k) {
      result.q(s, m.pair_action[static_cast<std::size_t>(k)]) = q[static_cast<std::size_t>(k)];
    }
  }
  result.values = std::move(v);
  if (result.values.allFinite()) {
    GreedyPolicy greedy = greedy_policy(mdp, result.q, options.tie_tolerance);
    result.policy = std::move(greedy.policy);
    result.optimal_actions = std::move(greedy.actions);
  }
  return result;
}

}  // namespace rl::tabular
