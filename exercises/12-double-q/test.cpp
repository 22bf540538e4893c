// Checks of exercise 12, from one update by hand to Figure 6.5.
#include <gtest/gtest.h>

#include <vector>

#include "core/rng.hpp"
#include "exercises/12-double-q/double_q_update.hpp"
#include "exercises/12-double-q/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/maximization_bias.hpp"
#include "tabular/double_q_learning.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/q_learning.hpp"

namespace rl::exercises {
namespace {

using mdp::ActionValues;
using mdp::Transition;

TEST(DoubleQUpdate, UpdatesOneTableOnACoinFlip) {
  Rng rng = make_rng(3);
  for (int i = 0; i < 20; ++i) {
    ActionValues q1 = ActionValues::Zero(3, 2);
    ActionValues q2 = ActionValues::Zero(3, 2);
    q1(0, 1) = 2.0;
    q2(0, 1) = -2.0;
    const Transition t{
        .state = 0, .action = 1, .reward = 1.0, .next = 2, .terminated = true, .truncated = false};
    // Terminal: target R = 1. Q1: 2 + 0.5·(1 − 2) = 1.5; Q2: −2 + 0.5·(1 − (−2)) = −0.5.
    const int table = double_q_update(q1, q2, t, {}, 0.5, 1.0, rng);
    ASSERT_TRUE(table == 1 || table == 2)
        << "returned " << table << hint("return the table updated: 1 or 2");
    if (table == 1) {
      EXPECT_NEAR(q1(0, 1), 1.5, 1e-12) << hint("Q1(S,A) moves α of the way to the target R");
      EXPECT_EQ(q2(0, 1), -2.0) << hint("on heads only Q1 changes: Q2 must stay as it was");
    } else {
      EXPECT_NEAR(q2(0, 1), -0.5, 1e-12) << hint("Q2(S,A) moves α of the way to the target R");
      EXPECT_EQ(q1(0, 1), 2.0) << hint("on tails only Q2 changes: Q1 must stay as it was");
    }
  }
}

TEST(DoubleQUpdate, TheCoinIsFair) {
  // 20,000 flips: the share of Q1 has a standard deviation of sqrt(0.25 / 20000) = 0.0035, and
  // the tolerance 0.02 is more than five of them.
  Rng rng = make_rng(11);
  ActionValues q1 = ActionValues::Zero(2, 1);
  ActionValues q2 = ActionValues::Zero(2, 1);
  const Transition t{
      .state = 0, .action = 0, .reward = 0.0, .next = 1, .terminated = true, .truncated = false};
  int ones = 0;
  const int flips = 20'000;
  for (int i = 0; i < flips; ++i) {
    if (double_q_update(q1, q2, t, {}, 0.1, 1.0, rng) == 1) ++ones;
  }
  EXPECT_NEAR(ones / static_cast<double>(flips), 0.5, 0.02) << hint(
      "each table should learn from half of the transitions: flip with rl::uniform01(rng) < 0.5 "
      "on every call");
}

TEST(DoubleQUpdate, OneTablePicksTheActionAndTheOtherValuesIt) {
  // In S′ = 1: Q1(S′,·) = 5, 1 and Q2(S′,·) = −2, 3. With R = 0, γ = 1, α = 1 and Q(S,A) = 0 the
  // updated entry becomes the bootstrap itself:
  //   Q1 updated: A* = argmax Q1 = 0, valued by Q2: Q2(S′,0) = −2   (max Q1 would give 5)
  //   Q2 updated: A* = argmax Q2 = 1, valued by Q1: Q1(S′,1) = 1    (max Q2 would give 3)
  Rng rng = make_rng(5);
  int seen[3] = {0, 0, 0};
  for (int i = 0; i < 40; ++i) {
    ActionValues q1 = ActionValues::Zero(2, 2);
    ActionValues q2 = ActionValues::Zero(2, 2);
    q1(1, 0) = 5.0;
    q1(1, 1) = 1.0;
    q2(1, 0) = -2.0;
    q2(1, 1) = 3.0;
    const Transition t{
        .state = 0, .action = 0, .reward = 0.0, .next = 1, .terminated = false, .truncated = false};
    const int table = double_q_update(q1, q2, t, std::vector<Action>{0, 1}, 1.0, 1.0, rng);
    ASSERT_TRUE(table == 1 || table == 2) << hint("return the table updated: 1 or 2");
    ++seen[table];
    if (table == 1) {
      ASSERT_NEAR(q1(0, 0), -2.0, 1e-12) << hint(
          "updating Q1: A* = argmax_a Q1(S′,a) is action 0, and its value comes from Q2: "
          "Q2(S′,0) = −2 (not a max of either table)");
    } else {
      ASSERT_NEAR(q2(0, 0), 1.0, 1e-12) << hint(
          "updating Q2: A* = argmax_a Q2(S′,a) is action 1, and its value comes from Q1: "
          "Q1(S′,1) = 1 (not a max of either table)");
    }
  }
  EXPECT_GT(seen[1], 0) << hint("in 40 flips Q1 should have been updated at least once");
  EXPECT_GT(seen[2], 0) << hint("in 40 flips Q2 should have been updated at least once");
}

TEST(DoubleQUpdate, TheArgMaxRunsOverTheLegalActionsOnly) {
  // In S′ = 1 only actions 1 and 2 are legal; the entries of action 0 (9 in both tables) are
  // unused. Q1(S′,·) = 9, −1, −3 and Q2(S′,·) = 9, −4, −6: Q1 picks 1 and Q2 values it at −4;
  // Q2 picks 1 and Q1 values it at −1. R = 0, γ = 0.5, α = 1: Q1 → −2, Q2 → −0.5.
  Rng rng = make_rng(8);
  for (int i = 0; i < 20; ++i) {
    ActionValues q1 = ActionValues::Zero(2, 3);
    ActionValues q2 = ActionValues::Zero(2, 3);
    q1(1, 0) = 9.0;
    q1(1, 1) = -1.0;
    q1(1, 2) = -3.0;
    q2(1, 0) = 9.0;
    q2(1, 1) = -4.0;
    q2(1, 2) = -6.0;
    const Transition t{
        .state = 0, .action = 2, .reward = 0.0, .next = 1, .terminated = false, .truncated = false};
    const int table = double_q_update(q1, q2, t, std::vector<Action>{1, 2}, 1.0, 0.5, rng);
    const double v = table == 1 ? q1(0, 2) : q2(0, 2);
    ASSERT_NEAR(v, table == 1 ? -2.0 : -0.5, 1e-12)
        << "table " << table
        << hint(
               "the arg-max runs over next_actions, the actions legal in S′; γ multiplies the "
               "value");
  }
}

TEST(DoubleQUpdate, ATerminalNextStateHasNoValueAndATimeLimitIsNotTerminal) {
  Rng rng = make_rng(9);
  for (int i = 0; i < 20; ++i) {
    ActionValues q1 = ActionValues::Constant(2, 2, 4.0);  // S′'s rows hold 4s
    ActionValues q2 = ActionValues::Constant(2, 2, 4.0);
    q1(0, 0) = 0.0;
    q2(0, 0) = 0.0;
    Transition t{
        .state = 0, .action = 0, .reward = -1.0, .next = 1, .terminated = true, .truncated = false};
    // Terminal: target −1, and with α = 1 the entry becomes −1.
    int table = double_q_update(q1, q2, t, std::vector<Action>{0, 1}, 1.0, 1.0, rng);
    ASSERT_NEAR(table == 1 ? q1(0, 0) : q2(0, 0), -1.0, 1e-12) << hint(
        "after a terminal S′ (t.terminated) the target is R alone, whatever the tables hold "
        "for S′");
    // Cut by a time limit, not terminal: target −1 + 1·4 = 3.
    t.terminated = false;
    t.truncated = true;
    table = double_q_update(q1, q2, t, std::vector<Action>{0, 1}, 1.0, 1.0, rng);
    ASSERT_NEAR(table == 1 ? q1(0, 0) : q2(0, 0), 3.0, 1e-12) << hint(
        "t.truncated means the episode was stopped by a time limit, not that S′ is terminal: "
        "bootstrap as usual");
  }
}

// % of runs that went left from A, episode by episode, over `runs` runs of 300 episodes.
template <class Make>
std::vector<double> left_percent(int runs, std::uint64_t seed, const Make& make) {
  namespace mb = mdp::maximization_bias;
  std::vector<double> left(300, 0.0);
  for (int r = 0; r < runs; ++r) {
    mdp::MaximizationBiasEnv env;
    auto agent = make(env);
    Rng rng = make_rng(derive_seed(seed, static_cast<std::uint64_t>(r)));
    for (int e = 0; e < 300; ++e) {
      tabular::run_episode_with(env, agent, rng, [&](const tabular::StepInfo& i) {
        if (i.transition.state == mb::kA && i.transition.action == mb::kLeft) {
          left[static_cast<std::size_t>(e)] += 100.0 / runs;
        }
      });
    }
  }
  return left;
}

double mean_of(const std::vector<double>& y, int from, int to) {  // episodes from..to, 1-based
  double sum = 0.0;
  for (int e = from; e <= to; ++e) sum += y[static_cast<std::size_t>(e - 1)];
  return sum / (to - from + 1);
}

TEST(Figure6_5, DoubleQComesDownNearTheOptimalFivePercent) {
  // S&B Example 6.7 / Figure 6.5 (α = 0.1, ε = 0.1, B with 10 actions of N(−0.1, 1)):
  // Q-learning goes left from A most of the time in the first few dozen episodes, far above
  // the optimal 5% (ε/2, left only when exploring); Double Q-learning stays near it. 4000 runs:
  // each episode's % has a standard error of at most 0.8 points, so the means over episodes
  // 10-20 and 201-300 are held to ±4 points around the toolkit's Double Q (more than 3.5 standard
  // errors of the difference, should your draws differ from the toolkit's).
  const int runs = 4000;
  const std::vector<double> yours = left_percent(
      runs, 67, [](const mdp::Environment& env) { return StudentDoubleQ(env, 0.1, 1.0, 0.1); });
  const std::vector<double> toolkit = left_percent(runs, 67, [](const mdp::Environment& env) {
    return tabular::DoubleQLearning(env, {.alpha = 0.1, .gamma = 1.0, .epsilon = 0.1});
  });
  const std::vector<double> q_learning = left_percent(runs, 67, [](const mdp::Environment& env) {
    return tabular::QLearning(env, {.alpha = 0.1, .gamma = 1.0, .epsilon = 0.1});
  });
  EXPECT_NEAR(mean_of(yours, 10, 20), mean_of(toolkit, 10, 20), 4.0) << hint(
      "in episodes 10-20 Double Q should go left as seldom as the toolkit's (Q-learning: "
      "about 90%): is the action valued by the table that did not pick it?");
  EXPECT_LT(mean_of(yours, 10, 20), mean_of(q_learning, 10, 20) - 30.0)
      << hint("Double Q-learning should go left far less than Q-learning in episodes 10-20");
  EXPECT_NEAR(mean_of(yours, 201, 300), mean_of(toolkit, 201, 300), 4.0)
      << hint("by episodes 201-300 Double Q goes left not much more often than the optimal 5%");
}

}  // namespace
}  // namespace rl::exercises
