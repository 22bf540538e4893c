// The student's greedy actions as the toolkit's ActionSets (tabular/dp_types.hpp), so that the
// lesson's arrow grids draw them. Nothing to edit here.
#pragma once

#include <vector>

#include "core/types.hpp"
#include "tabular/dp_types.hpp"

namespace rl::exercises {

inline tabular::ActionSets to_action_sets(const std::vector<std::vector<Action>>& sets) {
  tabular::ActionSets out;
  out.clear();
  for (const std::vector<Action>& actions : sets) {
    for (Action a : actions) out.push(a);
    out.close_state();
  }
  return out;
}

}  // namespace rl::exercises
