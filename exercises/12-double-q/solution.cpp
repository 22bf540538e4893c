// Exercise 12, solved the way the toolkit does it: rl::tabular::DoubleQLearning::update
// (tabular/double_q_learning.hpp), the coin, the arg-max of one table (ties at random,
// rl::tabular::greedy_action from tabular/td_common.hpp) and its value in the other.
#include "exercises/12-double-q/double_q_update.hpp"

#include "tabular/td_common.hpp"

namespace rl::exercises {

int double_q_update(mdp::ActionValues& q1, mdp::ActionValues& q2, const mdp::Transition& t,
                    std::span<const Action> next_actions, double alpha, double gamma, Rng& rng) {
  // The coin: which table learns from this transition.
  const bool first = uniform01(rng) < 0.5;
  mdp::ActionValues& learner = first ? q1 : q2;       // picks the action and is updated
  const mdp::ActionValues& critic = first ? q2 : q1;  // values the picked action
  double bootstrap = 0.0;
  if (!t.terminated) {
    // A* = argmax_a Q_learner(S′,a) (ties at random), valued by the other table.
    const Action best = tabular::greedy_action(
        next_actions, [&](Action a) { return learner(t.next, a); }, rng);
    bootstrap = best == tabular::kNoAction ? 0.0 : critic(t.next, best);
  }
  const double target = t.reward + (t.terminated ? 0.0 : gamma) * bootstrap;
  const double old = learner(t.state, t.action);
  learner(t.state, t.action) = old + alpha * (target - old);  // eq. 6.10
  return first ? 1 : 2;
}

}  // namespace rl::exercises
