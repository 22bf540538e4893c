// How far each state is from the end of an episode.
#pragma once

#include <vector>

#include "mdp/finite_mdp.hpp"

namespace rl::mdp {

// The fewest steps from each state to a terminal state, along outcomes of positive probability
// (a breadth-first search backwards from the terminal states); −1 where none can be reached.
// In a deterministic gridworld with −1 a step this is −v*(s).
std::vector<int> steps_to_terminal(const FiniteMdp& mdp);

}  // namespace rl::mdp
