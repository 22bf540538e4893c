// Policy improvement: q from v, greedy action sets with ties, and the policy-stable test.
#include "tabular/policy_improvement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "tabular/dp_checks.hpp"

namespace rl::tabular {

namespace {

void check_sizes(const char* where, const FiniteMdp& mdp, Eigen::Index rows, Eigen::Index cols) {
  if (rows != mdp.num_states() || cols != mdp.num_actions()) {
    throw InvalidModel(fmt::format("{}: got {} x {}, the model has {} states x {} actions", where,
                                   rows, cols, mdp.num_states(), mdp.num_actions()));
  }
}

}  // namespace

ActionValues action_values(const FiniteMdp& mdp, const Values& v, double gamma) {
  detail::check_gamma("action_values", gamma);
  if (v.size() != mdp.num_states()) {
    throw InvalidModel(fmt::format("action_values: v has {} entries, expected {} (one per state)",
                                   v.size(), mdp.num_states()));
  }
  ActionValues q = ActionValues::Constant(mdp.num_states(), mdp.num_actions(),
                                          -std::numeric_limits<double>::infinity());
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      // q(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v(s'), with v(terminal) = 0     (eq. 4.6)
      double expected = 0.0;
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
        if (!o.terminal) expected += o.prob * v[o.next];
      }
      q(s, mdp.pair_action(k)) = mdp.pair_reward(k) + gamma * expected;
    }
  }
  return q;
}

GreedyPolicy greedy_policy(const FiniteMdp& mdp, const ActionValues& q, double tie_tolerance) {
  detail::check_tie_tolerance("greedy_policy", tie_tolerance);
  check_sizes("greedy_policy: q", mdp, q.rows(), q.cols());
  GreedyPolicy greedy{.policy = TabularPolicy(mdp.num_states(), mdp.num_actions()),
                      .actions = ActionSets()};
  greedy.actions.clear();
  for (State s = 0; s < mdp.num_states(); ++s) {
    const std::span<const Action> legal = mdp.legal_actions(s);
    if (!legal.empty()) {
      double best = -std::numeric_limits<double>::infinity();
      for (Action a : legal) best = std::max(best, q(s, a));
      const double cutoff = best - tie_tolerance * std::max(1.0, std::abs(best));
      int ties = 0;
      for (Action a : legal) {
        if (q(s, a) >= cutoff) {
          greedy.actions.push(a);
          ++ties;
        }
      }
      if (ties == 0) {  // q is NaN or −∞ everywhere: no action is better than another
        throw InvalidModel(fmt::format("greedy_policy: state {} ({}) has no finite action value", s,
                                       mdp.state_name(s)));
      }
      for (Action a : legal) {
        if (q(s, a) >= cutoff) greedy.policy.set(s, a, 1.0 / ties);
      }
    }
    greedy.actions.close_state();
  }
  return greedy;
}

GreedyPolicy improve_policy(const FiniteMdp& mdp, const Values& v, double gamma,
                            double tie_tolerance) {
  return greedy_policy(mdp, action_values(mdp, v, gamma), tie_tolerance);
}

int count_changed_states(const FiniteMdp& mdp, const TabularPolicy& old_policy,
                         const ActionSets& greedy_actions) {
  old_policy.validate(mdp);
  if (greedy_actions.num_states() != mdp.num_states()) {
    throw InvalidModel(fmt::format("count_changed_states: action sets for {} states, expected {}",
                                   greedy_actions.num_states(), mdp.num_states()));
  }
  int changed = 0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (Action a : mdp.legal_actions(s)) {
      if (old_policy.prob(s, a) > 0.0 && !greedy_actions.contains(s, a)) {
        ++changed;
        break;
      }
    }
  }
  return changed;
}

bool is_greedy_for(const FiniteMdp& mdp, const TabularPolicy& policy, const Values& v, double gamma,
                   double tie_tolerance) {
  detail::check_gamma("is_greedy_for", gamma);
  detail::check_tie_tolerance("is_greedy_for", tie_tolerance);
  check_sizes("is_greedy_for: policy", mdp, policy.num_states(), policy.num_actions());
  if (v.size() != mdp.num_states()) {
    throw InvalidModel(fmt::format("is_greedy_for: v has {} entries, expected {} (one per state)",
                                   v.size(), mdp.num_states()));
  }
  std::vector<double> q;  // q(s,a) of the legal pairs of one state (eq. 4.6)
  for (State s = 0; s < mdp.num_states(); ++s) {
    q.clear();
    double best = -std::numeric_limits<double>::infinity();
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      double expected = 0.0;
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
        if (!o.terminal) expected += o.prob * v[o.next];
      }
      q.push_back(mdp.pair_reward(k) + gamma * expected);
      best = std::max(best, q.back());
    }
    const double cutoff = best - tie_tolerance * std::max(1.0, std::abs(best));
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      const double pi = policy.prob(s, mdp.pair_action(k));
      // Not greedy: below the cutoff, or no comparison possible (NaN), as in greedy_policy.
      if (pi > 0.0 && !(q[static_cast<std::size_t>(k - mdp.pair_begin(s))] >= cutoff)) {
        return false;
      }
    }
  }
  return true;
}

bool is_policy_stable(const FiniteMdp& mdp, const TabularPolicy& old_policy,
                      const ActionSets& greedy_actions) {
  return count_changed_states(mdp, old_policy, greedy_actions) == 0;
}

}  // namespace rl::tabular
