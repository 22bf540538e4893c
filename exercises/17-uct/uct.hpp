// Exercise 17: UCT's selection and backup (Kocsis & Szepesvári 2006; the course lecture on
// Monte Carlo tree search), the two steps of the toolkit's MCTS that use the statistics.
#pragma once

#include <vector>

#include "core/types.hpp"

namespace rl::exercises {

// One edge (s, a) of the search tree, as the toolkit's MctsNode holds it (planning/mcts_tree.hpp):
// the move, the player who made it, its visit count N(s, a) and its total value W(s, a), counted
// for that player (+1 for each rollout they won, −1 for each lost, 0 for a draw).
struct UctEdge {
  Action action = -1;
  int player = 0;
  int visits = 0;          // N(s, a)
  double value_sum = 0.0;  // W(s, a)
};

// UCB1 applied to trees (UCT):
//   UCT(s, a) = W(s, a) / N(s, a) + c · sqrt( ln N(s) / N(s, a) )
// with N(s) = `parent_visits`; +∞ for an unvisited edge (N(s, a) = 0), which must be tried first.
double ucb1_score(double value_sum, int visits, int parent_visits, double c);

// Selection at a node visited `parent_visits` times: the index (0 .. size − 1) of the child with
// the highest UCT score; the first of them on ties (so the first unvisited child, if any). W
// counts for the player who moved into each child, who is the player to move at the node: the
// node simply takes the largest score.
int uct_select(const std::vector<UctEdge>& children, int parent_visits, double c);

// Backup of one iteration's result along its path: path[0] is the edge into the new leaf,
// path.back() the root (whose `player` is the one who moved into the root position), each edge
// the parent of the one before. `leaf_value` is the result for path[0].player: +1 won, −1 lost,
// 0 drawn (or a rollout average). Every edge gets N ← N + 1 and W ← W + the result for the
// player who made it: + leaf_value for path[0].player, − leaf_value for the other player (the
// sign flips at each level, as the players alternate).
void uct_backup(std::vector<UctEdge>& path, double leaf_value);

}  // namespace rl::exercises
