// Exercise 06: write the function of policy_improvement.hpp. README.md says what it does;
// `exercise check 06` tells you how far you are.
#include "exercises/06-policy-improvement/policy_improvement.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

std::vector<std::vector<Action>> greedy_actions(const mdp::FiniteMdp& mdp, const mdp::Values& v,
                                                double gamma, double tolerance) {
  // TODO: q(s,a) for the legal actions of each state (eq. 4.6), then every action whose q is
  // within the tolerance of the best one. Replace the line below by the sets.
  RL_EXERCISE_TODO("06-policy-improvement", "greedy_actions", mdp, v, gamma, tolerance);
}

}  // namespace rl::exercises
