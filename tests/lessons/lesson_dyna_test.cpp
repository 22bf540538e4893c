// lesson-dyna's sections against the book (S&B chapter 8) and against exact solves of the maze.
#include "lessons/lesson_dyna.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "mdp/gridworlds.hpp"
#include "mdp/reachability.hpp"

namespace rl::lessons {
namespace {

using mdp::ActionValues;
using mdp::FiniteMdp;

State start_of(const FiniteMdp& maze) {
  for (State s = 0; s < maze.num_states(); ++s) {
    if (maze.start_distribution()(s) > 0.0) return s;
  }
  return -1;
}

State next_state(const FiniteMdp& maze, State s, Action a) {
  return maze.outcomes(s, a).front().next;  // every maze here is deterministic
}

bool is_free(const FiniteMdp& maze, State s) {
  return !maze.is_terminal(s) && !maze.legal_actions(s).empty();
}

// The free cells of the maze (not walls, not G).
int free_cells(const FiniteMdp& maze) {
  int n = 0;
  for (State s = 0; s < maze.num_states(); ++s) n += is_free(maze, s) ? 1 : 0;
  return n;
}

// The moments of the number of steps to G when each step takes action a in s with probability
// policy(s, a): T = 1 + P T and E[T²] = 1 + 2 P T + P E[T²], i.e. (I − P) T = 1 and
// (I − P) E[T²] = 2T − 1, solved exactly over the free cells.
struct StepsToGoal {
  double mean = 0.0;
  double sd = 0.0;
};
template <class Policy>
StepsToGoal steps_to_goal(const FiniteMdp& maze, const Policy& policy) {
  const int n = maze.num_states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  for (State s = 0; s < n; ++s) {
    if (!is_free(maze, s)) continue;
    for (const Action act : maze.legal_actions(s)) {
      const State next = next_state(maze, s, act);
      if (!maze.is_terminal(next)) a(s, next) -= policy(s, act);
    }
  }
  Eigen::VectorXd ones = Eigen::VectorXd::Zero(n);
  for (State s = 0; s < n; ++s) ones(s) = is_free(maze, s) ? 1.0 : 0.0;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  const Eigen::VectorXd t = lu.solve(ones);
  const Eigen::VectorXd t2 = lu.solve((2.0 * t - ones).eval());
  const State s0 = start_of(maze);
  return {.mean = t(s0), .sd = std::sqrt(t2(s0) - t(s0) * t(s0))};
}

// The first episode is a uniform random walk for every n: until G is first reached every reward
// is 0, Q stays 0 and every action is tied.
StepsToGoal random_walk(const FiniteMdp& maze) {
  return steps_to_goal(maze, [&](State s, Action) {
    return 1.0 / static_cast<double>(maze.legal_actions(s).size());
  });
}

// ε-greedy about Q*: the actions that bring G one step nearer (by breadth-first search) share
// 1 − ε, every action gets ε/|A|.
StepsToGoal epsilon_greedy_optimal(const FiniteMdp& maze, double epsilon) {
  const std::vector<int> d = mdp::steps_to_terminal(maze);
  auto optimal = [&](State s, Action a) {
    return d[static_cast<std::size_t>(next_state(maze, s, a))] ==
           d[static_cast<std::size_t>(s)] - 1;
  };
  return steps_to_goal(maze, [&](State s, Action a) {
    const auto legal = maze.legal_actions(s);
    const double best = static_cast<double>(
        std::count_if(legal.begin(), legal.end(), [&](Action b) { return optimal(s, b); }));
    return epsilon / static_cast<double>(legal.size()) +
           (optimal(s, a) ? (1.0 - epsilon) / best : 0.0);
  });
}

// States whose action values are not all equal: the ones Figure 8.3 draws an arrow in.
std::vector<State> states_with_arrows(const FiniteMdp& maze, const ActionValues& q) {
  std::vector<State> states;
  for (State s = 0; s < maze.num_states(); ++s) {
    if (!is_free(maze, s)) continue;
    const auto legal = maze.legal_actions(s);
    if (std::any_of(legal.begin(), legal.end(),
                    [&](Action a) { return q(s, a) != q(s, legal.front()); })) {
      states.push_back(s);
    }
  }
  return states;
}

// Steps of the greedy path (first maximum on ties) from S; −1 if it does not reach G.
int greedy_steps(const FiniteMdp& maze, const ActionValues& q) {
  State s = start_of(maze);
  for (int t = 0; t <= maze.num_states(); ++t) {
    if (maze.is_terminal(s)) return t;
    Action best = maze.legal_actions(s).front();
    for (const Action a : maze.legal_actions(s)) best = q(s, a) > q(s, best) ? a : best;
    s = next_state(maze, s, best);
  }
  return -1;
}

double mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double standard_error(const std::vector<double>& x) {
  const double m = mean(x);
  double squares = 0.0;
  for (const double v : x) squares += (v - m) * (v - m);
  const double n = static_cast<double>(x.size());
  return std::sqrt(squares / (n - 1.0) / n);
}

// ---------------------------------------------------------------------------------------------
// Example 8.1, Figure 8.2

constexpr int kRuns =
    20;  // the lesson averages 30; 20 show the same picture in a tenth of a second

const std::vector<DynaStepsCurve>& figure_8_2() {
  static const std::vector<DynaStepsCurve> curves =
      dyna_steps_figure(mdp::dyna_maze(), {.runs = kRuns, .seed = 1});
  return curves;
}

double steps_at(const DynaStepsCurve& c, int episode) {
  return c.mean_steps[static_cast<std::size_t>(episode - 1)];
}

TEST(LessonDynaFigure82, TheShortestPathIs14Steps) {
  const FiniteMdp maze = mdp::dyna_maze();
  EXPECT_EQ(mdp::steps_to_terminal(maze)[static_cast<std::size_t>(start_of(maze))], 14);
}

TEST(LessonDynaFigure82, TheFirstEpisodeIsTheSameRandomWalkForEveryN) {
  // The exact expected length of a uniform random walk from S to G, and its standard deviation.
  const StepsToGoal walk = random_walk(mdp::dyna_maze());
  // The book: before G is first reached nothing is learned, so the first episode is long for
  // every n (hundreds of steps, up to about 1700).
  EXPECT_GT(walk.mean, 200.0);
  EXPECT_LT(walk.mean, 1700.0);
  // Each curve's first episode is a mean of kRuns independent walks: within 4 standard errors
  // sd/√runs of the exact mean (each curve draws from its own streams).
  ASSERT_EQ(figure_8_2().size(), 3u);
  const double band = 4.0 * walk.sd / std::sqrt(static_cast<double>(kRuns));
  for (const DynaStepsCurve& c : figure_8_2()) {
    EXPECT_NEAR(steps_at(c, 1), walk.mean, band) << "n = " << c.planning_steps;
  }
  // The three curves together: 3 × kRuns walks (exact mean 869, sd 789; here 824).
  const double pooled =
      (steps_at(figure_8_2()[0], 1) + steps_at(figure_8_2()[1], 1) + steps_at(figure_8_2()[2], 1)) /
      3.0;
  EXPECT_NEAR(pooled, walk.mean, 4.0 * walk.sd / std::sqrt(3.0 * kRuns));
  EXPECT_EQ(figure_8_2()[0].truncated + figure_8_2()[1].truncated + figure_8_2()[2].truncated, 0);
}

TEST(LessonDynaFigure82, MorePlanningFindsTheShortPathInFewerEpisodes) {
  // Near optimal: within 5 steps of the exact mean length of an ε-greedy episode about Q*
  // (15.9 steps: the 14 of the shortest path plus exploration, standard deviation 2.0). A single
  // episode's mean over 20 runs then has a standard error of 0.45 steps, so 5 steps is 11
  // standard errors; before the path is learned the means are in the dozens or hundreds.
  const StepsToGoal exploring = epsilon_greedy_optimal(mdp::dyna_maze(), 0.1);
  const double optimal = exploring.mean;
  EXPECT_GT(optimal, 14.0);
  EXPECT_LT(optimal, 18.0);
  auto near = [&](const DynaStepsCurve& c, int episode) {
    return steps_at(c, episode) < optimal + 5.0;
  };
  const DynaStepsCurve& n0 = figure_8_2()[0];
  const DynaStepsCurve& n5 = figure_8_2()[1];
  const DynaStepsCurve& n50 = figure_8_2()[2];
  ASSERT_EQ(n0.planning_steps, 0);
  ASSERT_EQ(n5.planning_steps, 5);
  ASSERT_EQ(n50.planning_steps, 50);
  // Figure 8.2: n = 50 near optimal by episode 3, n = 5 within about 10 episodes, n = 0 after
  // some 25 or more.
  EXPECT_FALSE(near(n50, 2));
  EXPECT_TRUE(near(n50, 3));
  EXPECT_FALSE(near(n5, 3));
  EXPECT_TRUE(near(n5, 10));
  EXPECT_FALSE(near(n0, 10));
  EXPECT_FALSE(near(n0, 20));
  EXPECT_TRUE(near(n0, 40));
  // Episode 2 orders the curves: more planning, shorter episodes.
  EXPECT_GT(steps_at(n0, 2), steps_at(n5, 2));
  EXPECT_GT(steps_at(n5, 2), steps_at(n50, 2));
  // At the end the planners follow the short path, exploring with ε. The mean of their last 10
  // episodes (200 episodes: standard error 2.0/√200 = 0.14) is not below the exact mean by more
  // than 4 standard errors; it may be above by up to 1.5 steps, as with α = 0.1 the greedy
  // action is not yet right in every cell an exploratory step leads to (0.4 and 0.8 above with
  // this seed). Without planning the agent is still learning that: within 5 steps.
  for (const DynaStepsCurve& c : figure_8_2()) {
    const double last = mean(std::vector<double>(c.mean_steps.end() - 10, c.mean_steps.end()));
    EXPECT_GT(last, optimal - 4.0 * exploring.sd / std::sqrt(200.0)) << "n = " << c.planning_steps;
    EXPECT_LT(last, optimal + (c.planning_steps > 0 ? 1.5 : 5.0)) << "n = " << c.planning_steps;
  }
}

TEST(LessonDynaFigure82, TheSameOnOneAndTwoThreads) {
  const DynaStepsSettings settings{.runs = 4, .episodes = 10, .seed = 5, .threads = 2};
  DynaStepsSettings one = settings;
  one.threads = 1;
  const std::vector<DynaStepsCurve> a = dyna_steps_figure(mdp::dyna_maze(), one);
  const std::vector<DynaStepsCurve> b = dyna_steps_figure(mdp::dyna_maze(), settings);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].mean_steps, b[k].mean_steps);
}

// ---------------------------------------------------------------------------------------------
// Figure 8.3

TEST(LessonDynaFigure83, AfterOneEpisodeOnlyTheLastStepIsLearned) {
  // Episode 1 is rewarded only on its last step: without planning, that one update
  // Q(S,A) ← 0 + 0.1 [ 1 + 0.95 · 0 − 0 ] = 0.1 is the only change, next to G.
  const FiniteMdp maze = mdp::dyna_maze();
  const DynaPolicies p = dyna_policies(maze, {.episodes = 1, .shown_episode = 1, .seed = 1});
  const std::vector<State> arrows = states_with_arrows(maze, p.plain_q);
  ASSERT_EQ(arrows.size(), 1u);
  EXPECT_EQ(mdp::steps_to_terminal(maze)[static_cast<std::size_t>(arrows[0])], 1);
  EXPECT_EQ(p.plain_q.maxCoeff(), 0.1);
  EXPECT_EQ((p.plain_q.array() != 0.0).count(), 1);
}

TEST(LessonDynaFigure83, AfterTwoEpisodesThePlannerKnowsMuchOfTheMaze) {
  // Figure 8.3: after two episodes the agent without planning has arrows only next to G, the
  // one with n = 50 over most of the maze. Five seeds, so that no single lucky walk decides.
  const FiniteMdp maze = mdp::dyna_maze();
  const std::vector<int> d = mdp::steps_to_terminal(maze);
  const int cells = free_cells(maze);
  EXPECT_EQ(cells, 46);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const DynaPolicies p = dyna_policies(maze, {.episodes = 2, .seed = seed});
    const std::vector<State> plain = states_with_arrows(maze, p.plain_q);
    const std::vector<State> planner = states_with_arrows(maze, p.planner_q);
    EXPECT_GE(plain.size(), 1u) << "seed " << seed;
    EXPECT_LE(plain.size(), 3u) << "seed " << seed;
    for (const State s : plain) EXPECT_LE(d[static_cast<std::size_t>(s)], 3) << "seed " << seed;
    EXPECT_GE(static_cast<int>(planner.size()), cells / 2) << "seed " << seed;
  }
}

TEST(LessonDynaFigure83, ThePlannersValuesApproachVStar) {
  // V*(s) = γ^(d(s) − 1) with d(s) the steps to G (+1 on reaching G, 0 otherwise). From Q_0 = 0
  // every Q-learning target is at most Q*, so V ≤ V* always; after the lesson's 50 episodes
  // (about 140,000 backups) V is within 0.01 of V* everywhere (the far corner, visited least,
  // lags most: 0.003 with this seed), and the greedy path from S is the shortest.
  const FiniteMdp maze = mdp::dyna_maze();
  const std::vector<int> d = mdp::steps_to_terminal(maze);
  const DynaPolicies p = dyna_policies(maze, {.seed = 1});
  for (State s = 0; s < maze.num_states(); ++s) {
    if (!is_free(maze, s)) continue;
    double v = p.planner_final_q(s, maze.legal_actions(s).front());
    for (const Action a : maze.legal_actions(s)) v = std::max(v, p.planner_final_q(s, a));
    const double v_star = std::pow(0.95, d[static_cast<std::size_t>(s)] - 1);
    EXPECT_LE(v, v_star + 1e-12) << maze.state_name(s);
    EXPECT_GT(v, v_star - 0.01) << maze.state_name(s);
  }
  EXPECT_EQ(greedy_steps(maze, p.planner_final_q), 14);
  // Every real step of the planner makes 1 + 50 backups; the other agent 1.
  EXPECT_EQ(p.planner_updates, 51 * p.planner_real_steps);
  EXPECT_GT(p.plain_updates, 0);
}

// ---------------------------------------------------------------------------------------------
// Examples 8.2 and 8.3, Figures 8.4 and 8.5

constexpr int kChangingRuns = 10;  // the lesson averages 30

TEST(LessonDynaFigure84, DynaQPlusFindsTheWayRoundTheBlockSooner) {
  const ChangingMaze m = changing_maze_figure({.blocking = true, .runs = kChangingRuns});
  const std::size_t end = 3000 - 1;
  EXPECT_GT(m.dyna_q_plus.mean_cumulative[end], m.dyna_q.mean_cumulative[end]);
  // The reward of the 2000 steps after the change: Dyna-Q keeps walking into the new wall for
  // long; Dyna-Q+ checks on the pairs it has not tried lately and finds the way round on the
  // left. The difference of the two means must be larger than 4 standard errors of it.
  const double gap = mean(m.dyna_q_plus.reward_after_switch) - mean(m.dyna_q.reward_after_switch);
  const double se = std::hypot(standard_error(m.dyna_q_plus.reward_after_switch),
                               standard_error(m.dyna_q.reward_after_switch));
  EXPECT_GT(gap, 4.0 * se);
  // Dyna-Q+'s final greedy path reaches G round the left end of the wall in most runs: at least
  // as long as the shortest path there by breadth-first search.
  const FiniteMdp after = mdp::dyna_maze(mdp::DynaMazeVariant::blocking_after);
  const int shortest = mdp::steps_to_terminal(after)[static_cast<std::size_t>(start_of(after))];
  int reached = 0;
  for (const int steps : m.dyna_q_plus.greedy_steps) {
    if (steps >= 0) {
      ++reached;
      EXPECT_GE(steps, shortest);
    }
  }
  EXPECT_GE(reached, kChangingRuns * 3 / 4);
}

TEST(LessonDynaFigure85, OnlyDynaQPlusFindsTheShortcut) {
  const ChangingMaze m = changing_maze_figure({.blocking = false,
                                               .total_steps = 6000,
                                               .switch_step = 3000,
                                               .planning_steps = 50,
                                               .kappa = 1e-3,
                                               .runs = kChangingRuns});
  const FiniteMdp before = mdp::dyna_maze(mdp::DynaMazeVariant::shortcut_before);
  const FiniteMdp after = mdp::dyna_maze(mdp::DynaMazeVariant::shortcut_after);
  const int long_way = mdp::steps_to_terminal(before)[static_cast<std::size_t>(start_of(before))];
  const int shortcut = mdp::steps_to_terminal(after)[static_cast<std::size_t>(start_of(after))];
  ASSERT_LT(shortcut, long_way);
  // Figure 8.5: Dyna-Q never finds the shortcut; its greedy path stays the long way round in
  // every run.
  for (const int steps : m.dyna_q.greedy_steps) EXPECT_EQ(steps, long_way);
  // Dyna-Q+ takes the shortcut in most runs (in the others its bonus for long-untried pairs
  // sends the greedy path exploring, so it does not reach G).
  const auto& plus = m.dyna_q_plus.greedy_steps;
  EXPECT_GE(std::count(plus.begin(), plus.end(), shortcut), kChangingRuns / 2);
  EXPECT_EQ(std::count(plus.begin(), plus.end(), long_way), 0);
  // And it gathers more reward after the change, by more than 4 standard errors.
  const double gap = mean(m.dyna_q_plus.reward_after_switch) - mean(m.dyna_q.reward_after_switch);
  const double se = std::hypot(standard_error(m.dyna_q_plus.reward_after_switch),
                               standard_error(m.dyna_q.reward_after_switch));
  EXPECT_GT(gap, 4.0 * se);
  EXPECT_GT(m.dyna_q_plus.mean_cumulative.back(), m.dyna_q.mean_cumulative.back());
}

TEST(LessonDynaFigure84, TheSameOnOneAndTwoThreads) {
  const ChangingMazeSettings settings{
      .total_steps = 600, .switch_step = 200, .runs = 3, .seed = 9, .threads = 2};
  ChangingMazeSettings one = settings;
  one.threads = 1;
  const ChangingMaze a = changing_maze_figure(one);
  const ChangingMaze b = changing_maze_figure(settings);
  EXPECT_EQ(a.dyna_q.mean_cumulative, b.dyna_q.mean_cumulative);
  EXPECT_EQ(a.dyna_q_plus.mean_cumulative, b.dyna_q_plus.mean_cumulative);
  EXPECT_EQ(a.dyna_q_plus.greedy_steps, b.dyna_q_plus.greedy_steps);
}

// ---------------------------------------------------------------------------------------------
// Example 8.4

TEST(LessonDynaExample84, PrioritizedSweepingNeedsFewerBackups) {
  // The Dyna maze itself, 10 runs (the lesson: 30, and two finer mazes).
  const std::vector<SweepingMaze> mazes = sweeping_figure({.scales = {{1, 1}}, .runs = 10});
  ASSERT_EQ(mazes.size(), 1u);
  const SweepingMaze& m = mazes[0];
  EXPECT_EQ(m.name, "6x9");
  EXPECT_EQ(m.states, mdp::dyna_maze().num_states());
  EXPECT_EQ(m.shortest_path, 14);
  // Run by run, prioritized sweeping reaches the optimal path with fewer backups than Dyna-Q's
  // random replay, which keeps backing up pairs whose values do not change; over the medians by
  // more than the book's factor of 5 to 10.
  ASSERT_EQ(m.dyna_q_backups.size(), 10u);
  for (std::size_t r = 0; r < m.dyna_q_backups.size(); ++r) {
    ASSERT_FALSE(std::isnan(m.sweeping_backups[r])) << "run " << r;
    if (!std::isnan(m.dyna_q_backups[r])) {
      EXPECT_LT(m.sweeping_backups[r], m.dyna_q_backups[r]) << "run " << r;
    }
  }
  EXPECT_GT(m.dyna_q_median, 5.0 * m.sweeping_median);
}

TEST(LessonDynaExample84, TheSameOnOneAndTwoThreads) {
  const SweepingSettings settings{.scales = {{1, 1}}, .runs = 3, .seed = 4, .threads = 2};
  SweepingSettings one = settings;
  one.threads = 1;
  const SweepingMaze a = sweeping_figure(one).front();
  const SweepingMaze b = sweeping_figure(settings).front();
  EXPECT_EQ(a.dyna_q_backups, b.dyna_q_backups);
  EXPECT_EQ(a.sweeping_backups, b.sweeping_backups);
}

}  // namespace
}  // namespace rl::lessons
