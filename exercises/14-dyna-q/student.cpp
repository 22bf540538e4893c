// Exercise 14: write the function of dyna_q.hpp. README.md says what it does;
// `exercise check 14` tells you how far you are.
#include "exercises/14-dyna-q/dyna_q.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

void dyna_q_planning(tabular::ActionValues& q, const tabular::DeterministicModel& model,
                     const tabular::LegalActions& legal, int n, double alpha, double gamma,
                     Rng& rng) {
  // TODO: step (f), n times: a random observed state, a random action tried in it, the model's
  // R and S′, and a Q-learning update of Q(S,A).
  RL_EXERCISE_TODO("14-dyna-q", "dyna_q_planning", q, model, legal, n, alpha, gamma, rng);
}

}  // namespace rl::exercises
