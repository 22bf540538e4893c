// Exercise 11, solved the way the toolkit does it: rl::tabular::QLearning::update
// (tabular/q_learning.hpp) bootstraps on max_a Q(S′,a) over the legal actions
// (rl::tabular::max_value, tabular/td_common.hpp) and hands it to rl::tabular::td_backup, which
// moves Q(S,A) towards R + γ·max, or towards R alone after a terminal S′.
#include "exercises/11-q-learning/q_learning_update.hpp"

#include "tabular/td_common.hpp"

namespace rl::exercises {

double q_learning_update(mdp::ActionValues& q, const mdp::Transition& t,
                         std::span<const Action> next_actions, double alpha, double gamma) {
  // max_a Q(S′,a): the value of the greedy action in S′   (eq. 6.8)
  const tabular::Bootstrap next = {
      tabular::Target::Max, t.terminated ? 0.0 : tabular::max_value(next_actions, [&](Action a) {
        return q(t.next, a);
      })};
  tabular::StepSizes step(alpha, static_cast<int>(q.rows()), static_cast<int>(q.cols()));
  return tabular::td_backup(q, step, t, gamma, next).new_value;
}

}  // namespace rl::exercises
