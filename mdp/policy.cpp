// Tabular policies and the Markov chain (P^π, r^π) a policy induces on a FiniteMdp.
#include "mdp/policy.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/rng.hpp"

namespace rl::mdp {

TabularPolicy::TabularPolicy(int num_states, int num_actions) {
  if (num_states < 0 || num_actions < 0) {
    throw InvalidModel(
        fmt::format("TabularPolicy: size {}x{} is negative", num_states, num_actions));
  }
  probs_ = Eigen::MatrixXd::Zero(num_states, num_actions);
}

TabularPolicy TabularPolicy::uniform(const FiniteMdp& mdp) {
  TabularPolicy pi(mdp.num_states(), mdp.num_actions());
  for (State s = 0; s < mdp.num_states(); ++s) {
    const std::span<const Action> legal = mdp.legal_actions(s);
    for (Action a : legal) pi.set(s, a, 1.0 / static_cast<double>(legal.size()));
  }
  return pi;
}

TabularPolicy TabularPolicy::deterministic(const FiniteMdp& mdp,
                                           const std::vector<Action>& actions) {
  if (actions.size() != static_cast<std::size_t>(mdp.num_states())) {
    throw InvalidModel(
        fmt::format("deterministic policy: {} actions given, expected {} (one per state)",
                    actions.size(), mdp.num_states()));
  }
  TabularPolicy pi(mdp.num_states(), mdp.num_actions());
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s)) continue;  // any value is allowed and ignored
    const Action a = actions[static_cast<std::size_t>(s)];
    if (!mdp.is_legal(s, a)) {
      throw InvalidModel(
          fmt::format("deterministic policy: action {} is not legal in state {} ({})", a, s,
                      mdp.state_name(s)));
    }
    pi.set(s, a, 1.0);
  }
  return pi;
}

void TabularPolicy::validate(const FiniteMdp& mdp) const {
  if (num_states() != mdp.num_states() || num_actions() != mdp.num_actions()) {
    throw InvalidModel(
        fmt::format("policy: has {} states x {} actions, the model has {} states x {} actions",
                    num_states(), num_actions(), mdp.num_states(), mdp.num_actions()));
  }
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s)) continue;
    double total = 0.0;
    for (Action a = 0; a < mdp.num_actions(); ++a) {
      const double p = probs_(s, a);
      if (!std::isfinite(p) || p < 0.0) {
        throw InvalidModel(fmt::format(
            "policy: state {} ({}), action {} ({}): probability {} is {}", s, mdp.state_name(s), a,
            mdp.action_name(a), p, std::isfinite(p) ? "negative" : "not finite"));
      }
      if (p != 0.0 && !mdp.is_legal(s, a)) {
        throw InvalidModel(
            fmt::format("policy: state {} ({}), action {} ({}) is not legal but has probability {}",
                        s, mdp.state_name(s), a, mdp.action_name(a), p));
      }
      total += p;
    }
    if (!(std::abs(total - 1.0) <= 1e-9)) {
      throw InvalidModel(fmt::format(
          "policy: state {} ({}): probabilities sum to {:.12g}, expected 1 (within 1e-9)", s,
          mdp.state_name(s), total));
    }
  }
}

Action TabularPolicy::sample(State s, Rng& rng) const {
  if (s < 0 || s >= num_states()) {
    throw InvalidModel(
        fmt::format("policy sample: state {} is out of range [0, {})", s, num_states()));
  }
  // Inverse CDF: the first action whose cumulative probability exceeds u.
  const double u = uniform01(rng);
  double cumulative = 0.0;
  Action last_positive = -1;
  for (Action a = 0; a < num_actions(); ++a) {
    const double p = probs_(s, a);
    if (p <= 0.0) continue;
    cumulative += p;
    last_positive = a;
    if (u < cumulative) return a;
  }
  // Rounding left u just above the total: the last action with positive probability.
  if (last_positive < 0) {
    throw InvalidModel(
        fmt::format("policy sample: state {} has no action with positive probability", s));
  }
  return last_positive;
}

SparseMatrix transition_matrix(const FiniteMdp& mdp, const TabularPolicy& policy) {
  policy.validate(mdp);
  // P^π(s, s') = Σ_a π(a|s) Σ_{r} p(s', r | s, a)   (S&B eq. 3.4 averaged over π)
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(mdp.num_outcomes()));
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      const double pi = policy.prob(s, mdp.pair_action(k));
      if (pi == 0.0) continue;
      for (const Outcome& o : mdp.pair_outcomes(k)) {
        if (o.terminal) continue;  // v(terminal) = 0: the row keeps only the non-terminal mass
        triplets.emplace_back(s, o.next, pi * o.prob);
      }
    }
  }
  SparseMatrix p(mdp.num_states(), mdp.num_states());
  p.setFromTriplets(triplets.begin(), triplets.end());  // duplicates (same s, s') are summed
  return p;
}

Eigen::VectorXd expected_rewards(const FiniteMdp& mdp, const TabularPolicy& policy) {
  policy.validate(mdp);
  // r^π(s) = Σ_a π(a|s) r(s, a)
  Eigen::VectorXd r = Eigen::VectorXd::Zero(mdp.num_states());
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      r[s] += policy.prob(s, mdp.pair_action(k)) * mdp.pair_reward(k);
    }
  }
  return r;
}

}  // namespace rl::mdp
