// lesson-pomdp's sections against hand computation and the numbers the POMDP literature gives.
#include "lessons/lesson_pomdp.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pomdp/embedded_pomdps.hpp"
#include "pomdp/problems.hpp"

namespace rl::lessons {
namespace {

constexpr double kGamma = 0.95;

TEST(LessonPomdp, TigerBeliefAfterEachListen) {
  const TigerListening l =
      tiger_listening(pomdp::tiger(), {"hear-left", "hear-left", "hear-right", "hear-left"});
  ASSERT_EQ(l.steps.size(), 4u);
  EXPECT_DOUBLE_EQ(l.initial_left, 0.5);
  // P(hear-left | ½) = ½; b = 0.85.
  EXPECT_NEAR(l.steps[0].probability, 0.5, 1e-15);
  EXPECT_NEAR(l.steps[0].tiger_left, 0.85, 1e-15);
  // P(hear-left | 0.85) = 0.85² + 0.15² = 0.745; b = 0.7225 / 0.745 = 0.9698.
  EXPECT_NEAR(l.steps[1].probability, 0.745, 1e-15);
  EXPECT_NEAR(l.steps[1].tiger_left, 0.9698, 5e-5);
  // P(hear-right | 0.9698) = 0.9698·0.15 + 0.0302·0.85 = 0.1711; back to 0.85.
  EXPECT_NEAR(l.steps[2].probability, (0.7225 * 0.15 + 0.0225 * 0.85) / 0.745, 1e-12);
  EXPECT_NEAR(l.steps[2].tiger_left, 0.85, 1e-12);
  EXPECT_NEAR(l.steps[3].tiger_left, l.steps[1].tiger_left, 1e-12);
  EXPECT_THROW(tiger_listening(pomdp::tiger(), {"roar"}), std::invalid_argument);
}

TEST(LessonPomdp, TigerValueFunctionsHorizonByHorizon) {
  const pomdp::FinitePomdp tiger = pomdp::tiger();
  const TigerValueFunctions v = tiger_value_functions(tiger, {.horizons = {1, 2}, .epsilon = 1e-4});
  ASSERT_EQ(v.horizons.size(), 3u);
  // Horizon 1: the rewards, V_1(½) = max(−1, −45, −45) = −1, open below 0.1 / above 0.9
  // (−100 b + 10 (1 − b) = −1 at b = 0.1).
  EXPECT_EQ(v.horizons[0].value.size(), 3);
  EXPECT_DOUBLE_EQ(v.horizons[0].value_at_half, -1.0);
  ASSERT_EQ(v.horizons[0].regions.size(), 3u);
  EXPECT_NEAR(v.horizons[0].regions[0].end, 0.1, 1e-12);
  EXPECT_NEAR(v.horizons[0].regions[2].begin, 0.9, 1e-12);
  // Horizon 2 (the vectors are computed by hand in tests/pomdp/solvers_test.cpp): 5 vectors,
  // V_2(½) = −1.95 (listen twice); it opens right once 9.05 b − 100.95 (1 − b) > 6.9325 b −
  // 16.0575 (1 − b), i.e. b > 84.8925 / 87.01 = 0.97566.
  EXPECT_EQ(v.horizons[1].value.size(), 5);
  EXPECT_NEAR(v.horizons[1].value_at_half, -1.95, 1e-12);
  EXPECT_NEAR(v.horizons[1].regions.back().begin, 84.8925 / 87.01, 1e-9);
  // Converged: V*(½) = 19.37, opening only after two more hearings on one side.
  const HorizonValue& c = v.horizons.back();
  EXPECT_TRUE(c.converged);
  EXPECT_NEAR(c.value_at_half, 19.37, 0.01);
  EXPECT_GT(c.regions.back().begin, 0.85);
  EXPECT_LT(c.regions.back().begin, 0.9698);
  ASSERT_EQ(c.curve.size(), v.tiger_left.size());
  EXPECT_NEAR(c.curve[50], c.value_at_half, 1e-12);  // b = 0.5 is the middle point of 101
}

TEST(LessonPomdp, QmdpOnTigerAndOnHeavenAndHell) {
  const QmdpFailure f = qmdp_failure({.epsilon = 1e-4, .mcts_iterations = 2000, .episodes = 3});
  // QMDP on tiger by hand: V_MDP = 10 / 0.05 = 200, Q(·, listen) = 189 at b = ½; it opens right
  // once 200 b + 90 (1 − b) > 189, at b > 0.9, and left below 0.1.
  EXPECT_NEAR(f.tiger.qmdp_value_at_half, 189.0, 1e-6);
  EXPECT_NEAR(f.tiger.qmdp_open_right_above, 0.9, 1e-9);
  EXPECT_NEAR(f.tiger.qmdp_open_left_below, 0.1, 1e-9);
  EXPECT_GT(f.tiger.qmdp_value_at_half, f.tiger.exact_value_at_half);  // optimistic
  EXPECT_NEAR(f.tiger.exact_open_right_above, 1.0 - f.tiger.exact_open_left_below, 1e-6);
  // Heaven and hell: the planners over beliefs ask and earn −0.1 γ + γ⁶ every episode (the moves
  // are deterministic and the priest truthful, so there is no noise); QMDP never asks and never
  // leaves, earning exactly 0.
  const double best = -0.1 * kGamma + std::pow(kGamma, 6);
  ASSERT_EQ(f.heaven_hell.size(), 6u);
  for (const HeavenHellRun& r : f.heaven_hell) {
    if (r.method == "QMDP") {
      EXPECT_EQ(r.asked, 0);
      EXPECT_DOUBLE_EQ(r.mean, 0.0);
    } else if (r.method.rfind("exact", 0) == 0 || r.method == "PBVI" ||
               r.method == "MCTS, QMDP rollouts") {
      EXPECT_EQ(r.asked, r.episodes) << r.method;
      EXPECT_NEAR(r.mean, best, 1e-12) << r.method;
      EXPECT_EQ(r.actions.front(), "down") << r.method;
      EXPECT_EQ(r.actions[1], "sense") << r.method;
    } else {
      EXPECT_EQ(r.asked, 0) << r.method;  // random rollouts, most likely state
    }
  }
}

TEST(LessonPomdp, MazeBeliefStartsUniformAndLocalises) {
  const MazeWalk w = maze_walk({.sensor_noise = 0.1, .max_steps = 15, .seed = 1});
  ASSERT_GE(w.steps.size(), 2u);
  // b₀ is uniform over the 21 free cells: H = log2 21 = 4.392 bits.
  EXPECT_NEAR(w.steps[0].entropy_bits, std::log2(21.0), 1e-12);
  EXPECT_NEAR(w.steps[0].top_belief, 1.0 / 21, 1e-15);
  for (const MazeStep& s : w.steps) {
    double sum = 0.0;
    for (double b : s.cell_belief) sum += b;
    EXPECT_NEAR(sum, 1.0, 1e-12) << "t = " << s.t;
    for (int c : w.walls) EXPECT_EQ(s.cell_belief[static_cast<std::size_t>(c)], 0.0);
    EXPECT_GT(s.cell_belief[static_cast<std::size_t>(s.true_cell)], 0.0) << "t = " << s.t;
  }
  EXPECT_GT(w.steps.back().top_belief, 0.99);
}

TEST(LessonPomdp, MemoryWindowsShorterThanTheCorridorFail) {
  const MemoryStudy m =
      memory_study({.length = 2, .windows = {0, 2, 3}, .runs = 3, .episodes = 2000, .threads = 2});
  // V* = 4 γ^(L+2) with γ = 0.98; a window of k ≤ L misses the sign: at most half of it.
  EXPECT_NEAR(m.optimum, 4.0 * std::pow(0.98, 4), 1e-12);
  ASSERT_EQ(m.rows.size(), 3u);
  EXPECT_LE(m.rows[0].mean_value, m.blind_bound + 1e-9);
  EXPECT_LE(m.rows[1].mean_value, m.blind_bound + 1e-9);
  EXPECT_EQ(m.rows[2].optimal_runs, 3);
  EXPECT_NEAR(m.rows[2].mean_value, m.optimum, 1e-9);
  // The same numbers on one thread.
  const MemoryStudy one =
      memory_study({.length = 2, .windows = {0, 2, 3}, .runs = 3, .episodes = 2000, .threads = 1});
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].mean_value, m.rows[i].mean_value);
  }
}

TEST(LessonPomdp, ComparisonAgainstExactReturns) {
  const std::vector<ComparisonRow> rows = solver_comparison({.episodes = 40,
                                                             .mcts_episodes = 2,
                                                             .mcts_iterations = 200,
                                                             .tiger_epsilon = 1e-4,
                                                             .maze_expansions = 5});
  ASSERT_EQ(rows.size(), 15u);
  auto row = [&](const std::string& problem, const std::string& method) {
    for (const ComparisonRow& r : rows) {
      if (r.problem == problem && r.method.rfind(method, 0) == 0) return r;
    }
    ADD_FAILURE() << problem << " / " << method;
    return ComparisonRow{};
  };
  // On tiger the most likely state opens a door at every step (at b = ½ it takes the first
  // state): −45 expected each step, −45 (1 − γ^60) / (1 − γ) in all, within 4 standard errors.
  const ComparisonRow mls = row("tiger", "most likely state");
  EXPECT_NEAR(mls.mean, -45.0 * (1.0 - std::pow(kGamma, 60)) / (1.0 - kGamma),
              4.0 * mls.standard_error);
  // QMDP and the exact policy act alike on every belief listening reaches, and the episodes share
  // their random numbers: the same returns.
  EXPECT_EQ(row("tiger", "QMDP").mean, row("tiger", "exact").mean);
  // Heaven and hell: exact and PBVI ask and earn the optimum; QMDP earns 0.
  const double best = -0.1 * kGamma + std::pow(kGamma, 6);
  EXPECT_NEAR(row("heaven and hell", "exact").mean, best, 1e-12);
  EXPECT_NEAR(row("heaven and hell", "PBVI").mean, best, 1e-12);
  EXPECT_DOUBLE_EQ(row("heaven and hell", "QMDP").mean, 0.0);
  // The maze: PBVI is within 3 standard errors of QMDP or better (both reach the goal in a few
  // steps), and both beat the horizon-3 exact policy, which gives up.
  EXPECT_GT(row("maze", "PBVI").mean, row("maze", "exact").mean);
  EXPECT_GT(row("maze", "PBVI").mean,
            row("maze", "QMDP").mean - 3.0 * row("maze", "QMDP").standard_error);
}

TEST(LessonPomdp, ComparisonTakesMoreProblems) {
  // The crying baby (Algorithms for Decision Making, F.7) from its shipped file: five more rows
  // named after it, exact value iteration first (to horizon 30 at most, γ = 0.9).
  const std::vector<ComparisonRow> rows =
      solver_comparison({.episodes = 10,
                         .mcts_episodes = 1,
                         .mcts_iterations = 50,
                         .tiger_epsilon = 1e-3,
                         .more = {pomdp::embedded_pomdp("crying_baby")},
                         .maze_expansions = 3});
  ASSERT_EQ(rows.size(), 20u);
  EXPECT_EQ(rows[15].problem, "crying_baby");
  EXPECT_EQ(rows[15].method.rfind("exact", 0), 0u) << rows[15].method;
  EXPECT_EQ(rows[19].method, "belief MCTS");
}

}  // namespace
}  // namespace rl::lessons
