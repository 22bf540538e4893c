// Exercise 04, solved: the 4×3 world written in the toolkit's map format (docs/map-format.md),
// the way the textbook maps of maps/*.txt are written (maps/frozen_lake_4x4.txt has the same
// `slip` and terminal rewards).
#include "exercises/04-map-file/map_file.hpp"

namespace rl::exercises {

std::string russell_norvig_4x3_map() {
  return R"(; Russell & Norvig, AIMA (3rd ed.), Figure 17.1: the 4x3 world.
; The intended move with probability 0.8, each right angle with 0.1 (slip 0.2 = 0.1 + 0.1).
; A move into the wall or off the grid stays put. -0.04 a move; entering G gives +1, H gives -1.
name 4x3 world (AIMA Fig 17.1)
gamma 1
step_reward -0.04   ; also the default of off_grid_reward and wall_reward
goal_reward 1
hole_reward -1
slip 0.2
grid
...G
.#.H
S...
)";
}

}  // namespace rl::exercises
