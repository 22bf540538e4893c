// Exercise 22: this Expected SARSA update has one bug. README.md says what the function should
// do; `exercise check 22` runs the checks that catch it.
#include <cmath>

#include "exercises/22-find-the-bug/expected_sarsa_update.hpp"

namespace rl::exercises {

double expected_sarsa_update(mdp::ActionValues& q, const mdp::Transition& t, double alpha,
                             double gamma, double epsilon) {
  const int num_actions = static_cast<int>(q.cols());

  // The greedy actions of S′: the largest Q(S′,a), and how many actions share it.
  double best = q(t.next, 0);
  for (Action a = 1; a < num_actions; ++a) {
    if (q(t.next, a) > best) best = q(t.next, a);
  }
  int greedy = 0;
  for (Action a = 0; a < num_actions; ++a) {
    if (q(t.next, a) == best) ++greedy;
  }

  // Σ_a π(a|S′) Q(S′,a) for the ε-greedy π: ε/|A| for every action, and the greedy actions
  // share the remaining 1 − ε.
  double expected = 0.0;
  for (Action a = 0; a < num_actions; ++a) {
    double pi = epsilon / num_actions;
    if (q(t.next, a) == best) pi += (1.0 - epsilon) / greedy;
    expected += pi * q(t.next, a);
  }

  // Q(S,A) ← Q(S,A) + α [ R + γ Σ_a π(a|S′) Q(S′,a) − Q(S,A) ]   (eq. 6.9)
  const double target = t.reward + gamma * expected;
  const double old = q(t.state, t.action);
  q(t.state, t.action) = old + alpha * (target - old);
  return q(t.state, t.action);
}

}  // namespace rl::exercises
