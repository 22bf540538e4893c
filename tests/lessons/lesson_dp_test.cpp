// lesson-dp's sections against the book: Figure 4.1 (Example 4.1), Figures 3.2 and 3.5
// (Example 3.5), Figure 4.3 (Example 4.3), Figure 4.2 (Example 4.2), and FrozenLake against a
// value iteration written out here from the map.
#include "lessons/lesson_dp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/errors.hpp"
#include "mdp/gridworlds.hpp"

namespace rl::lessons {
namespace {

using Table = std::vector<std::vector<double>>;  // a grid of numbers, row by row

// |v(row, col) − table[row][col]| ≤ tolerance for every cell of a rows × cols grid whose state
// index is row·cols + col (the toolkit's gridworlds number their states this way).
void expect_grid_near(const mdp::Values& v, const Table& table, double tolerance,
                      const std::string& what) {
  const int cols = static_cast<int>(table.front().size());
  for (int row = 0; row < static_cast<int>(table.size()); ++row) {
    for (int col = 0; col < cols; ++col) {
      EXPECT_NEAR(v[row * cols + col],
                  table[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)], tolerance)
          << what << " at (" << row << "," << col << ")";
    }
  }
}

// Action sets as arrows, "" for a terminal state, with the gridworlds' actions up, down, left,
// right (indices 0 … 3) in the book's order ↑↓←→.
std::vector<std::string> arrows(const tabular::ActionSets& sets) {
  const std::array<const char*, 4> glyph = {"↑", "↓", "←", "→"};
  std::vector<std::string> out;
  for (State s = 0; s < sets.num_states(); ++s) {
    std::string text;
    for (Action a : sets[s]) text += glyph[static_cast<std::size_t>(a)];
    out.push_back(text);
  }
  return out;
}

// A deterministic gridworld written out here: from (row, col) action a (up, down, left, right)
// leads to next(row, col, a) = {next state, reward}; terminal states have no outcomes.
struct Move {
  int next = -1;  // -1: the episode ends
  double reward = 0.0;
};
using GridStep = std::function<Move(int row, int col, int action)>;

// The equiprobable random policy's values by the linear solve (I − γ P^π) v = r^π (eq. 4.4).
Eigen::VectorXd random_policy_values(int rows, int cols, double gamma, const GridStep& step) {
  const int n = rows * cols;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  for (int s = 0; s < n; ++s) {
    for (int action = 0; action < 4; ++action) {
      const Move m = step(s / cols, s % cols, action);
      if (m.next == -2) break;  // a terminal state: v = 0
      r[s] += 0.25 * m.reward;
      if (m.next >= 0) a(s, m.next) -= 0.25 * gamma;
    }
  }
  return a.partialPivLu().solve(r);
}

// v* by value iteration (eq. 4.10), to 1e-13.
Eigen::VectorXd optimal_values(int rows, int cols, double gamma, const GridStep& step) {
  const int n = rows * cols;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  for (double delta = 1.0; delta > 1e-13;) {
    Eigen::VectorXd next = v;
    for (int s = 0; s < n; ++s) {
      double best = -1e300;
      for (int action = 0; action < 4; ++action) {
        const Move m = step(s / cols, s % cols, action);
        if (m.next == -2) {
          best = 0.0;
          break;
        }
        best = std::max(best, m.reward + (m.next >= 0 ? gamma * v[m.next] : 0.0));
      }
      next[s] = best;
    }
    delta = (next - v).lpNorm<Eigen::Infinity>();
    v = next;
  }
  return v;
}

// Moves (row, col) by action a (up, down, left, right); false, and no move, off the grid.
bool move_on_grid(int rows, int cols, int& row, int& col, int a) {
  const int r = row + (a == 0 ? -1 : a == 1 ? 1 : 0);
  const int c = col + (a == 2 ? -1 : a == 3 ? 1 : 0);
  if (r < 0 || r >= rows || c < 0 || c >= cols) return false;
  row = r;
  col = c;
  return true;
}

// S&B Example 4.1: 4×4, terminals at (0,0) and (3,3) (next = -2 marks them), −1 per move, moves
// off the grid leave the state unchanged.
Move example_4_1(int row, int col, int a) {
  if ((row == 0 && col == 0) || (row == 3 && col == 3)) return {-2, 0.0};
  move_on_grid(4, 4, row, col, a);
  const bool terminal = (row == 0 && col == 0) || (row == 3 && col == 3);
  return {terminal ? -1 : row * 4 + col, -1.0};
}

// S&B Example 3.5: 5×5; from A = (0,1) every action gives +10 and leads to A′ = (4,1), from
// B = (0,3) +5 and on to B′ = (2,3); off the grid −1 and no move; 0 otherwise.
Move example_3_5(int row, int col, int a) {
  if (row == 0 && col == 1) return {4 * 5 + 1, 10.0};
  if (row == 0 && col == 3) return {2 * 5 + 3, 5.0};
  const bool moved = move_on_grid(5, 5, row, col, a);
  return {row * 5 + col, moved ? 0.0 : -1.0};
}

// --- Section 1: Figure 4.1 --------------------------------------------------------------------

const EvaluationFigure& figure_4_1() {
  static const EvaluationFigure fig =
      policy_evaluation_figure(mdp::small_gridworld_4_1(), EvaluationSettings{});
  return fig;
}

const EvaluationSnapshot& snapshot(const std::string& k) {
  for (const EvaluationSnapshot& snap : figure_4_1().snapshots) {
    if (snap.k == k) return snap;
  }
  throw std::runtime_error("no snapshot k = " + k);
}

TEST(LessonDpFigure41, TheSnapshotsOfTheFigure) {
  std::vector<std::string> ks;
  for (const EvaluationSnapshot& snap : figure_4_1().snapshots) ks.push_back(snap.k);
  EXPECT_EQ(ks, (std::vector<std::string>{"0", "1", "2", "3", "10", "∞"}));
  EXPECT_TRUE(figure_4_1().converged);
}

TEST(LessonDpFigure41, ValuesAfterOneTwoAndThreeSweepsByHand) {
  // Hand-computed from eq. 4.5: v_1 = −1 everywhere but the terminals; v_2 = −1 − ¾ = −1.75 next
  // to a terminal (one of the four moves ends) and −2 elsewhere; v_3 at (0,1) is
  // −1 + ¼(0 + v_2(0,1) + v_2(1,1) + v_2(0,2)) = −1 + ¼(−1.75 − 2 − 2) = −2.4375.
  expect_grid_near(snapshot("1").values,
                   {{0, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, 0}}, 1e-12,
                   "v_1");
  expect_grid_near(
      snapshot("2").values,
      {{0, -1.75, -2, -2}, {-1.75, -2, -2, -2}, {-2, -2, -2, -1.75}, {-2, -2, -1.75, 0}}, 1e-12,
      "v_2");
  EXPECT_NEAR(snapshot("3").values[1], -2.4375, 1e-12);
}

TEST(LessonDpFigure41, ValuesAsPrintedInTheBook) {
  // Figure 4.1 prints one decimal, cut rather than rounded (−1.75 appears as −1.7, −2.4375 as
  // −2.4), so the tolerance is 0.06.
  expect_grid_near(snapshot("2").values,
                   {{0, -1.7, -2.0, -2.0},
                    {-1.7, -2.0, -2.0, -2.0},
                    {-2.0, -2.0, -2.0, -1.7},
                    {-2.0, -2.0, -1.7, 0}},
                   0.06, "k = 2");
  expect_grid_near(snapshot("3").values,
                   {{0, -2.4, -2.9, -3.0},
                    {-2.4, -2.9, -3.0, -2.9},
                    {-2.9, -3.0, -2.9, -2.4},
                    {-3.0, -2.9, -2.4, 0}},
                   0.06, "k = 3");
  expect_grid_near(snapshot("10").values,
                   {{0, -6.1, -8.4, -9.0},
                    {-6.1, -7.7, -8.4, -8.4},
                    {-8.4, -8.4, -7.7, -6.1},
                    {-9.0, -8.4, -6.1, 0}},
                   0.06, "k = 10");
  // k = ∞: whole numbers in the book; the lesson stops at max |Δ| < 1e-4, a few thousandths away.
  expect_grid_near(
      snapshot("∞").values,
      {{0, -14, -20, -22}, {-14, -18, -20, -20}, {-20, -20, -18, -14}, {-22, -20, -14, 0}}, 0.01,
      "k = ∞");
}

TEST(LessonDpFigure41, TheLastSnapshotAgreesWithTheLinearSolve) {
  const Eigen::VectorXd exact = random_policy_values(4, 4, 1.0, example_4_1);
  EXPECT_LT((snapshot("∞").values - exact).lpNorm<Eigen::Infinity>(), 0.01);
  ASSERT_TRUE(figure_4_1().exact_error.has_value());
  EXPECT_NEAR(*figure_4_1().exact_error, (snapshot("∞").values - exact).lpNorm<Eigen::Infinity>(),
              1e-9);
}

TEST(LessonDpFigure41, GreedyPoliciesOfTheFigure) {
  // The right column of Figure 4.1.
  const std::vector<std::string> k1 = {"",     "←",    "↑↓←→", "↑↓←→", "↑",    "↑↓←→",
                                       "↑↓←→", "↑↓←→", "↑↓←→", "↑↓←→", "↑↓←→", "↓",
                                       "↑↓←→", "↑↓←→", "→",    ""};
  EXPECT_EQ(arrows(snapshot("1").greedy), k1);
  const std::vector<std::string> optimal = {"",  "←",  "←",  "↓←", "↑",  "↑←", "↓←", "↓",
                                            "↑", "↑→", "↓→", "↓",  "↑→", "→",  "→",  ""};
  EXPECT_EQ(arrows(snapshot("3").greedy), optimal);
  EXPECT_EQ(arrows(snapshot("10").greedy), optimal);
  EXPECT_EQ(arrows(snapshot("∞").greedy), optimal);
  // "the last policy is guaranteed only to be an improvement over the random policy, but in this
  // case it, and all policies after the third iteration, are optimal" (Figure 4.1's caption).
  ASSERT_TRUE(figure_4_1().first_optimal_k.has_value());
  EXPECT_EQ(*figure_4_1().first_optimal_k, "3");
}

TEST(LessonDpFigure41, InPlaceSweepsConvergeFaster) {
  // S&B §4.1: the in-place version usually converges faster.
  EXPECT_TRUE(figure_4_1().in_place_converged);
  EXPECT_LT(figure_4_1().in_place_sweeps, figure_4_1().sweeps);
}

TEST(LessonDpFigure41, StoppedEarlyTheLastSnapshotSaysSo) {
  // --problem and --map run the same section; a model that needs more sweeps than allowed ends
  // with v_5, titled as not converged.
  const EvaluationFigure fig = policy_evaluation_figure(
      mdp::small_gridworld_4_1(), {.max_sweeps = 5, .find_first_optimal = false});
  EXPECT_FALSE(fig.converged);
  EXPECT_EQ(fig.sweeps, 5);
  ASSERT_EQ(fig.snapshots.size(), 5u);  // k = 0, 1, 2, 3 and the last, 5
  EXPECT_EQ(fig.snapshots.back().k, "5");
  EXPECT_EQ(fig.snapshots.back().title, "k = 5 (not converged)");
  EXPECT_FALSE(fig.first_optimal_k.has_value());
  EXPECT_FALSE(fig.in_place_converged);
}

TEST(LessonDpFigure41, TheTraceSeesEverySweep) {
  int calls = 0;
  policy_evaluation_figure(mdp::small_gridworld_4_1(), {.find_first_optimal = false},
                           [&](const SweepStep& step) {
                             ++calls;
                             EXPECT_EQ(step.sweep, calls);
                             if (step.sweep == 1) {
                               EXPECT_EQ(step.before.lpNorm<Eigen::Infinity>(), 0.0);
                               EXPECT_EQ(step.after[5], -1.0);
                               EXPECT_EQ(step.delta, 1.0);
                             }
                           });
  EXPECT_EQ(calls, figure_4_1().sweeps);
}

// --- Section 2: Figures 3.2 and 3.5 ---------------------------------------------------------

const GridworldFigure& figure_3_5() {
  static const GridworldFigure fig = gridworld_figure({});
  return fig;
}

TEST(LessonDpFigure32, RandomPolicyValuesAsInTheBook) {
  // Figure 3.2 (right), one decimal.
  expect_grid_near(figure_3_5().v_pi,
                   {{3.3, 8.8, 4.4, 5.3, 1.5},
                    {1.5, 3.0, 2.3, 1.9, 0.5},
                    {0.1, 0.7, 0.7, 0.4, -0.4},
                    {-1.0, -0.4, -0.4, -0.6, -1.2},
                    {-1.9, -1.3, -1.2, -1.4, -2.0}},
                   0.051, "v_π");
  const Eigen::VectorXd exact = random_policy_values(5, 5, 0.9, example_3_5);
  EXPECT_LT((figure_3_5().v_pi - exact).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(LessonDpFigure35, OptimalValuesAndPolicyAsInTheBook) {
  // Figure 3.5 (middle), one decimal.
  expect_grid_near(figure_3_5().optimal.values,
                   {{22.0, 24.4, 22.0, 19.4, 17.5},
                    {19.8, 22.0, 19.8, 17.8, 16.0},
                    {17.8, 19.8, 17.8, 16.0, 14.4},
                    {16.0, 17.8, 16.0, 14.4, 13.0},
                    {14.4, 16.0, 14.4, 13.0, 11.7}},
                   0.051, "v*");
  EXPECT_TRUE(figure_3_5().optimal.converged);
  EXPECT_LT((figure_3_5().optimal.values - optimal_values(5, 5, 0.9, example_3_5))
                .lpNorm<Eigen::Infinity>(),
            1e-8);
  // v*(A): +10, then four steps of reward 0 back to A: 10 / (1 − 0.9⁵).
  EXPECT_NEAR(figure_3_5().optimal.values[1], 10.0 / (1.0 - std::pow(0.9, 5)), 1e-8);
  // Figure 3.5 (right): in A and B every action is optimal.
  const std::vector<std::string> pi_star = {
      "→",  "↑↓←→", "←",  "↑↓←→", "←",  "↑→", "↑",  "↑←", "←", "←",  "↑→", "↑", "↑←",
      "↑←", "↑←",   "↑→", "↑",    "↑←", "↑←", "↑←", "↑→", "↑", "↑←", "↑←", "↑←"};
  EXPECT_EQ(arrows(figure_3_5().optimal.optimal_actions), pi_star);
}

// --- Section 3: policy iteration versus value iteration ---------------------------------------

TEST(LessonDpComparison, EveryMethodFindsVStarAndPolicyIterationNeedsFewSteps) {
  const Comparison cmp = compare_methods(mdp::sutton_barto_gridworld_3_5(), {});
  const Eigen::VectorXd v_star = optimal_values(5, 5, 0.9, example_3_5);
  ASSERT_EQ(cmp.runs.size(), 8u);
  EXPECT_TRUE(cmp.v_star_known);
  EXPECT_LT((cmp.v_star - v_star).lpNorm<Eigen::Infinity>(), 1e-9);  // exact PI's
  for (const MethodRun& run : cmp.runs) {
    EXPECT_TRUE(run.converged) << run.method;
    EXPECT_TRUE(run.optimal) << run.method;
    // Each method stops at max |Δ| < θ = 1e-4: for value iteration that is within
    // θγ/(1 − γ) = 9e-4 of v*, and the methods that evaluate a policy end closer.
    EXPECT_LT((run.values - v_star).lpNorm<Eigen::Infinity>(), 9e-4) << run.method;
    EXPECT_NEAR(run.error, (run.values - cmp.v_star).lpNorm<Eigen::Infinity>(), 1e-12);
    if (run.method.starts_with("policy iteration")) {
      EXPECT_LE(run.improvements, 10) << run.method;
      EXPECT_LE(run.iterations, 10) << run.method;
    }
    if (run.method.starts_with("value iteration") || run.method == "Q-value iteration") {
      EXPECT_EQ(run.iterations, static_cast<int>(run.residuals.size())) << run.method;
    }
  }
  // Value iteration's residual shrinks by at least γ each sweep (a γ-contraction).
  const std::vector<double>& residuals = cmp.runs[0].residuals;
  for (std::size_t k = 1; k < residuals.size(); ++k) {
    EXPECT_LE(residuals[k], 0.9 * residuals[k - 1] + 1e-12) << "sweep " << k + 1;
  }
}

TEST(LessonDpComparison, ATinyBudgetStopsTheSweeps) {
  // 1000 backups on 100 state-action pairs: 10 sweeps, far from θ = 1e-4.
  const Comparison cmp = compare_methods(mdp::sutton_barto_gridworld_3_5(), {.budget = 1000});
  EXPECT_EQ(cmp.budget_sweeps, 10);
  const MethodRun& vi = cmp.runs[0];
  ASSERT_EQ(vi.method, "value iteration, synchronous");
  EXPECT_EQ(vi.sweeps, 10);
  EXPECT_FALSE(vi.converged);
  EXPECT_TRUE(vi.budget_spent);
  EXPECT_FALSE(vi.optimal);
}

TEST(LessonDpComparison, TheTraceSeesSynchronousValueIterationOnly) {
  int calls = 0;
  const Comparison cmp =
      compare_methods(mdp::small_gridworld_4_1(), {.gamma = 1.0}, [&](const SweepStep& step) {
        ++calls;
        EXPECT_EQ(step.sweep, calls);
        // v_k(s) = −min(k, steps to a corner).
        EXPECT_EQ(step.after[5], -static_cast<double>(std::min(calls, 2)));
      });
  EXPECT_EQ(calls, cmp.runs[0].sweeps);
}

// --- Section 4: Figure 4.3 ----------------------------------------------------------------------

const GamblerFigure& figure_4_3() {
  static const GamblerFigure fig = gambler_figure();
  return fig;
}

// The probability of winning with bold play, stake min(s, 100 − s), by the linear solve of
// v(s) = p v(s + stake) + (1 − p) v(s − stake), v(0) = 0, v(100) = 1.
Eigen::VectorXd bold_play(double p) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(101, 101);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(101);
  b[100] = 1.0;
  for (int s = 1; s < 100; ++s) {
    const int stake = std::min(s, 100 - s);
    a(s, s + stake) -= p;
    a(s, s - stake) -= 1.0 - p;
  }
  return a.partialPivLu().solve(b);
}

TEST(LessonDpFigure43, ValueIsMonotoneAndThatOfBoldPlay) {
  const mdp::Values& v = figure_4_3().values;
  ASSERT_EQ(v.size(), 101);
  for (int s = 1; s < 100; ++s) EXPECT_GE(v[s] + 1e-12, v[s - 1]) << "capital " << s;
  // With p_h < 1/2 bold play is optimal (Dubins and Savage), so v* is its chance of winning.
  EXPECT_LT((v.segment(1, 99) - bold_play(0.4).segment(1, 99)).lpNorm<Eigen::Infinity>(), 1e-8);
  // By hand: v*(50) = p_h, v*(25) = p_h², v*(75) = p_h + (1 − p_h) p_h.
  EXPECT_NEAR(v[50], 0.4, 1e-8);
  EXPECT_NEAR(v[25], 0.16, 1e-8);
  EXPECT_NEAR(v[75], 0.64, 1e-8);
}

TEST(LessonDpFigure43, TheFirstSweepsAsInTheUpperPanel) {
  const std::vector<GamblerSweep>& sweeps = figure_4_3().sweeps;
  ASSERT_EQ(sweeps.size(), 5u);
  EXPECT_EQ(sweeps[0].sweep, 1);
  EXPECT_EQ(sweeps[3].sweep, 32);
  EXPECT_GT(sweeps[4].sweep, 32);  // the last sweep, after sweep 32
  for (int s = 1; s < 100; ++s) {
    EXPECT_EQ(sweeps[4].values[static_cast<std::size_t>(s - 1)], figure_4_3().values[s]);
  }
  // Sweep 1 from v_0 = 0: only a win reaching 100 pays, so v_1(s) = p_h for s ≥ 50 and 0 below
  // (the step of Figure 4.3's "sweep 1" curve).
  for (int s = 1; s < 100; ++s) {
    EXPECT_NEAR(sweeps[0].values[static_cast<std::size_t>(s - 1)], s >= 50 ? 0.4 : 0.0, 1e-15) << s;
  }
}

TEST(LessonDpFigure43, StakesOfTheLowerPanel) {
  const GamblerFigure& fig = figure_4_3();
  // Several stakes tie in many states, so only what every optimal policy shares is asserted:
  // at 50 the only optimal stake is everything (any other loses value); at 25 and 75 Figure 4.3's
  // stake 25 is optimal; bold play's stake is optimal at every capital.
  ASSERT_EQ(fig.stakes[50].size(), 1u);
  EXPECT_EQ(fig.stakes[50][0], 50);
  EXPECT_TRUE(fig.stakes.contains(25, 25));
  EXPECT_TRUE(fig.stakes.contains(75, 25));
  for (State s = 1; s < 100; ++s) {
    EXPECT_TRUE(fig.stakes.contains(s, std::min(s, 100 - s))) << "capital " << s;
    EXPECT_EQ(fig.smallest_stake[static_cast<std::size_t>(s)], fig.stakes[s].front());
  }
  // The smallest optimal stake is 1 at capital 1 and 99, as at the ends of the figure's policy.
  EXPECT_EQ(fig.smallest_stake[1], 1);
  EXPECT_EQ(fig.smallest_stake[99], 1);
  EXPECT_GT(fig.several, 0);
}

// --- Section 5: Figure 4.2 ----------------------------------------------------------------------

const JacksFigure& figure_4_2() {
  static const JacksFigure fig = jacks_figure();  // the book's model: 20 cars, moves up to 5
  return fig;
}

TEST(LessonDpFigure42, FourImprovementsAsInTheBook) {
  // Figure 4.2 shows π0 … π4, π4 being optimal.
  EXPECT_EQ(figure_4_2().improvements, 4);
  ASSERT_EQ(figure_4_2().moves.size(), 5u);
  for (int move : figure_4_2().moves[0]) EXPECT_EQ(move, 0);  // π0 moves nothing
}

TEST(LessonDpFigure42, TheOptimalPolicyAsInTheFigure) {
  const JacksFigure& fig = figure_4_2();
  // Cells of π4 in the regions of Figure 4.2 (rows: cars at #1, columns: cars at #2), away from
  // most contour lines: the "5" region at many cars at #1 and few at #2, the "0" band along the
  // diagonal, the "−1" … "−4" regions towards few cars at #1 and many at #2.
  struct Cell {
    int cars_1, cars_2, move;
  };
  for (const Cell& cell : std::vector<Cell>{{20, 0, 5},
                                            {15, 1, 5},
                                            {12, 0, 5},
                                            {10, 10, 0},
                                            {5, 10, 0},
                                            {15, 15, 0},
                                            {20, 20, 0},
                                            {0, 0, 0},
                                            {0, 20, -4},
                                            {1, 20, -3},
                                            {0, 14, -3},
                                            {2, 20, -2},
                                            {0, 11, -2},
                                            {3, 19, -1}}) {
    EXPECT_EQ(fig.move(4, cell.cars_1, cell.cars_2), cell.move)
        << "(" << cell.cars_1 << "," << cell.cars_2 << ")";
  }
  // Cars are moved away from #1 only while #1 has more, and never more than are there.
  for (int n1 = 0; n1 <= 20; ++n1) {
    for (int n2 = 0; n2 <= 20; ++n2) {
      const int move = fig.move(4, n1, n2);
      EXPECT_LE(move, n1);
      EXPECT_GE(move, -n2);
      EXPECT_LE(std::abs(move), 5);
    }
  }
}

TEST(LessonDpFigure42, ValueAsInTheFigure) {
  // The v4 surface of Figure 4.2 rises from about 420 at (0, 0) to above its top tick, 612, at
  // (20, 20), increasing in the cars at either location.
  const JacksFigure& fig = figure_4_2();
  EXPECT_NEAR(fig.value(0, 0), 420.0, 5.0);
  EXPECT_GT(fig.value(20, 20), 612.0);
  EXPECT_LT(fig.value(20, 20), 650.0);
  EXPECT_NEAR(fig.values.minCoeff(), fig.value(0, 0), 1e-9);
  EXPECT_NEAR(fig.values.maxCoeff(), fig.value(20, 20), 1e-9);
  for (int n1 = 0; n1 <= 20; ++n1) {
    for (int n2 = 0; n2 <= 20; ++n2) {
      if (n1 > 0) {
        EXPECT_GT(fig.value(n1, n2), fig.value(n1 - 1, n2));
      }
      if (n2 > 0) {
        EXPECT_GT(fig.value(n1, n2), fig.value(n1, n2 - 1));
      }
    }
  }
}

// --- Section 6: FrozenLake ----------------------------------------------------------------------

// V* of FrozenLake 4×4 (SFFF FHFH FFFH HFFG) by value iteration written out from Gymnasium's
// rules: actions LEFT, DOWN, RIGHT, UP; the intended move and the two perpendicular ones with
// 1/3 each; bumping into the edge stays; +1 on entering G; H and G end the episode.
Eigen::VectorXd frozen_lake_values(double gamma) {
  const std::string map = "SFFFFHFHFFFHHFFG";
  auto step = [](int s, int a) {
    int row = s / 4;
    int col = s % 4;
    if (a == 0) col = std::max(col - 1, 0);
    if (a == 1) row = std::min(row + 1, 3);
    if (a == 2) col = std::min(col + 1, 3);
    if (a == 3) row = std::max(row - 1, 0);
    return row * 4 + col;
  };
  Eigen::VectorXd v = Eigen::VectorXd::Zero(16);
  for (double delta = 1.0; delta > 1e-14;) {
    Eigen::VectorXd next = Eigen::VectorXd::Zero(16);
    for (int s = 0; s < 16; ++s) {
      if (map[static_cast<std::size_t>(s)] == 'H' || map[static_cast<std::size_t>(s)] == 'G') {
        continue;
      }
      double best = 0.0;
      for (int a = 0; a < 4; ++a) {
        double q = 0.0;
        for (int slip : {(a + 3) % 4, a, (a + 1) % 4}) {
          const int n = step(s, slip);
          const char cell = map[static_cast<std::size_t>(n)];
          q += (cell == 'G' ? 1.0 : 0.0) + (cell == 'F' || cell == 'S' ? gamma * v[n] : 0.0);
        }
        best = std::max(best, q / 3.0);
      }
      next[s] = best;
    }
    delta = (next - v).lpNorm<Eigen::Infinity>();
    v = next;
  }
  return v;
}

TEST(LessonDpFrozenLake, VStarAgreesWithAnIndependentValueIteration) {
  const FrozenLakeFigure fig = frozen_lake_figure(0.99, {});
  EXPECT_EQ(fig.start, 0);
  const Eigen::VectorXd v = frozen_lake_values(0.99);
  EXPECT_NEAR(v[0], 0.542, 5e-4);  // the value usually quoted for γ = 0.99
  EXPECT_LT((fig.optimal.values - v).lpNorm<Eigen::Infinity>(), 1e-8);
  // From the start π* goes LEFT (action 0), into the wall: no slip can lead into a hole.
  ASSERT_EQ(fig.optimal.optimal_actions[0].size(), 1u);
  EXPECT_EQ(fig.optimal.optimal_actions[0][0], 0);
}

TEST(LessonDpFrozenLake, EveryMethodOfTheLessonGivesTheSameVStar) {
  const Eigen::VectorXd v = frozen_lake_values(0.9);
  for (const std::string& method : solve_methods()) {
    const FrozenLakeFigure fig = frozen_lake_figure(0.9, {.method = method});
    EXPECT_TRUE(fig.optimal.converged) << method;
    // θ = 1e-10 and γ = 0.9: every method ends within 1e-8 of v*.
    EXPECT_LT((fig.optimal.values - v).lpNorm<Eigen::Infinity>(), 1e-8) << method;
  }
  EXPECT_THROW(frozen_lake_figure(0.9, {.method = "value-iteratio"}), InvalidOption);
}

}  // namespace
}  // namespace rl::lessons
