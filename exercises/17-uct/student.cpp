// Exercise 17: write the three functions of uct.hpp. README.md says what they do;
// `exercise check 17` tells you how far you are.
#include "exercises/17-uct/uct.hpp"

#include "exercises/support/exercise.hpp"

namespace rl::exercises {

double ucb1_score(double value_sum, int visits, int parent_visits, double c) {
  // TODO: Q + c·sqrt(ln N(s) / N(s,a)), and +infinity for an unvisited edge.
  RL_EXERCISE_TODO("17-uct", "ucb1_score", value_sum, visits, parent_visits, c);
}

int uct_select(const std::vector<UctEdge>& children, int parent_visits, double c) {
  // TODO: the index of the child with the highest score (the first on ties).
  RL_EXERCISE_TODO("17-uct", "uct_select", children, parent_visits, c);
}

void uct_backup(std::vector<UctEdge>& path, double leaf_value) {
  // TODO: N + 1 on every edge of the path, W + the result for the player who made the edge.
  RL_EXERCISE_TODO("17-uct", "uct_backup", path, leaf_value);
}

}  // namespace rl::exercises
