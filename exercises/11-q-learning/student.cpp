// Exercise 11: write q_learning_update (q_learning_update.hpp). README.md says what it does;
// `exercise check 11` tells you how far you are.
#include "exercises/11-q-learning/q_learning_update.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double q_learning_update(mdp::ActionValues& q, const mdp::Transition& t,
                         std::span<const Action> next_actions, double alpha, double gamma) {
  // TODO: eq. 6.8. Move q(t.state, t.action) towards the target and return its new value.
  RL_EXERCISE_TODO("11-q-learning", "q_learning_update", q, t, next_actions, alpha, gamma);
}

}  // namespace rl::exercises
