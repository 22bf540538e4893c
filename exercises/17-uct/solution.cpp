// Exercise 17, solved the way the toolkit does it: rl::planning::uct_score and select_uct
// (planning/mcts_tree.hpp) for the selection, and the backup loop of Mcts::iterate
// (planning/mcts.hpp), which adds the value for player 0 to player 0's edges and subtracts it on
// player 1's.
#include <limits>

#include "exercises/17-uct/uct.hpp"
#include "planning/mcts_tree.hpp"

namespace rl::exercises {

double ucb1_score(double value_sum, int visits, int parent_visits, double c) {
  return planning::uct_score(value_sum, visits, parent_visits, c);
}

int uct_select(const std::vector<UctEdge>& children, int parent_visits, double c) {
  int best = -1;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(children.size()); ++i) {
    const UctEdge& child = children[static_cast<std::size_t>(i)];
    const double score = planning::uct_score(child.value_sum, child.visits, parent_visits, c);
    if (score > best_score) {  // the first one on ties
      best_score = score;
      best = i;
    }
  }
  return best;
}

void uct_backup(std::vector<UctEdge>& path, double leaf_value) {
  if (path.empty()) return;
  // The value for player 0, as Mcts::iterate keeps it.
  const double value0 = path[0].player == 0 ? leaf_value : -leaf_value;
  for (UctEdge& edge : path) {
    edge.visits += 1;
    edge.value_sum += edge.player == 0 ? value0 : -value0;
  }
}

}  // namespace rl::exercises
