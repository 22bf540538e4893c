// What lesson-minimax computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/search.hpp"
#include "planning/tic_tac_toe.hpp"

namespace rl::cli {
class Output;
}  // namespace rl::cli

namespace rl::lessons {

// ---------------------------------------------------------------------------------------------
// Tic-tac-toe solved from the empty board

// One alpha-beta search of the comparison, by its options.
struct AlphaBetaVariant {
  std::string name;  // "alpha-beta + TT"
  planning::AlphaBetaOptions options;
};

struct TicTacToeSettings {
  std::vector<AlphaBetaVariant> alpha_beta = {
      {"alpha-beta", {.transposition_table = false, .tt_log2_size = 14, .move_ordering = false}},
      {"alpha-beta + ordering", {.transposition_table = false, .tt_log2_size = 14}},
      {"alpha-beta + TT", {.tt_log2_size = 14, .move_ordering = false}},
      {"alpha-beta + TT + ordering", {.tt_log2_size = 14}},
      {"... + iterative deepening", {.tt_log2_size = 14, .iterative_deepening = true}},
  };
};

// One search of the whole game from the empty board.
struct SolvedBy {
  std::string name;               // "minimax", "negamax", or the alpha-beta variant's name
  planning::SearchResult result;  // value, principal variation, nodes, cut-offs, TT hits, time
  long long tt_entries = 0;       // positions held by the transposition table at the end
};

struct TicTacToeSolution {
  // X's moves after X 0, O 1 (O took an edge next to X's corner: a weak reply).
  std::vector<Action> weak_opening = {0, 1};
  std::vector<planning::ActionValue> first_moves;  // every first move's minimax value, for X
  std::vector<planning::ActionValue> replies;      // X's moves after weak_opening, for X
  // minimax first, then negamax, then the alpha-beta variants in the order of the settings.
  std::vector<SolvedBy> searches;
};

// Solves tic-tac-toe from the empty board by minimax, negamax and each alpha-beta variant.
TicTacToeSolution solve_tic_tac_toe(const TicTacToeSettings& settings = {});

// The lesson's first section: the value of the empty board, the values of X's first moves and of
// its replies after weak_opening on two boards, and the table of nodes visited by each search
// (its "% of minimax" column relative to searches.front()).
void print_tic_tac_toe(cli::Output& out, const TicTacToeSolution& solution);

// ---------------------------------------------------------------------------------------------
// The principal variation as boards

struct PvMove {
  int player = 0;  // 0: X, 1: O
  Action action = -1;
  planning::TicTacToe::State after;  // the board once the move is made
};

// Plays `line` from the empty board, one board per move.
std::vector<PvMove> principal_variation_boards(const std::vector<Action>& line);

// ---------------------------------------------------------------------------------------------
// The game trees, ply by ply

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

// ---------------------------------------------------------------------------------------------
// The lectures' game-tree complexity ladder

struct ComplexityRow {
  std::string game;
  double state_space_log10 = 0.0;  // log10 of the number of positions
  double game_tree_log10 = 0.0;    // log10 of the number of games (leaves of the tree)
  std::string source;              // counted here, or where the number comes from
};

struct Yardstick {
  std::string label;  // a game, or one of the lectures' large numbers
  double log10 = 0.0;
};

struct ComplexityLadder {
  std::vector<ComplexityRow> games;  // tic-tac-toe (counted), Connect Four, chess, Go
  std::vector<Yardstick> bars;       // the game trees among the yardsticks, smallest first
};

// The ladder, tic-tac-toe's rung from its counted tree.
ComplexityLadder complexity_ladder(const GameTreeSize& tic_tac_toe);

// ---------------------------------------------------------------------------------------------
// Depth-limited minimax with Monte Carlo rollout leaves

struct DepthLimitedSettings {
  // X 0, O 4, X 8: X holds two opposite corners, O the centre, O to move (a corner loses).
  std::vector<Action> opening = {0, 4, 8};
  int max_depth = 3;       // depths 1 .. max_depth, at most the plies left in the game
  int rollouts = 40;       // random playouts per leaf
  std::uint64_t seed = 1;  // depth d draws its rollouts from make_rng(seed, d)
};

struct DepthLimitedRow {
  int depth = 0;
  planning::SearchResult result;  // the choice, its estimate and every root move's, nodes, leaves
  double exact_value_of_choice = 0.0;  // the exact value of the move it chose, for the mover
  long long rollouts = 0;              // leaves x rollouts per leaf
};

struct DepthLimitedSearch {
  planning::TicTacToe::State position;  // after the opening
  planning::SearchResult exact;         // full minimax: every move's exact value
  std::vector<DepthLimitedRow> depths;  // depth 1 .. max_depth
};

DepthLimitedSearch depth_limited_search(const DepthLimitedSettings& settings);

// ---------------------------------------------------------------------------------------------
// Small Connect Four boards, solved

struct ConnectFourSettings {
  std::vector<std::pair<int, int>> boards = {{4, 4}, {5, 4}, {4, 5}};  // rows x cols
  std::pair<int, int> first_moves_board = {4, 4};  // the board whose first columns are valued
};

struct SolvedBoard {
  int rows = 0;
  int cols = 0;
  planning::SearchResult result;  // value for the first player, nodes, cut-offs, TT hits, time
};

struct ConnectFourSolution {
  std::vector<SolvedBoard> boards;
  std::pair<int, int> first_moves_board;           // rows x cols
  std::vector<planning::ActionValue> first_moves;  // each first column, for the first player
};

// Alpha-beta with a transposition table and centre-first ordering, to the end of the game.
ConnectFourSolution solve_connect_four(const ConnectFourSettings& settings = {});

}  // namespace rl::lessons
