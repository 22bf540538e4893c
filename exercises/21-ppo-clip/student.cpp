// Exercise 21: write the two functions of ppo_clip.hpp. README.md says what they do;
// `exercise check 21` tells you how far you are.
#include "exercises/21-ppo-clip/ppo_clip.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double ppo_clipped_objective(double ratio, double advantage, double epsilon) {
  // TODO: eq. 7 for one sample: min(r A, clip(r, 1 − ε, 1 + ε) A).
  RL_EXERCISE_TODO("21-ppo-clip", "ppo_clipped_objective", ratio, advantage, epsilon);
}

double ppo_clipped_objective_gradient(double ratio, double advantage, double epsilon) {
  // TODO: ∂L/∂ log π = r ∂L/∂r; ∂L/∂r is A or 0, depending on which term is the minimum.
  RL_EXERCISE_TODO("21-ppo-clip", "ppo_clipped_objective_gradient", ratio, advantage, epsilon);
}

}  // namespace rl::exercises
