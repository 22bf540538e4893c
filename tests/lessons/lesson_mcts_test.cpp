// lesson-mcts's sections against numbers computed here: the UCT formula and the backup rule by
// hand, the game values by alpha-beta, PUCT's first iterations by hand, shortest paths by
// breadth-first search.
#include "lessons/lesson_mcts.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/reachability.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/game.hpp"

namespace rl::lessons {
namespace {

using planning::MctsChildStats;
using planning::TicTacToe;

// The moves of best alpha-beta value at `state` (full depth: the exact game values).
std::set<Action> best_moves(const TicTacToe::State& state) {
  const std::vector<planning::ActionValue> values = planning::move_values(TicTacToe{}, state);
  double best = -2.0;
  for (const planning::ActionValue& v : values) best = std::max(best, v.value);
  std::set<Action> moves;
  for (const planning::ActionValue& v : values) {
    if (v.value == best) moves.insert(v.action);
  }
  return moves;
}

int sum_of_visits(const std::vector<MctsChildStats>& children) {
  int n = 0;
  for (const MctsChildStats& c : children) n += c.visits;
  return n;
}

// ---------------------------------------------------------------------------------------------
// One iteration traced

const TracedIteration& traced() {
  static const TracedIteration t = traced_iteration({});
  return t;
}

TEST(LessonMctsTrace, SelectionTakesTheHighestUctComputedByHand) {
  const TracedIteration& t = traced();
  const double c = std::sqrt(2.0);
  ASSERT_FALSE(t.trace.selection.empty());
  EXPECT_EQ(t.trace.selection.front().node, 0);
  for (const planning::MctsTrace::Selection& step : t.trace.selection) {
    SCOPED_TRACE(step.node);
    // N(s) before this iteration: the parent's visit count the backup found there.
    const auto entry = std::find_if(t.trace.backup.begin(), t.trace.backup.end(),
                                    [&](const auto& b) { return b.node == step.node; });
    ASSERT_NE(entry, t.trace.backup.end());
    const int parent_visits = entry->visits_before;
    // Every visit of a node went on to one child, except the one that expanded it.
    EXPECT_EQ(parent_visits, sum_of_visits(step.children) + (step.node == 0 ? 0 : 1));
    if (step.node == 0) {
      EXPECT_EQ(parent_visits, t.warmup);
    }
    double best = -1e9;
    Action best_action = -1;
    for (const MctsChildStats& child : step.children) {
      ASSERT_GT(child.visits, 0);  // fully expanded: every child has been tried
      const double uct =
          child.value_sum / child.visits + c * std::sqrt(std::log(parent_visits) / child.visits);
      EXPECT_NEAR(child.score, uct, 1e-12);
      if (uct > best) {
        best = uct;
        best_action = child.action;
      }
    }
    EXPECT_EQ(t.tree[step.chosen].action, best_action);
    EXPECT_EQ(t.tree[step.chosen].parent, step.node);
  }
}

TEST(LessonMctsTrace, BackupAddsOneVisitAndTheRolloutsOutcomeOnEveryEdge) {
  const TracedIteration& t = traced();
  const TicTacToe game;
  // The rollout replayed here from the new leaf: legal moves to the end of the game.
  const int leaf = t.trace.leaf;
  EXPECT_EQ(leaf, t.trace.expanded);
  TicTacToe::State s = t.tree[leaf].state;
  for (Action a : t.trace.rollout) {
    const std::vector<Action> legal = planning::legal_actions(game, s);
    ASSERT_NE(std::find(legal.begin(), legal.end(), a), legal.end());
    s = game.apply(s, a);
  }
  ASSERT_TRUE(game.is_terminal(s));
  EXPECT_EQ(s, t.rollout_end);
  // The path from the leaf up to the root, each edge once.
  ASSERT_FALSE(t.trace.backup.empty());
  EXPECT_EQ(t.trace.backup.front().node, leaf);
  EXPECT_EQ(t.trace.backup.back().node, 0);
  EXPECT_EQ(t.trace.backup.size(), t.trace.selection.size() + 2);  // + the new leaf and the root
  for (std::size_t k = 0; k < t.trace.backup.size(); ++k) {
    const planning::MctsTrace::Backup& b = t.trace.backup[k];
    SCOPED_TRACE(b.node);
    if (k + 1 < t.trace.backup.size()) {
      EXPECT_EQ(t.tree[b.node].parent, t.trace.backup[k + 1].node);
    }
    // +1 for the winner's moves, −1 for the loser's, 0 in a draw.
    const int winner = t.winner == 0 ? -1 : t.winner - 1;
    const double outcome = winner < 0 ? 0.0 : (winner == b.player ? 1.0 : -1.0);
    EXPECT_EQ(b.delta, outcome);
    EXPECT_EQ(b.delta, game.returns(s, b.player));
    EXPECT_EQ(t.tree[b.node].visits, b.visits_before + 1);
    EXPECT_DOUBLE_EQ(t.tree[b.node].value_sum, b.value_sum_before + outcome);
  }
  EXPECT_EQ(t.tree[leaf].visits, 1);  // the new node
  EXPECT_EQ(t.tree[0].visits, t.warmup + 1);
}

// ---------------------------------------------------------------------------------------------
// The root's children and convergence

TEST(LessonMctsChildren, VisitsSumToTheIterationsAndConcentrateOnTheDrawingEdges) {
  const ChildrenFigure f = children_figure({.budgets = {10, 100, 2000}});
  // The position's exact values, by alpha-beta: the edges draw, the corners lose.
  const std::set<Action> drawing = best_moves(mcts_lesson_position());
  EXPECT_EQ(drawing, (std::set<Action>{1, 3, 5, 7}));
  for (const planning::ActionValue& v :
       planning::move_values(TicTacToe{}, mcts_lesson_position())) {
    EXPECT_EQ(f.minimax.at(v.action), v.value);
  }
  ASSERT_EQ(f.snapshots.size(), 3u);
  for (const ChildrenSnapshot& s : f.snapshots) {
    SCOPED_TRACE(s.iterations);
    EXPECT_EQ(sum_of_visits(s.children), s.iterations);  // each iteration passes one child
    EXPECT_TRUE(std::is_sorted(s.children.begin(), s.children.end(),
                               [](const auto& a, const auto& b) { return a.action < b.action; }));
  }
  const ChildrenSnapshot& last = f.snapshots.back();
  EXPECT_TRUE(drawing.contains(last.best_action));
  int on_edges = 0;
  for (const MctsChildStats& c : last.children)
    on_edges += drawing.contains(c.action) ? c.visits : 0;
  EXPECT_GT(on_edges, 0.8 * last.iterations);  // 10000 iterations in the lesson: 99%
  EXPECT_EQ(f.tree[0].visits, last.iterations);
}

TEST(LessonMctsChildren, FindsTheOnlyBlockAndTheOnlyWin) {
  // X 0, O 4, X 1: O must block at 2. X 0, O 4, X 1, O 2, X 3: O wins at 6 (X threatens it too).
  const TicTacToe game;
  const TicTacToe::State block = planning::play_sequence(game, {0, 4, 1});
  const TicTacToe::State win = planning::play_sequence(game, {0, 4, 1, 2, 3});
  EXPECT_EQ(best_moves(block), std::set<Action>{2});
  EXPECT_EQ(best_moves(win), std::set<Action>{6});
  EXPECT_EQ(children_figure({.budgets = {1000}, .root = block}).snapshots[0].best_action, 2);
  EXPECT_EQ(children_figure({.budgets = {300}, .root = win}).snapshots[0].best_action, 6);
}

TEST(LessonMctsConvergence, TheMoveChoiceReachesTheAlphaBetaAnswer) {
  // The lesson: 70% right at 10 iterations, 100% from 300 on (20 searches each).
  const ConvergenceFigure f = convergence_figure({.budgets = {10, 1000}, .seeds = 6});
  const std::set<Action> drawing = best_moves(mcts_lesson_position());
  ASSERT_EQ(f.rows.size(), 2u);
  for (const ConvergenceRow& row : f.rows) {
    ASSERT_EQ(row.choices.size(), 6u);
    const auto right = std::count_if(row.choices.begin(), row.choices.end(),
                                     [&](Action a) { return drawing.contains(a); });
    EXPECT_EQ(row.right, right);
  }
  EXPECT_EQ(f.rows[1].right, 6);
  // Q of a drawing move tends to its value 0 from above (the opponent's random rollouts err);
  // the lesson: 0.074 at 1000 iterations. Each Q averages ~250 outcomes of ±1 or 0 (standard
  // error ~0.06) and six are averaged, so the band is several standard errors wide.
  EXPECT_GT(f.rows[1].mean_q, -0.1);
  EXPECT_LT(f.rows[1].mean_q, 0.3);
}

// ---------------------------------------------------------------------------------------------
// PUCT

// The lines of three through each cell, counted here.
std::vector<int> lines_through_cells() {
  const int lines[8][3] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 3, 6},
                           {1, 4, 7}, {2, 5, 8}, {0, 4, 8}, {2, 4, 6}};
  std::vector<int> count(9, 0);
  for (const auto& line : lines) {
    for (int cell : line) ++count[static_cast<std::size_t>(cell)];
  }
  return count;
}

double exploration_rate(int parent_visits) {  // AlphaZero's C(s), c_base 19652, c_init 1.25
  return std::log((1.0 + parent_visits + 19652.0) / 19652.0) + 1.25;
}

TEST(LessonMctsPuct, ThePriorsAreTheLinesThroughEachCell) {
  const PuctFigure f = puct_figure({.iterations = 300});
  const std::vector<int> lines = lines_through_cells();
  const int total = std::accumulate(lines.begin(), lines.end(), 0);  // 24
  ASSERT_EQ(f.result.children.size(), 9u);
  for (const MctsChildStats& c : f.result.children) {
    EXPECT_DOUBLE_EQ(c.prior,
                     static_cast<double>(lines[static_cast<std::size_t>(c.action)]) / total);
  }
  EXPECT_EQ(f.result.root_visits, 300);
  EXPECT_EQ(sum_of_visits(f.result.children), 299);  // the first iteration evaluates the root
  EXPECT_DOUBLE_EQ(f.exploration_rate, exploration_rate(300));
  EXPECT_EQ(f.result.best_action, 4);  // the centre: the highest prior and a winning-ish Q
}

TEST(LessonMctsPuct, TheFirstIterationsByHand) {
  // . X X      O to move, two cells left: the centre (4 lines) loses, since X answers at 0 and
  // X . O      completes 0-1-2; the corner 0 (3 lines) draws. Priors 4/7 and 3/7; the rollouts
  // O O X      below the root have one move each, so every value is exact.
  const TicTacToe::State root = planning::play_sequence(TicTacToe{}, {1, 5, 2, 6, 3, 7, 8});
  const PuctFigure f = puct_figure({.iterations = 4, .root = root});
  const double p_centre = 4.0 / 7.0;
  const double p_corner = 3.0 / 7.0;
  // Iteration 1 evaluates the root. Iteration 2 (N = 1, both unvisited, Q = 0):
  // C(1)·P·sqrt(1)/1 prefers the centre's higher prior; its value is −1.
  EXPECT_GT(exploration_rate(1) * p_centre, exploration_rate(1) * p_corner);
  // Iteration 3 (N = 2): centre −1 + C·(4/7)·√2/2 < corner 0 + C·(3/7)·√2/1.
  const double centre3 = -1.0 + exploration_rate(2) * p_centre * std::sqrt(2.0) / 2.0;
  const double corner3 = exploration_rate(2) * p_corner * std::sqrt(2.0) / 1.0;
  EXPECT_LT(centre3, corner3);
  // Iteration 4 (N = 3): centre −1 + C·(4/7)·√3/2 < corner 0 + C·(3/7)·√3/2: the corner again.
  const double centre4 = -1.0 + exploration_rate(3) * p_centre * std::sqrt(3.0) / 2.0;
  const double corner4 = exploration_rate(3) * p_corner * std::sqrt(3.0) / 2.0;
  EXPECT_LT(centre4, corner4);
  ASSERT_EQ(f.result.children.size(), 2u);
  ASSERT_EQ(f.result.root_visits, 4);
  for (const MctsChildStats& c : f.result.children) {
    SCOPED_TRACE(c.action);
    ASSERT_TRUE(c.action == 0 || c.action == 4);
    const bool centre = c.action == 4;
    EXPECT_DOUBLE_EQ(c.prior, centre ? p_centre : p_corner);
    EXPECT_EQ(c.visits, centre ? 1 : 2);
    EXPECT_EQ(c.q, centre ? -1.0 : 0.0);
    // The scores at N = 4, as the table prints them.
    const double expected = c.q + exploration_rate(4) * c.prior * std::sqrt(4.0) / (1.0 + c.visits);
    EXPECT_NEAR(c.score, expected, 1e-12);
  }
  EXPECT_EQ(f.result.best_action, 0);
}

// ---------------------------------------------------------------------------------------------
// Planning through a simulator

TEST(LessonMctsGridworld, ActingByPlanningTakesTheShortestPathInExample41) {
  // UCT needs c of the order of the returns' range: here rollouts of at most 20 steps of −1, so
  // c = 20. (With the lesson's c = 10 and rollouts of up to 60 steps, one unlucky first rollout
  // of an action, −50 say, keeps it from being tried again for hundreds of iterations: the
  // detours the lesson mentions.) With these settings all 14 starts × 10 seeds walk a shortest
  // path, at 200 iterations a step.
  const mdp::FiniteMdp small = mdp::small_gridworld_4_1();
  const std::vector<int> steps = mdp::steps_to_terminal(small);  // breadth-first search
  for (State start = 0; start < small.num_states(); ++start) {
    if (small.is_terminal(start)) continue;
    SCOPED_TRACE(start);
    const GridPlan plan = plan_grid(
        small, {.gamma = 1.0, .c = 20.0, .iterations = 200, .max_depth = 20, .start = start});
    EXPECT_EQ(plan.start, start);
    EXPECT_EQ(plan.steps_from_start, steps[static_cast<std::size_t>(start)]);
    EXPECT_EQ(plan.states, 14);
    EXPECT_EQ(plan.optimal, 14);  // every planned first action is on a shortest path
    for (State s = 0; s < small.num_states(); ++s) {
      EXPECT_EQ(plan.first_action[static_cast<std::size_t>(s)] < 0, small.is_terminal(s));
    }
  }
  EXPECT_EQ(*std::max_element(steps.begin(), steps.end()), 3);  // the far corners: −v*(s) = 3
}

TEST(LessonMctsGridworld, TheLessonsAgentCrossesTheDynaMazeOnAShortestPath) {
  // The lesson's settings (1000 iterations a step, seed 1): the 14 steps of the shortest path
  // from S to G. With 200 iterations the same agent takes detours (41 steps), so this is the
  // budget the lesson's claim needs, not a loose bound.
  const mdp::FiniteMdp maze = mdp::dyna_maze();
  const GridworldFigure f = gridworld_figure(1000, 1);
  const int shortest = mdp::steps_to_terminal(maze)[static_cast<std::size_t>(f.maze.start)];
  EXPECT_EQ(shortest, 14);
  EXPECT_EQ(f.maze.steps_from_start, shortest);
  EXPECT_EQ(f.maze.states, 46);
  // Example 4.1 from the lesson's start (the last state of the uniform start distribution).
  const std::vector<int> steps = mdp::steps_to_terminal(mdp::small_gridworld_4_1());
  EXPECT_EQ(f.small.steps_from_start, steps[static_cast<std::size_t>(f.small.start)]);
}

// ---------------------------------------------------------------------------------------------
// Tournaments

TEST(LessonMctsTournament, NeverLosesToRandomAndNeverBeatsPerfectPlay) {
  // Fixed seed. 1000 iterations a move finds every immediate win and block of tic-tac-toe (see
  // above: 300 and 1000 suffice), so random play never gets a line; the lesson's 20 games: 20
  // wins. Full-depth alpha-beta plays perfectly and cannot lose, whatever the seed.
  const int games = 10;
  const std::vector<planning::MatchResult> r = tic_tac_toe_tournament({.games = games});
  ASSERT_EQ(r.size(), 5u);
  for (const planning::MatchResult& m : r) {
    EXPECT_EQ(m.wins + m.draws + m.losses, games);
    EXPECT_EQ(m.aborted, 0);
  }
  EXPECT_EQ(r[0].a_name, "mcts 1000");
  EXPECT_EQ(r[0].b_name, "random");
  EXPECT_EQ(r[0].losses, 0);
  EXPECT_GE(r[0].wins, games / 2);  // the lesson: 20 of 20
  EXPECT_EQ(r[2].b_name, "alpha-beta (full)");
  EXPECT_EQ(r[2].wins, 0);  // alpha-beta to full depth cannot lose
  EXPECT_EQ(r[4].a_name, "alpha-beta (full)");
  EXPECT_EQ(r[4].losses, 0);
}

TEST(LessonMctsTournament, ConnectFourPairings) {
  const std::vector<planning::MatchResult> r =
      connect_four_tournament({.games = 2, .strong_iterations = 300, .weak_iterations = 30});
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].a_name, "mcts 300");
  EXPECT_EQ(r[0].b_name, "random");
  EXPECT_EQ(r[0].losses, 0);
  EXPECT_EQ(r[1].b_name, "alpha-beta d=4");
  EXPECT_EQ(r[3].losses, 0);  // alpha-beta d=4 against random
}

}  // namespace
}  // namespace rl::lessons
