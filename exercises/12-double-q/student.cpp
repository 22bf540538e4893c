// Exercise 12: write double_q_update (double_q_update.hpp). README.md says what it does;
// `exercise check 12` tells you how far you are.
#include "exercises/12-double-q/double_q_update.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

int double_q_update(mdp::ActionValues& q1, mdp::ActionValues& q2, const mdp::Transition& t,
                    std::span<const Action> next_actions, double alpha, double gamma, Rng& rng) {
  // TODO: flip the coin, then eq. 6.10 on the table it chose. Return 1 or 2.
  RL_EXERCISE_TODO("12-double-q", "double_q_update", q1, q2, t, next_actions, alpha, gamma, rng);
}

}  // namespace rl::exercises
