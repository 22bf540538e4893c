// What lesson-minimax computes before it prints, for its tests.
#pragma once

#include <string>
#include <vector>

namespace rl::lessons {

// The game tree of a two-player game, counted ply by ply by brute force.
struct PlyCount {
  int ply = 0;
  long long nodes = 0;       // paths of `ply` moves from the empty board (the tree's nodes)
  long long positions = 0;   // distinct positions first reached at this ply (breadth first)
  long long games = 0;       // paths that end the game at this ply (terminal outcomes)
  long long first_wins = 0;  // of those, won by the player who moved first (X, or red)
  long long second_wins = 0;
  long long draws = 0;
};

struct GameTreeSize {
  std::string game;
  int max_ply = 0;              // counted to this ply (the whole game when complete)
  bool complete = false;        // every game ends within max_ply
  std::vector<PlyCount> plies;  // plies[d] for d = 0 (the empty board) .. max_ply
  long long total_nodes = 0;    // the sum over plies, the root included
  long long total_positions = 0;
  long long total_games = 0;
  long long first_wins = 0;
  long long second_wins = 0;
  long long draws = 0;
  double seconds = 0.0;  // wall time of the enumeration
};

// Tic-tac-toe, the whole tree (9 plies).
GameTreeSize tic_tac_toe_tree_size();
// Connect Four on the standard 7 x 6 board, the first `max_ply` plies.
GameTreeSize connect_four_tree_size(int max_ply);

}  // namespace rl::lessons
