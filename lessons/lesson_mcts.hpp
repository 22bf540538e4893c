// What lesson-mcts computes before it prints, for its tests.
//
// Every section draws from its own stream of the seed (derive_seed / make_rng), so a section's
// numbers do not depend on which sections ran before it.
#pragma once

#include <cstdint>
#include <map>
#include <numbers>
#include <vector>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "planning/mcts.hpp"
#include "planning/tic_tac_toe.hpp"
#include "planning/tournament.hpp"

namespace rl::cli {
class Output;
}  // namespace rl::cli

namespace rl::lessons {

using TicTacToeTree = planning::MctsTree<planning::TicTacToe::State>;

// The lesson's position: X took a corner (0), O the centre (4), X the opposite corner (8). O to
// move must take an edge (1, 3, 5, 7): a corner loses.
planning::TicTacToe::State mcts_lesson_position();

// The exact value of every legal move at `state` for the player to move (full minimax).
std::map<Action, double> minimax_move_values(const planning::TicTacToe::State& state);

// ---------------------------------------------------------------------------------------------
// One UCT iteration traced: selection, expansion, simulation, backup

struct TraceSettings {
  double c = std::numbers::sqrt2;  // UCT's exploration constant
  int warmup = 40;                 // iterations before the traced one
  std::uint64_t seed = 1;          // the search draws from make_rng(seed, 1)
};

struct TracedIteration {
  planning::TicTacToe::State root;
  int warmup = 0;
  planning::MctsTrace trace;               // the steps of iteration warmup + 1
  TicTacToeTree tree;                      // the tree after it
  planning::TicTacToe::State rollout_end;  // the leaf's state with the rollout's moves played
  int winner = 0;                          // of rollout_end: 0 none, 1 X, 2 O
};

// `warmup` iterations of UCT with random rollouts from mcts_lesson_position(), then one more,
// recorded step by step.
TracedIteration traced_iteration(const TraceSettings& settings);

// ---------------------------------------------------------------------------------------------
// The root's children as the iterations grow, and the tree after the last budget

struct ChildrenSettings {
  double c = std::numbers::sqrt2;
  std::vector<int> budgets = {10, 100, 1000, 10000};  // increasing: one search continued
  planning::TicTacToe::State root = mcts_lesson_position();
  std::uint64_t seed = 1;  // the search draws from make_rng(seed, 2)
};

struct ChildrenSnapshot {
  int iterations = 0;
  Action best_action = -1;                         // the most visited child
  std::vector<planning::MctsChildStats> children;  // sorted by action
};

struct ChildrenFigure {
  std::map<Action, double> minimax;  // each root move's exact value
  std::vector<ChildrenSnapshot> snapshots;
  TicTacToeTree tree;  // after the last budget
};

ChildrenFigure children_figure(const ChildrenSettings& settings);

// The lesson's section on it: one table of the root's children per budget (N, W, Q, UCT, prior,
// minimax value), then the tree after the last budget to `tree_depth`.
void print_children_figure(cli::Output& out, const ChildrenFigure& figure, int tree_depth);

// ---------------------------------------------------------------------------------------------
// How often independent searches pick a minimax-optimal move, against the budget

struct ConvergenceSettings {
  double c = std::numbers::sqrt2;
  std::vector<int> budgets = {10, 30, 100, 300, 1000, 3000, 10000};
  int seeds = 20;  // searches per budget; search k of budget n draws from make_rng(seed, 1000n+k)
  planning::TicTacToe::State root = mcts_lesson_position();
  std::uint64_t seed = 1;
};

struct ConvergenceRow {
  int iterations = 0;
  std::vector<Action> choices;  // each search's move
  int right = 0;                // searches whose move has the best minimax value
  double mean_q = 0.0;          // Q of the chosen move, mean over the searches
};

struct ConvergenceFigure {
  std::map<Action, double> minimax;
  std::vector<ConvergenceRow> rows;  // one per budget
};

ConvergenceFigure convergence_figure(const ConvergenceSettings& settings);

// ---------------------------------------------------------------------------------------------
// AlphaZero's PUCT with priors proportional to the lines through each cell

struct PuctSettings {
  int iterations = 2000;
  planning::TicTacToe::State root{};  // the empty board
  std::uint64_t seed = 1;             // the search draws from make_rng(seed, 3)
};

struct PuctFigure {
  planning::MctsResult result;    // its children in the order of the legal moves
  double exploration_rate = 0.0;  // C(s) at the root after the search
};

// PUCT (c_base 19652, c_init 1.25) with priors P(s, a) ∝ the number of winning lines through
// cell a (corners 3, edges 2, centre 4) and a random rollout as the value.
PuctFigure puct_figure(const PuctSettings& settings);

// ---------------------------------------------------------------------------------------------
// MCTS planning through a simulator of a finite MDP (a gridworld)

struct GridPlanSettings {
  double gamma = 1.0;
  double c = 10.0;  // in the units of the returns
  int iterations = 1000;
  int max_depth = 60;      // tree and rollout steps below the root
  State start = -1;        // where acting starts (-1: the last state of the start distribution)
  std::uint64_t seed = 1;  // the planning draws from make_rng(seed, stream)
  std::uint64_t stream = 4;
};

struct GridPlan {
  std::vector<Action> first_action;  // planned in each state (-1 for terminal states)
  int states = 0;                    // non-terminal states planned
  int optimal = 0;                   // of those, the first action is on a shortest path
  State start = 0;                   // where acting started
  int steps_from_start = 0;          // acting by planning at every step, start to terminal
};

// Plans the first action in every state with one search each, then acts from the start by
// planning again at every step (at most 200 steps).
GridPlan plan_grid(const mdp::FiniteMdp& mdp, const GridPlanSettings& settings);

struct GridworldFigure {
  int iterations = 0;
  GridPlan small;  // S&B Example 4.1, γ = 1, c = 10
  GridPlan maze;   // the Dyna maze of Example 8.1, γ = 0.95, c = 0.5
};

GridworldFigure gridworld_figure(int iterations, std::uint64_t seed);

// ---------------------------------------------------------------------------------------------
// Tournaments

struct TicTacToeTournamentSettings {
  double c = std::numbers::sqrt2;
  int games = 20;  // per pairing, the first move alternating
  int strong_iterations = 1000;
  int weak_iterations = 100;
  std::uint64_t seed = 1;  // pairing k plays from derive_seed(seed, 5) + k
};

// mcts strong vs random, weak vs random, strong vs alpha-beta (full depth, perfect), weak vs
// strong, alpha-beta vs random; results from the first-named player's side.
std::vector<planning::MatchResult> tic_tac_toe_tournament(
    const TicTacToeTournamentSettings& settings);

struct ConnectFourTournamentSettings {
  int games = 10;
  int strong_iterations = 2000;
  int weak_iterations = 200;
  int alpha_beta_depth = 4;  // with the window-counting heuristic at the leaves
  std::uint64_t seed = 1;    // pairing k plays from derive_seed(seed, 5) + 5 + k
};

// mcts strong vs random, strong vs alpha-beta, weak vs strong, alpha-beta vs random.
std::vector<planning::MatchResult> connect_four_tournament(
    const ConnectFourTournamentSettings& settings);

}  // namespace rl::lessons
