// Exercise 07: write the two functions of value_iteration.hpp. README.md says what they do;
// `exercise check 07` tells you how far you are.
#include "exercises/07-value-iteration/value_iteration.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double optimality_backup(const mdp::FiniteMdp& mdp, const mdp::Values& v, double gamma, State s) {
  // TODO: eq. 4.10 for the one state s. Replace the line below by v_{k+1}(s).
  RL_EXERCISE_TODO("07-value-iteration", "optimality_backup", mdp, v, gamma, s);
}

ValueIterationRun value_iteration_sweeps(const mdp::FiniteMdp& mdp, double gamma, double theta,
                                         int max_sweeps) {
  // TODO: sweep optimality_backup over every state from v_0 = 0 until max |Δ| < theta.
  RL_EXERCISE_TODO("07-value-iteration", "value_iteration_sweeps", mdp, gamma, theta, max_sweeps);
}

}  // namespace rl::exercises
