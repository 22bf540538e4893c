// Exercise 06, solved the way the toolkit does it: rl::tabular::improve_policy
// (tabular/policy_improvement.cpp), that is action_values (eq. 4.6) and greedy_policy (the
// greedy actions within the tie tolerance).
#include "exercises/06-policy-improvement/policy_improvement.hpp"

#include "tabular/policy_improvement.hpp"

namespace rl::exercises {

std::vector<std::vector<Action>> greedy_actions(const mdp::FiniteMdp& mdp, const mdp::Values& v,
                                                double gamma, double tolerance) {
  const tabular::GreedyPolicy greedy = tabular::improve_policy(mdp, v, gamma, tolerance);
  std::vector<std::vector<Action>> sets(static_cast<std::size_t>(mdp.num_states()));
  for (State s = 0; s < mdp.num_states(); ++s) {
    sets[static_cast<std::size_t>(s)].assign(greedy.actions[s].begin(), greedy.actions[s].end());
  }
  return sets;
}

}  // namespace rl::exercises
