// lesson-mc's sections against the book (S&B chapter 5) and against exact solutions.
#include "lessons/lesson_mc.hpp"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "mdp/blackjack.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/reachability.hpp"

namespace rl::lessons {
namespace {

namespace bj = mdp::blackjack;

const BlackjackExact& exact() {
  static const BlackjackExact b = blackjack_exact(1.0);
  return b;
}

TEST(LessonMcExact, Example54StateValueIsTheBooks) {
  // Example 5.4: "the value of this state under the target policy is approximately −0.27726
  // (this was determined by separately generating one-hundred million episodes using the target
  // policy)". The mean of 10^8 returns in [−1, 1] has a standard error of at most 0.0001, so the
  // exact value lies within 0.0004 of it.
  EXPECT_NEAR(exact().v_stick20(bj::encode(13, 2, true)), -0.27726, 4e-4);
}

TEST(LessonMcExact, OptimalPolicyIsFigure52) {
  // Figure 5.2, π*: the lowest sum from which it sticks, for the dealer showing A, 2, ..., 10
  // (it sticks on every higher sum and hits below).
  constexpr std::array<int, 10> usable = {19, 18, 18, 18, 18, 18, 18, 18, 19, 19};
  constexpr std::array<int, 10> no_usable = {17, 13, 13, 12, 12, 12, 17, 17, 17, 17};
  const mdp::ActionValues& q = exact().optimal.q;
  for (int dealer = 1; dealer <= 10; ++dealer) {
    for (int sum = 12; sum <= 21; ++sum) {
      for (const bool ace : {true, false}) {
        const int from = (ace ? usable : no_usable)[static_cast<std::size_t>(dealer - 1)];
        const State s = bj::encode(sum, dealer, ace);
        const Action best = q(s, bj::kStick) > q(s, bj::kHit) ? bj::kStick : bj::kHit;
        EXPECT_EQ(best, sum >= from ? bj::kStick : bj::kHit)
            << "sum " << sum << ", dealer " << dealer << (ace ? ", usable ace" : ", no usable ace");
      }
    }
  }
}

TEST(LessonMcFigure51, FirstVisitErrorFallsLikeOneOverTheRootOfTheGames) {
  // 10,000 and then 100,000 games: the error of a sample mean shrinks like 1/√n, so the RMS
  // error over the 200 states falls by about √10 ≈ 3.2. The band [2.2, 4.5] allows for the few
  // rare states (a usable ace is dealt in about one game in twelve) that dominate the error.
  const PredictionFigure f = figure_5_1(exact(), {.episodes = 100'000, .seed = 1});
  EXPECT_EQ(f.early_games, 10'000);
  const double ratio = f.early_error.rms / f.late_error.rms;
  EXPECT_GT(ratio, 2.2);
  EXPECT_LT(ratio, 4.5);
  // About 500 games per state after 100,000 games, returns in [−1, 1]: a standard error of at
  // most 0.045 a state, so an RMS error below 0.1 and above 0.01 (a sample mean is not exact).
  EXPECT_LT(f.late_error.rms, 0.1);
  EXPECT_GT(f.late_error.rms, 0.01);
  // Figure 5.1's shape: sticking on 20 is worth far more than hitting on 19.
  EXPECT_GT(f.late(bj::encode(20, 5, false)), 0.5);
  EXPECT_LT(f.late(bj::encode(19, 5, false)), -0.5);
}

TEST(LessonMcFigure51, TracesTheFirstGamesWithoutChangingTheNumbers) {
  const PredictionFigure plain = figure_5_1(exact(), {.episodes = 2'000, .seed = 3});
  const PredictionFigure traced =
      figure_5_1(exact(), {.episodes = 2'000, .seed = 3, .traced_games = 3});
  ASSERT_EQ(traced.traced.size(), 3U);
  EXPECT_TRUE(plain.traced.empty());
  EXPECT_EQ(plain.late, traced.late);
  // Each game updates its states once (first visit): the last update of a game is S_0's, whose
  // target, the return G_0, is the game's outcome: −1, 0 or +1.
  for (const std::vector<tabular::Update>& game : traced.traced) {
    ASSERT_FALSE(game.empty());
    const double g = game.back().target;
    EXPECT_TRUE(g == -1.0 || g == 0.0 || g == 1.0) << g;
  }
}

TEST(LessonMcFigure52, ExploringStartsFindsPiStarUpToNearTies) {
  // The book's 500,000 games: about 1,250 exploring starts for each of the 400 (state, action)
  // pairs, so a mean return has a standard error of about 0.03, and it also averages the returns
  // of the early, worse policies (π₀ sticks only on 20). The states where MC ES differs from π*
  // are those whose two actions lie within about 4 standard errors, 0.12, of each other.
  const EsFigure es = figure_5_2(exact(), {.episodes = 500'000, .seed = 1});
  EXPECT_GE(es.agree, 190);
  EXPECT_LT(es.worst_gap, 0.12);
  EXPECT_LT(es.error.rms, 0.03);
  // Wherever the exact values of the two actions differ by 0.12 or more, π is π*'s action.
  const mdp::ActionValues& q = exact().optimal.q;
  int clear = 0;
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    const double gap = q(s, bj::kStick) - q(s, bj::kHit);
    if (std::abs(gap) < 0.12) continue;
    ++clear;
    EXPECT_EQ(es.policy[static_cast<std::size_t>(s)], gap > 0 ? bj::kStick : bj::kHit)
        << "state " << s << ", gap " << gap;
  }
  EXPECT_GT(clear, 150);  // most states are not near-ties
}

TEST(LessonMcControl, GreedyPoliciesComeCloseToPiStarAndNoneBeatsIt) {
  const McSettings settings{.episodes = 500'000, .seed = 1};
  const EsFigure es = figure_5_2(exact(), settings);
  const ControlComparison c = control_comparison(exact(), es, settings);
  ASSERT_EQ(c.rows.size(), 3U);
  EXPECT_EQ(c.rows[0].name, "MC ES (exploring starts)");
  EXPECT_TRUE(std::isnan(c.rows[0].j_played));
  for (const ControlRow& row : c.rows) {
    // No policy beats π*; each greedy policy, judged exactly, loses at most 0.01 a game to it
    // (Figure 5.2's "near-ties" cost little).
    EXPECT_LE(row.j_greedy, exact().j_star + 1e-12) << row.name;
    EXPECT_GT(row.j_greedy, exact().j_star - 0.01) << row.name;
    EXPECT_GT(row.j_greedy, exact().j_random + 0.2) << row.name;
  }
  // The ε-soft policies that played the games lose more than their greedy parts: with ε = 0.1 a
  // random move is made at about one decision in twenty that matters.
  for (const std::size_t i : {1U, 2U}) {
    EXPECT_LT(c.rows[i].j_played, c.rows[i].j_greedy - 0.01) << c.rows[i].name;
  }
}

TEST(LessonMcFigure53, WeightedImportanceSamplingHasTheLowerErrorEarly) {
  const McSettings settings{.runs = 100, .is_episodes = 1'000, .seed = 1, .threads = 2};
  const IsFigure f = figure_5_3(exact(), settings);
  EXPECT_EQ(f.start, bj::encode(13, 2, true));
  EXPECT_NEAR(f.exact, -0.27726, 4e-4);
  ASSERT_EQ(f.ordinary.size(), 1'000U);
  // Figure 5.3: weighted IS far below ordinary IS over the first episodes (later the two meet,
  // and with 100 runs either may be the lower at a given n).
  for (const std::size_t n : {1U, 3U, 10U}) {
    EXPECT_LT(f.weighted[n - 1], f.ordinary[n - 1]) << "after " << n << " episodes";
  }
  double ordinary = 0.0;
  double weighted = 0.0;
  for (std::size_t n = 0; n < 30; ++n) {
    ordinary += f.ordinary[n];
    weighted += f.weighted[n];
  }
  EXPECT_LT(2.0 * weighted, ordinary) << "the first 30 episodes";
  // Both errors fall like 1/n: from episode 10 to 1,000 by well over a factor of 20 (100 for an
  // exact 1/n; the mean over 100 runs of a heavy-tailed squared error is itself noisy).
  EXPECT_LT(f.weighted[999], f.weighted[9] / 20.0);
  EXPECT_LT(f.ordinary[999], f.ordinary[9] / 20.0);
  // The weighted estimate is a weighted mean of returns in [−1, 1], so its squared error is at
  // most (1 + 0.28)² ≈ 1.64; ordinary IS multiplies returns by ρ up to 2^k and goes beyond.
  for (const double e : f.weighted) EXPECT_LE(e, 1.64);
}

TEST(LessonMcFigure53, SameCurvesOnOneAndTwoThreadsAndWhenTraced) {
  const IsFigure two = figure_5_3(exact(), {.runs = 6, .is_episodes = 200, .seed = 5});
  const IsFigure one =
      figure_5_3(exact(), {.runs = 6, .is_episodes = 200, .seed = 5, .threads = 1});
  const IsFigure traced = figure_5_3(
      exact(), {.runs = 6, .is_episodes = 200, .seed = 5, .threads = 2, .traced_games = 3});
  EXPECT_EQ(one.ordinary, two.ordinary);
  EXPECT_EQ(one.weighted, two.weighted);
  EXPECT_EQ(traced.weighted, two.weighted);
  ASSERT_EQ(traced.traced.size(), 3U);
  for (const IsGame& game : traced.traced) {
    // Every game starts at the state of Example 5.4 and ends in a terminal with −1, 0 or +1.
    ASSERT_FALSE(game.moves.empty());
    EXPECT_EQ(game.moves.front().first, traced.start);
    EXPECT_GE(game.end, bj::kDecisionStates);
    EXPECT_TRUE(game.reward == -1.0 || game.reward == 0.0 || game.reward == 1.0);
  }
}

TEST(LessonMcMap, ExploringStartsLearnsPiStarOnTheFourByFourGridworld) {
  // Example 4.1's gridworld: reward −1 a step, γ = 1, so v*(s) is minus the number of steps to
  // the nearest corner, by breadth-first search on the model.
  const mdp::FiniteMdp grid = mdp::small_gridworld_4_1();
  const MapComparison c = mc_on_map(grid, 100, 1.0, {.episodes = 20'000, .seed = 1});
  const std::vector<int> steps = mdp::steps_to_terminal(grid);
  EXPECT_EQ(c.decision_states, 14);
  for (State s = 0; s < grid.num_states(); ++s) {
    EXPECT_DOUBLE_EQ(c.exact.values(s), -steps[static_cast<std::size_t>(s)]) << "state " << s;
  }
  // From exploring starts every pair is tried often, so π(s) is optimal everywhere; the
  // on-policy greedy policy is optimal wherever ε-soft play visits enough, here everywhere too.
  EXPECT_EQ(c.exploring_starts.optimal, 14);
  EXPECT_EQ(c.on_policy.optimal, 14);
  for (State s = 0; s < grid.num_states(); ++s) {
    EXPECT_EQ(c.exploring_starts.tried[static_cast<std::size_t>(s)],
              !grid.legal_actions(s).empty());
  }
}

}  // namespace
}  // namespace rl::lessons
