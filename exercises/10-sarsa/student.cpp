// Exercise 10: write sarsa_update (sarsa_update.hpp). README.md says what it does;
// `exercise check 10` tells you how far you are.
#include "exercises/10-sarsa/sarsa_update.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double sarsa_update(mdp::ActionValues& q, const mdp::Transition& t, Action next_action,
                    double alpha, double gamma) {
  // TODO: eq. 6.7. Move q(t.state, t.action) towards the target and return its new value.
  RL_EXERCISE_TODO("10-sarsa", "sarsa_update", q, t, next_action, alpha, gamma);
}

}  // namespace rl::exercises
