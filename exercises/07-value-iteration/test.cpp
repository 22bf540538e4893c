// Checks of exercise 07, from one backup of a tiny gambler by hand to Figure 4.3, a brute-force
// search over every policy, and the bold-play stakes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "exercises/07-value-iteration/value_iteration.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gambler.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::exercises {
namespace {

using mdp::FiniteMdp;
using mdp::Values;

// The gambler with goal 4 and p_h = 0.4: capital 0 … 4, stakes 1 … min(s, 4 − s).
FiniteMdp gambler4() {
  return mdp::gamblers_problem({.p_heads = 0.4, .goal = 4});
}

// v* of the gambler's problem by brute force: every deterministic policy (one stake per capital)
// evaluated by a dense solve of (I − P^π) v = r^π, γ = 1 (every policy ends: a run of heads
// reaches the goal), and the best value of each capital over all of them.
Values brute_force_gambler(double p, int goal) {
  const int n = goal + 1;
  std::vector<int> stake(static_cast<std::size_t>(n), 1);  // stake[s] for s = 1 … goal − 1
  Values best = Values::Constant(n, -1.0);
  best[0] = best[goal] = 0.0;
  while (true) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    for (int s = 1; s < goal; ++s) {
      const int win = s + stake[static_cast<std::size_t>(s)];
      const int lose = s - stake[static_cast<std::size_t>(s)];
      if (win == goal) {
        r[s] += p;  // +1 on reaching the goal, which is terminal (v = 0 after it)
      } else {
        a(s, win) -= p;
      }
      if (lose != 0) a(s, lose) -= 1.0 - p;
    }
    best = best.cwiseMax(Values(a.partialPivLu().solve(r)));
    // The next policy, counting in mixed radix: stake[s] runs over 1 … min(s, goal − s).
    int s = 1;
    while (s < goal && stake[static_cast<std::size_t>(s)] == std::min(s, goal - s)) {
      stake[static_cast<std::size_t>(s)] = 1;
      ++s;
    }
    if (s == goal) return best;
    ++stake[static_cast<std::size_t>(s)];
  }
}

TEST(OptimalityBackup, TinyGamblerByHand) {
  const FiniteMdp mdp = gambler4();
  // From v_0 = 0: in $2 the stake 2 wins the goal with 0.4 (reward 1), the stake 1 gets
  // 0.4·v(3) + 0.6·v(1) = 0, so max = 0.4; in $1 the only stake gives 0.4·v(2) + 0.6·0 = 0.
  const Values v0 = Values::Zero(5);
  EXPECT_NEAR(optimality_backup(mdp, v0, 1.0, 2), 0.4, 1e-12)
      << hint("the max over the stakes of Σ p [r + γ v(s')]: stake 2 reaches the goal, reward 1");
  EXPECT_NEAR(optimality_backup(mdp, v0, 1.0, 1), 0.0, 1e-12)
      << hint("from $1 with v_0 = 0 nothing can reach the goal in one flip");
  // From v_1 = (0, 0, 0.4, 0.4, 0): $1: 0.4·0.4 = 0.16; $3: 0.4·1 + 0.6·v_1(2) = 0.64;
  // $2: max(0.4·v_1(3) + 0.6·v_1(1), 0.4·1) = max(0.16, 0.4) = 0.4.
  const Values v1{{0.0, 0.0, 0.4, 0.4, 0.0}};
  EXPECT_NEAR(optimality_backup(mdp, v1, 1.0, 1), 0.16, 1e-12)
      << hint("$1 stakes 1: heads to $2 (v = 0.4) with 0.4, tails to $0 with 0.6");
  EXPECT_NEAR(optimality_backup(mdp, v1, 1.0, 3), 0.64, 1e-12)
      << hint("$3 stakes 1: heads wins the goal (reward 1), tails falls to $2 (v = 0.4)");
  EXPECT_NEAR(optimality_backup(mdp, v1, 1.0, 2), 0.4, 1e-12)
      << hint("the largest q over the stakes, not their sum or mean: max(0.16, 0.4)");
  // With γ = 0.9, $3: 0.4·1 + 0.6·0.9·0.4 = 0.616.
  EXPECT_NEAR(optimality_backup(mdp, v1, 0.9, 3), 0.616, 1e-12)
      << hint("γ multiplies v(s') only, not the reward: r + γ v(s')");
}

TEST(OptimalityBackup, TerminalStatesCountZero) {
  const FiniteMdp mdp = gambler4();
  const Values v{{5.0, 0.0, 0.0, 0.0, 5.0}};  // nonsense in the terminal entries
  EXPECT_NEAR(optimality_backup(mdp, v, 1.0, 2), 0.4, 1e-12) << hint(
      "$0 and $4 are terminal: v(s') counts as 0 there whatever v holds, so the stake 2 is worth "
      "0.4·(1 + 0) + 0.6·0 = 0.4");
  EXPECT_EQ(optimality_backup(mdp, v, 1.0, 0), 0.0)
      << hint("a terminal state has no actions: its backup is 0 (not −∞, the max of nothing)");
  EXPECT_EQ(optimality_backup(mdp, v, 1.0, 4), 0.0) << hint("the goal is terminal too: 0");
}

TEST(ValueIteration, TinyGamblerSweepByHand) {
  const FiniteMdp mdp = gambler4();
  // Sweep 1 from v_0 = 0, synchronous: v_1 = (0, 0, 0.4, 0.4, 0) (see TinyGamblerByHand).
  const ValueIterationRun one = value_iteration_sweeps(mdp, 1.0, 1e-10, 1);
  ASSERT_EQ(one.values.size(), 5) << hint("one value per state, $0 … $4");
  const std::vector<double> v1 = {0.0, 0.0, 0.4, 0.4, 0.0};
  for (State s = 0; s < 5; ++s) {
    EXPECT_NEAR(one.values[s], v1[static_cast<std::size_t>(s)], 1e-12)
        << "$" << s
        << hint(s == 0 || s == 4
                    ? "$0 and $4 are terminal: their value stays 0"
                    : "v_1 comes from v_0 alone: updating in place lets $3 see the new "
                      "v(2) = 0.4 and gives 0.64 after one sweep");
  }
  EXPECT_EQ(one.sweeps, 1) << hint("max_sweeps = 1 stops after one sweep");
  EXPECT_FALSE(one.converged) << hint("Δ = 0.4 ≥ θ after sweep 1: not converged");
  // v_2 = (0, 0.16, 0.4, 0.64, 0) is already v*, so sweep 3 changes nothing: 3 sweeps.
  const ValueIterationRun all = value_iteration_sweeps(mdp, 1.0, 1e-10, 1000);
  const std::vector<double> v_star = {0.0, 0.16, 0.4, 0.64, 0.0};
  for (State s = 0; s < 5; ++s) {
    EXPECT_NEAR(all.values[s], v_star[static_cast<std::size_t>(s)], 1e-12)
        << "$" << s
        << hint(s == 0 || s == 4 ? "$0 and $4 are terminal: their value stays 0"
                                 : "v*(1) = 0.4·v*(2) = 0.16, v*(2) = 0.4, v*(3) = 0.4 + 0.6·0.4");
  }
  EXPECT_EQ(all.sweeps, 3) << hint(
      "count every sweep, the last one too: sweep 3 is the one that finds max |Δ| = 0 < θ");
  EXPECT_TRUE(all.converged) << hint("converged = true when a sweep's max |Δ| is below θ");
}

TEST(ValueIteration, Figure43FirstSweeps) {
  // Goal 100, p_h = 0.4, by hand. Sweep 1: only a capital of 50 or more can reach 100 in one
  // flip (stake 100 − s ≤ s), so v_1 = 0.4 there and 0 below. Sweep 2: 0.64 from 75 (bet to 100;
  // tails leaves 2s − 100 ≥ 50, worth 0.4), 0.4 on 50 … 74, 0.16 on 25 … 49 (bet s: heads
  // reaches 2s ≥ 50), 0 below 25. The book's upper panel shows these steps.
  const FiniteMdp mdp = mdp::gamblers_problem({.p_heads = 0.4, .goal = 100});
  const Values v1 = value_iteration_sweeps(mdp, 1.0, 0.0, 1).values;
  const Values v2 = value_iteration_sweeps(mdp, 1.0, 0.0, 2).values;
  ASSERT_EQ(v1.size(), 101) << hint("one value per capital, $0 … $100");
  int wrong1 = 0;
  int wrong2 = 0;
  for (State s = 1; s < 100; ++s) {
    const double book1 = s >= 50 ? 0.4 : 0.0;
    const double book2 = s >= 75 ? 0.64 : s >= 50 ? 0.4 : s >= 25 ? 0.16 : 0.0;
    if (!(std::abs(v1[s] - book1) <= 1e-12) && wrong1++ == 0) {
      ADD_FAILURE() << "sweep 1, $" << s << ": " << v1[s] << ", expected " << book1
                    << hint(
                           "v_1(s) = 0.4 exactly when s ≥ 50 can stake 100 − s; θ = 0 must not "
                           "stop the sweeps early");
    }
    if (!(std::abs(v2[s] - book2) <= 1e-12) && wrong2++ == 0) {
      ADD_FAILURE() << "sweep 2, $" << s << ": " << v2[s] << ", expected " << book2
                    << hint("v_2 from v_1 alone (synchronous sweeps): steps at 25, 50 and 75");
    }
  }
}

TEST(ValueIteration, MatchesBruteForceOnAGoalOfTen) {
  // Every one of the 1·2·3·4·5·4·3·2·1 = 2880 policies of the goal-10 gambler solved exactly; v*
  // is the best of them in every capital. Value iteration to θ = 1e-12 is within 1e-9 of it.
  for (double p : {0.4, 0.25, 0.55}) {
    const FiniteMdp mdp = mdp::gamblers_problem({.p_heads = p, .goal = 10});
    const ValueIterationRun run = value_iteration_sweeps(mdp, 1.0, 1e-12, 100'000);
    EXPECT_TRUE(run.converged) << "p_h = " << p << hint("the sweeps should reach θ = 1e-12");
    EXPECT_LT((run.values - brute_force_gambler(p, 10)).lpNorm<Eigen::Infinity>(), 1e-9)
        << "p_h = " << p
        << hint(
               "v* is the value of the best policy in every state: the max over the stakes in "
               "each backup, until nothing changes");
  }
}

TEST(ValueIteration, Figure43OptimalValues) {
  const FiniteMdp mdp = mdp::gamblers_problem({.p_heads = 0.4, .goal = 100});
  const ValueIterationRun run = value_iteration_sweeps(mdp, 1.0, 1e-10, 100'000);
  EXPECT_TRUE(run.converged) << hint("the sweeps reach θ = 1e-10 in well under 100 sweeps");
  // v*(s) is the probability of reaching $100. Bold play: from $50 one flip (p_h), from $25 two
  // heads (p_h²), from $75 heads, or tails and then heads from $50 (p_h + (1 − p_h) p_h).
  EXPECT_NEAR(run.values[50], 0.4, 1e-8) << hint("v*(50) = p_h: stake everything once");
  EXPECT_NEAR(run.values[25], 0.16, 1e-8) << hint("v*(25) = p_h² = 0.16");
  EXPECT_NEAR(run.values[75], 0.64, 1e-8) << hint("v*(75) = 0.4 + 0.6 · 0.4 = 0.64");
  // The shape of the book's final value function: more capital is never worse ($1 … $99; the
  // goal itself is terminal, v = 0).
  for (State s = 1; s < 99; ++s) {
    ASSERT_LE(run.values[s], run.values[s + 1] + 1e-12)
        << "$" << s << hint("v* grows with the capital (Figure 4.3, the final value function)");
  }
  // The same sweeps as the toolkit's value iteration on the same problem.
  const tabular::ValueIterationResult toolkit =
      tabular::value_iteration(mdp, {.gamma = 1.0, .theta = 1e-10});
  EXPECT_EQ(run.sweeps, toolkit.sweeps) << hint(
      "stop after the first synchronous sweep whose largest change is below θ, counting it");
}

TEST(ValueIteration, BoldPlayIsAnOptimalStake) {
  // For p_h < 1/2 bold play, the stake min(s, 100 − s), is optimal at every capital (Dubins and
  // Savage; the book's Figure 4.3 stakes 25 at $25, 50 at $50 and 25 at $75). Its values, by an
  // exact solve of the bold policy, must be v*; and with the tie tolerance 1e-9 of the lesson
  // the bold stake is among the optimal stakes greedy w.r.t. your v*.
  const FiniteMdp mdp = mdp::gamblers_problem({.p_heads = 0.4, .goal = 100});
  const ValueIterationRun run = value_iteration_sweeps(mdp, 1.0, 1e-10, 100'000);
  std::vector<Action> bold(101, 1);
  for (int s = 1; s < 100; ++s) bold[static_cast<std::size_t>(s)] = std::min(s, 100 - s);
  const Values v_bold =
      tabular::evaluate_policy_exact(mdp, mdp::TabularPolicy::deterministic(mdp, bold), 1.0);
  EXPECT_LT((run.values - v_bold).lpNorm<Eigen::Infinity>(), 1e-8)
      << hint("v* equals the value of bold play, (I − P^bold)⁻¹ r^bold, for p_h = 0.4");
  const tabular::ActionSets stakes = tabular::improve_policy(mdp, run.values, 1.0, 1e-9).actions;
  for (int s : {25, 50, 75}) {
    EXPECT_TRUE(stakes.contains(s, std::min(s, 100 - s)))
        << "$" << s << hint("the bold stake of Figure 4.3 must be greedy w.r.t. your v*");
  }
  int missing = 0;
  for (int s = 1; s < 100; ++s) missing += stakes.contains(s, std::min(s, 100 - s)) ? 0 : 1;
  EXPECT_EQ(missing, 0) << hint("bold play is optimal at every capital when p_h < 1/2");
}

}  // namespace
}  // namespace rl::exercises
