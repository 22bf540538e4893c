// Exercise 04: write the map of map_file.hpp. README.md says what it must hold;
// `exercise check 04` tells you how far you are.
#include "exercises/04-map-file/map_file.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

std::string russell_norvig_4x3_map() {
  // TODO: return the map text, e.g. as a raw string literal:
  //   return R"(name ...
  //   grid
  //   ...
  //   )";
  RL_EXERCISE_TODO("04-map-file", "russell_norvig_4x3_map");
}

}  // namespace rl::exercises
