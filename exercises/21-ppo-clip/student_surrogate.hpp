// The student's two functions as the clip variant's surrogate of deep::Ppo (the
// PpoOptions::clip_surrogate hook of deep/ppo.hpp). Nothing to edit here.
#pragma once

#include "deep/ppo.hpp"
#include "exercises/21-ppo-clip/ppo_clip.hpp"

namespace rl::exercises {

inline deep::PpoSurrogate student_ppo_surrogate(double ratio, double advantage, double epsilon) {
  return {.value = ppo_clipped_objective(ratio, advantage, epsilon),
          .d_log_prob = ppo_clipped_objective_gradient(ratio, advantage, epsilon)};
}

}  // namespace rl::exercises
