// Exercise 05: write the two functions of policy_evaluation.hpp. README.md says what they do;
// `exercise check 05` tells you how far you are.
#include "exercises/05-policy-evaluation/policy_evaluation.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double expected_backup(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                       const mdp::Values& v, double gamma, State s) {
  // TODO: eq. 4.5 for the one state s. Replace the line below by v_{k+1}(s).
  RL_EXERCISE_TODO("05-policy-evaluation", "expected_backup", mdp, pi, v, gamma, s);
}

EvaluationRun iterative_evaluation(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& pi,
                                   double gamma, double theta, int max_sweeps) {
  // TODO: sweep expected_backup over every state from v_0 = 0 until max |Δ| < theta.
  RL_EXERCISE_TODO("05-policy-evaluation", "iterative_evaluation", mdp, pi, gamma, theta,
                   max_sweeps);
}

}  // namespace rl::exercises
