// Exercise 21, solved the way the toolkit does it: rl::deep::ppo_clip_objective and
// rl::deep::ppo_clip_objective_gradient (deep/ppo.cpp), the latter times r as in
// rl::deep::Ppo::loss_and_gradients.
#include "deep/ppo.hpp"
#include "exercises/21-ppo-clip/ppo_clip.hpp"

namespace rl::exercises {

double ppo_clipped_objective(double ratio, double advantage, double epsilon) {
  return deep::ppo_clip_objective(ratio, advantage, epsilon);  // eq. 7
}

double ppo_clipped_objective_gradient(double ratio, double advantage, double epsilon) {
  // ∂L/∂ log π = ∂L/∂r · ∂r/∂ log π = ∂L/∂r · r
  return deep::ppo_clip_objective_gradient(ratio, advantage, epsilon) * ratio;
}

}  // namespace rl::exercises
