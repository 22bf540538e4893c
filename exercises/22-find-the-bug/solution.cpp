// Exercise 22, corrected: rl::tabular::ExpectedSarsa::update (tabular/expected_sarsa.hpp)
// bootstraps on rl::tabular::epsilon_greedy_expectation (tabular/td_common.hpp), the same sum
// ε · mean_a Q(S′,a) + (1 − ε) · max_a Q(S′,a), and rl::tabular::td_backup drops it when S′ is
// terminal: the target after a terminal transition is R alone.
#include "exercises/22-find-the-bug/expected_sarsa_update.hpp"

#include <numeric>
#include <span>
#include <vector>

#include "tabular/td_common.hpp"

namespace rl::exercises {

double expected_sarsa_update(mdp::ActionValues& q, const mdp::Transition& t, double alpha,
                             double gamma, double epsilon) {
  std::vector<Action> all(static_cast<std::size_t>(q.cols()));  // every action is legal
  std::iota(all.begin(), all.end(), 0);
  // Σ_a π(a|S′) Q(S′,a) under the ε-greedy π   (eq. 6.9); nothing after a terminal S′
  const tabular::Bootstrap next = {
      tabular::Target::Expected,
      t.terminated ? 0.0
                   : tabular::epsilon_greedy_expectation(std::span<const Action>(all), epsilon,
                                                         [&](Action a) { return q(t.next, a); })};
  tabular::StepSizes step(alpha, static_cast<int>(q.rows()), static_cast<int>(q.cols()));
  return tabular::td_backup(q, step, t, gamma, next).new_value;
}

}  // namespace rl::exercises
