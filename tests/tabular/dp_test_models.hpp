// Small models and reference solutions shared by the dynamic-programming tests.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "core/rng.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::tabular::testing {

// The book's tables, row by row (PROBLEMS.md).
inline const std::vector<double> kGridworld41RandomValues = {0,   -14, -20, -22, -14, -18, -20, -20,
                                                             -20, -20, -18, -14, -22, -20, -14, 0};
inline const std::vector<double> kGridworld35RandomValues = {
    3.3090,  8.7893,  4.4276,  5.3224,  1.4922,  1.5216,  2.9923,  2.2501,  1.9076,
    0.5474,  0.0508,  0.7382,  0.6731,  0.3582,  -0.4031, -0.9736, -0.4355, -0.3549,
    -0.5856, -1.1831, -1.8577, -1.3452, -1.2293, -1.4229, -1.9752};

// A two-state chain with hand-computable values:
//   state 0, action 0 "stay": reward 1, stays in 0;  action 1 "go": reward 2, goes to 1 (terminal)
//   state 1: terminal.
inline mdp::FiniteMdp two_state_model() {
  mdp::MdpBuilder b(2, 2);
  b.set_action_name(0, "stay").set_action_name(1, "go");
  b.add_transition(0, 0, 1.0, 0, 1.0);
  b.add_transition(0, 1, 1.0, 1, 2.0);
  b.set_terminal(1).set_start(0);
  return b.build();
}

// A random stochastic MDP built here (independent of the catalogue's generator): `states`
// states, every action legal, 1..3 successors each with random probabilities and rewards in
// [−1, 1]; the last `terminals` states are terminal.
inline mdp::FiniteMdp random_test_mdp(int states, int actions, std::uint64_t seed,
                                      int terminals = 0) {
  Rng rng = make_rng(seed);
  mdp::MdpBuilder b(states, actions);
  for (State s = states - terminals; s < states; ++s) b.set_terminal(s);
  for (State s = 0; s < states - terminals; ++s) {
    for (Action a = 0; a < actions; ++a) {
      const int branches = 1 + uniform_int(rng, 3);
      std::vector<double> w(static_cast<std::size_t>(branches));
      double total = 0.0;
      for (double& x : w) total += (x = 0.1 + uniform01(rng));
      for (int i = 0; i < branches; ++i) {
        b.add_transition(s, a, w[static_cast<std::size_t>(i)] / total, uniform_int(rng, states),
                         2.0 * uniform01(rng) - 1.0);
      }
    }
  }
  b.set_start(0);
  return b.build();
}

// A random stochastic policy over the legal actions.
inline mdp::TabularPolicy random_policy(const mdp::FiniteMdp& mdp, std::uint64_t seed) {
  Rng rng = make_rng(seed);
  mdp::TabularPolicy pi(mdp.num_states(), mdp.num_actions());
  for (State s = 0; s < mdp.num_states(); ++s) {
    double total = 0.0;
    for (Action a : mdp.legal_actions(s)) {
      const double w = uniform01(rng) + 0.05;
      pi.set(s, a, w);
      total += w;
    }
    for (Action a : mdp.legal_actions(s)) pi.set(s, a, pi.prob(s, a) / total);
  }
  return pi;
}

// v_π by a dense solve built straight from the outcomes (no code under test involved).
inline Eigen::VectorXd dense_policy_values(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                                           double gamma) {
  const int n = mdp.num_states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  for (State s = 0; s < n; ++s) {
    for (Action act : mdp.legal_actions(s)) {
      const double p_a = pi.prob(s, act);
      for (const mdp::Outcome& o : mdp.outcomes(s, act)) {
        r[s] += p_a * o.prob * o.reward;
        if (!o.terminal) a(s, o.next) -= gamma * p_a * o.prob;
      }
    }
  }
  return a.partialPivLu().solve(r);
}

// v* by brute force over every deterministic policy (for tiny models only): the best v_π in
// every state at once (an optimal deterministic policy exists, S&B §3.6).
inline Eigen::VectorXd brute_force_optimal_values(const mdp::FiniteMdp& mdp, double gamma) {
  const int n = mdp.num_states();
  std::vector<int> choice(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd best = Eigen::VectorXd::Constant(n, -1e300);
  while (true) {
    std::vector<Action> actions(static_cast<std::size_t>(n), 0);
    for (State s = 0; s < n; ++s) {
      if (!mdp.is_terminal(s))
        actions[static_cast<std::size_t>(s)] =
            mdp.legal_actions(s)[static_cast<std::size_t>(choice[static_cast<std::size_t>(s)])];
    }
    best = best.cwiseMax(
        dense_policy_values(mdp, mdp::TabularPolicy::deterministic(mdp, actions), gamma));
    State s = 0;  // next combination (odometer)
    for (; s < n; ++s) {
      const auto size = static_cast<int>(mdp.legal_actions(s).size());
      if (++choice[static_cast<std::size_t>(s)] < size) break;
      choice[static_cast<std::size_t>(s)] = 0;
    }
    if (s == n) break;
  }
  return best;
}

}  // namespace rl::tabular::testing
