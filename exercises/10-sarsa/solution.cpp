// Exercise 10, solved the way the toolkit does it: rl::tabular::Sarsa::update
// (tabular/sarsa.hpp) bootstraps on Q(S′,A′) and hands it to rl::tabular::td_backup
// (tabular/td_common.hpp), which moves Q(S,A) towards R + γ·Q(S′,A′), or towards R alone after a
// terminal S′.
#include "exercises/10-sarsa/sarsa_update.hpp"

#include "tabular/td_common.hpp"

namespace rl::exercises {

double sarsa_update(mdp::ActionValues& q, const mdp::Transition& t, Action next_action,
                    double alpha, double gamma) {
  // Q(S′,A′): the value of the action that will be taken in S′   (eq. 6.7)
  const tabular::Bootstrap next = {tabular::Target::Sarsa,
                                   t.terminated ? 0.0 : q(t.next, next_action), next_action};
  tabular::StepSizes step(alpha, static_cast<int>(q.rows()), static_cast<int>(q.cols()));
  return tabular::td_backup(q, step, t, gamma, next).new_value;
}

}  // namespace rl::exercises
