// Behaviour cloning (Pomerleau 1991, "Efficient Training of Artificial Neural Networks for
// Autonomous Navigation"; here in its tabular form): copy the expert's action frequencies,
//
//   π_BC(a|s) = (n(s,a) + c) / (n(s) + c·|A(s)|)     n: the demonstrations' counts, c ≥ 0
//
// and where the demonstrations never act (n(s) = 0 and c = 0) fall back to the uniform policy
// over the legal actions of s. No model and no reward are used, so nothing carries over to
// states the expert did not visit: there the clone is a random walk (compare
// tabular/maxent_irl.hpp, whose reward generalises through the features).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"
#include "tabular/irl_problem.hpp"

namespace rl::tabular {

struct BehaviourCloningOptions {
  double pseudo_count = 0.0;  // c, added to every legal action's count (Laplace), [0, 1e9]
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const BehaviourCloningOptions& options);

struct BehaviourCloning {
  mdp::TabularPolicy policy{0, 0};  // π_BC
  Eigen::MatrixXd counts;           // n(s, a), S × A
  std::vector<bool> acted;          // n(s) > 0: some demonstration chose an action in s
  int acted_states = 0;             // how many states that is
};

// Counts the (state, action) pairs of every demonstration. Throws as validate_demonstrations.
BehaviourCloning behaviour_cloning(const mdp::FiniteMdp& mdp, std::span<const Demonstration> demos,
                                   const BehaviourCloningOptions& options = {});

}  // namespace rl::tabular
