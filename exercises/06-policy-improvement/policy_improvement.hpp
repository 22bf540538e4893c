// Exercise 06: greedy policy improvement with ties (Sutton & Barto §4.2–4.3, eq. 4.9,
// Figure 4.1's right column).
#pragma once

#include <vector>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::exercises {

// The greedy actions of every state with respect to v, ties kept:
//   q(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v(s')                  (eq. 4.6; v(s') counts as 0 for a
//                                                               terminal s')
//   greedy(s) = { a legal in s : q(s,a) ≥ max_b q(s,b) − tolerance · max(1, |max_b q(s,b)|) }
// so the tolerance is absolute while |max_b q(s,b)| ≤ 1 and relative above; tolerance ≥ 0, and
// with 0 only exact ties are kept. Returns one vector per state (mdp.num_states() of them), each
// with the greedy actions of its state in increasing order (the order of mdp.legal_actions(s));
// the vector of a terminal state is empty. The improved policy π' of §4.2 spreads its
// probability uniformly over these actions.
std::vector<std::vector<Action>> greedy_actions(const mdp::FiniteMdp& mdp, const mdp::Values& v,
                                                double gamma, double tolerance);

}  // namespace rl::exercises
