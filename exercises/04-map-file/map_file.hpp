// Exercise 04: a gridworld map file for a classic problem (the toolkit's format:
// docs/map-format.md, parsed by mdp/gridworld_map.hpp).
#pragma once

#include <string>

namespace rl::exercises {

// The text of a map file, in the toolkit's gridworld format, for the 4×3 world of Russell &
// Norvig, Artificial Intelligence: A Modern Approach (3rd ed.), Figure 17.1:
//   4 columns × 3 rows; a wall in the second column of the middle row; the start in the bottom
//   left corner; two terminal cells in the right column: +1 at the top, −1 in the middle row.
//   Each action (up, down, left, right) goes the intended way with probability 0.8 and at right
//   angles to it with 0.1 each; a move into the wall or off the grid leaves the agent in place.
//   Every move earns −0.04, except a move into a terminal cell, which earns its +1 or −1.
//   No discount (γ = 1).
// The checks parse the text with rl::mdp::parse_gridworld_map, so it must be a valid map.
std::string russell_norvig_4x3_map();

}  // namespace rl::exercises
