// Checks of exercise 05, from one backup by hand to Figure 4.1 and an exact linear solve.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "exercises/05-policy-evaluation/policy_evaluation.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/policy_evaluation.hpp"

namespace rl::exercises {
namespace {

using mdp::FiniteMdp;
using mdp::TabularPolicy;
using mdp::Values;

// States 0 and 1, and the terminal state 2. In 0: action 0 goes to 1 with reward 2; action 1 is
// a coin: back to 0 with reward 0, or into the terminal state with reward 10. In 1: action 0 ends
// the episode with reward −1.
FiniteMdp two_state_mdp() {
  mdp::MdpBuilder b(3, 2);
  b.add_transition(0, 0, 1.0, 1, 2.0);
  b.add_transition(0, 1, 0.5, 0, 0.0);
  b.add_transition(0, 1, 0.5, 2, 10.0);
  b.add_transition(1, 0, 1.0, 2, -1.0);
  b.set_terminal(2);
  return b.build();
}

// π(0|0) = 1/4, π(1|0) = 3/4, π(0|1) = 1.
TabularPolicy two_state_policy() {
  TabularPolicy pi(3, 2);
  pi.set(0, 0, 0.25);
  pi.set(0, 1, 0.75);
  pi.set(1, 0, 1.0);
  return pi;
}

// v_1 of Figure 4.1: −1 in every non-terminal state (and 0 in the two corners).
Values gridworld_v1() {
  Values v = Values::Constant(16, -1.0);
  v[0] = v[15] = 0.0;
  return v;
}

// v_π by a dense solve of (I − γP^π) v = r^π, built here from the outcomes: P^π(s,s') =
// Σ_a π(a|s) p(s'|s,a) over non-terminal s' (a terminal's value is 0), r^π(s) = Σ_a π(a|s) r(s,a).
Values exact_values(const FiniteMdp& mdp, const TabularPolicy& pi, double gamma) {
  const int n = mdp.num_states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  for (State s = 0; s < n; ++s) {
    for (Action act : mdp.legal_actions(s)) {
      for (const mdp::Outcome& o : mdp.outcomes(s, act)) {
        r[s] += pi.prob(s, act) * o.prob * o.reward;
        if (!o.terminal) a(s, o.next) -= gamma * pi.prob(s, act) * o.prob;
      }
    }
  }
  return a.fullPivLu().solve(r);
}

// Compares v with a table of the book, reporting the first state that differs (and how many do).
void expect_table(const Values& v, const std::vector<double>& book, double tolerance,
                  const std::string& what) {
  ASSERT_EQ(v.size(), static_cast<Eigen::Index>(book.size()))
      << hint("the values need one entry per state, the terminal ones included");
  int wrong = 0;
  State first = -1;
  for (State s = 0; s < static_cast<State>(book.size()); ++s) {
    if (!(std::abs(v[s] - book[static_cast<std::size_t>(s)]) <= tolerance)) {
      if (wrong++ == 0) first = s;
    }
  }
  if (wrong == 0) return;
  EXPECT_NEAR(v[first], book[static_cast<std::size_t>(first)], tolerance)
      << "state " << first << " (row " << first / 4 << ", column " << first % 4 << "), and "
      << wrong - 1 << " more of " << book.size() << " states" << hint(what);
}

TEST(ExpectedBackup, OneStateByHand) {
  // γ = 0.9, v = (1, 4, 0). q(0,0) = 2 + 0.9·4 = 5.6; q(0,1) = 0.5·(0 + 0.9·1) + 0.5·10 = 5.45
  // (the terminal successor adds its reward only); v'(0) = 0.25·5.6 + 0.75·5.45 = 5.4875.
  const FiniteMdp mdp = two_state_mdp();
  const Values v = (Values(3) << 1.0, 4.0, 0.0).finished();
  EXPECT_NEAR(expected_backup(mdp, two_state_policy(), v, 0.9, 0), 5.4875, 1e-12) << hint(
      "Σ_a π(a|s) Σ_s' p(s'|s,a) [r + γ v(s')]: weigh each action by π(a|s) and each "
      "outcome by its probability");
  // v'(1) = 1.0·(−1 + 0.9·0) = −1.
  EXPECT_NEAR(expected_backup(mdp, two_state_policy(), v, 0.9, 1), -1.0, 1e-12)
      << hint("state 1 has one action, into the terminal state with reward −1");
}

TEST(ExpectedBackup, Figure41FromV1) {
  // From v_1 (−1 everywhere but the corners), state (0,1) = 1: up bumps the wall and stays
  // (−1 + v_1(0,1) = −2), down to (1,1) (−2), left into the corner (−1 + 0), right to (0,2)
  // (−2): ¼(−2 − 2 − 1 − 2) = −1.75, the book's −1.7 at k = 2.
  const FiniteMdp mdp = mdp::small_gridworld_4_1();
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  EXPECT_NEAR(expected_backup(mdp, pi, gridworld_v1(), 1.0, 1), -1.75, 1e-12)
      << hint("each move costs −1, and the move into the corner adds no value after it");
  // State (1,1) = 5 has four non-terminal neighbours: ¼ · 4 · (−1 − 1) = −2.
  EXPECT_NEAR(expected_backup(mdp, pi, gridworld_v1(), 1.0, 5), -2.0, 1e-12)
      << hint("r + γ v(s') = −1 + (−1) for each of the four moves");
}

TEST(ExpectedBackup, TerminalSuccessorsAddNoValue) {
  // The same backups with nonsense in the terminal entries of v: the result must not change.
  const FiniteMdp grid = mdp::small_gridworld_4_1();
  Values v = gridworld_v1();
  v[0] = v[15] = 100.0;
  EXPECT_NEAR(expected_backup(grid, TabularPolicy::uniform(grid), v, 1.0, 1), -1.75, 1e-12) << hint(
      "a terminal successor counts as 0, whatever v holds there: skip v(s') when the "
      "outcome's terminal flag is set (no bootstrapping past the end of the episode)");
  const FiniteMdp small = two_state_mdp();
  const Values w = (Values(3) << 1.0, 4.0, 50.0).finished();
  EXPECT_NEAR(expected_backup(small, two_state_policy(), w, 0.9, 0), 5.4875, 1e-12)
      << hint("the coin's terminal outcome is worth its reward 10 only");
}

TEST(ExpectedBackup, TerminalStateIsZero) {
  const FiniteMdp mdp = mdp::small_gridworld_4_1();
  Values v = gridworld_v1();
  v[0] = 7.0;
  EXPECT_EQ(expected_backup(mdp, TabularPolicy::uniform(mdp), v, 1.0, 0), 0.0)
      << hint("a terminal state has no actions: its backup is 0, not the old v(s)");
}

TEST(IterativeEvaluation, SweepsUntilNothingChanges) {
  // A chain 0 → 1 → end with reward −1 a step, γ = 1, by hand: v_1 = (−1, −1), v_2 = (−2, −1),
  // v_3 = v_2 (Δ = 0 < θ): three sweeps, the third the one that finds nothing changes.
  mdp::MdpBuilder b(3, 1);
  b.add_transition(0, 0, 1.0, 1, -1.0).add_transition(1, 0, 1.0, 2, -1.0).set_terminal(2);
  const FiniteMdp mdp = b.build();
  const EvaluationRun run = iterative_evaluation(mdp, TabularPolicy::uniform(mdp), 1.0, 1e-6, 100);
  EXPECT_NEAR(run.values[0], -2.0, 1e-12) << hint("two steps of −1 from state 0");
  EXPECT_NEAR(run.values[1], -1.0, 1e-12) << hint("one step of −1 from state 1");
  EXPECT_EQ(run.values[2], 0.0) << hint("the terminal state keeps v = 0");
  EXPECT_EQ(run.sweeps, 3) << hint(
      "count every sweep, the last one too: the sweep with max |Δ| < θ is the third");
  EXPECT_TRUE(run.converged) << hint("converged = true when a sweep's max |Δ| is below θ");
}

TEST(IterativeEvaluation, FirstSweepsOfFigure41) {
  const FiniteMdp mdp = mdp::small_gridworld_4_1();
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  // k = 1: −1 everywhere but the corners (one move of −1, v_0 = 0 after it).
  const EvaluationRun k1 = iterative_evaluation(mdp, pi, 1.0, 1e-4, 1);
  expect_table(k1.values, {0, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 0}, 1e-12,
               "v_1 is −1 in every state: a synchronous sweep uses v_0 = 0 only (one array of "
               "new values, written into v only after the sweep)");
  EXPECT_EQ(k1.sweeps, 1) << hint("max_sweeps = 1 stops after one sweep");
  EXPECT_FALSE(k1.converged) << hint("stopped by max_sweeps with Δ = 1 > θ: not converged");
  // k = 2: −1.75 beside a corner (worked out in Figure41FromV1), ¼(4 · (−2)) = −2 elsewhere.
  expect_table(iterative_evaluation(mdp, pi, 1.0, 1e-4, 2).values,
               {0, -1.75, -2, -2, -1.75, -2, -2, -2, -2, -2, -2, -1.75, -2, -2, -1.75, 0}, 1e-12,
               "Figure 4.1, k = 2 (the book rounds −1.75 to −1.7); each v_2(s) from v_1 alone");
  // k = 3: the book's table to its one decimal (e.g. v_3(0,1) = ¼(−2.75 − 3 − 1 − 3) = −2.4375).
  expect_table(
      iterative_evaluation(mdp, pi, 1.0, 1e-4, 3).values,
      {0, -2.4, -2.9, -3.0, -2.4, -2.9, -3.0, -2.9, -2.9, -3.0, -2.9, -2.4, -3.0, -2.9, -2.4, 0},
      0.05 + 1e-9, "Figure 4.1, k = 3");
}

TEST(IterativeEvaluation, Figure41AtTenAndInfinity) {
  const FiniteMdp mdp = mdp::small_gridworld_4_1();
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  // The book's k = 10 to one decimal.
  expect_table(
      iterative_evaluation(mdp, pi, 1.0, 1e-4, 10).values,
      {0, -6.1, -8.4, -9.0, -6.1, -7.7, -8.4, -8.4, -8.4, -8.4, -7.7, -6.1, -9.0, -8.4, -6.1, 0},
      0.05 + 1e-9, "Figure 4.1, k = 10");
  // k = ∞: whole numbers in the book. Stopping at max |Δ| < 1e-10 leaves an error below
  // θ/(1 − ρ) ≈ 3e-9 (ρ ≈ 0.97, the spectral radius of P^π), well inside 1e-6.
  const EvaluationRun run = iterative_evaluation(mdp, pi, 1.0, 1e-10, 100'000);
  EXPECT_TRUE(run.converged) << hint("with θ = 1e-10 the sweeps converge in under 1000 sweeps");
  expect_table(run.values,
               {0, -14, -20, -22, -14, -18, -20, -20, -20, -20, -18, -14, -22, -20, -14, 0}, 1e-6,
               "Figure 4.1, k = ∞: v_π of the random policy");
}

TEST(IterativeEvaluation, AgreesWithTheExactLinearSolve) {
  // v_π = (I − γP^π)⁻¹ r^π (eq. 4.4), solved densely here. After a sweep with max |Δ| < θ = 1e-12
  // the error is below γθ/(1 − γ) = 9e-12 for γ = 0.9 (and about 3e-11 on Figure 4.1).
  const FiniteMdp grid41 = mdp::small_gridworld_4_1();
  const TabularPolicy uniform41 = TabularPolicy::uniform(grid41);
  const EvaluationRun r41 = iterative_evaluation(grid41, uniform41, 1.0, 1e-12, 100'000);
  EXPECT_LT((r41.values - exact_values(grid41, uniform41, 1.0)).lpNorm<Eigen::Infinity>(), 1e-8)
      << hint("the fixed point of the sweeps is v_π: (I − γP^π) v = r^π");

  // Example 3.5's gridworld, γ = 0.9, and a policy that is not uniform: up 0.7, the others 0.1.
  const FiniteMdp grid35 = mdp::sutton_barto_gridworld_3_5();
  TabularPolicy pi(grid35.num_states(), grid35.num_actions());
  for (State s = 0; s < grid35.num_states(); ++s) {
    for (Action a : grid35.legal_actions(s)) pi.set(s, a, a == 0 ? 0.7 : 0.1);
  }
  const EvaluationRun r35 = iterative_evaluation(grid35, pi, 0.9, 1e-12, 100'000);
  EXPECT_LT((r35.values - exact_values(grid35, pi, 0.9)).lpNorm<Eigen::Infinity>(), 1e-8)
      << hint("with γ = 0.9 each outcome's v(s') is multiplied by γ, and each action by π(a|s)");
}

TEST(IterativeEvaluation, StopsWhereTheToolkitStops) {
  // The toolkit's evaluate_policy on the same input: θ = 1e-4 stops Figure 4.1 after 173 sweeps.
  const FiniteMdp mdp = mdp::small_gridworld_4_1();
  const TabularPolicy pi = TabularPolicy::uniform(mdp);
  const tabular::EvaluationResult toolkit = tabular::evaluate_policy(mdp, pi, {.theta = 1e-4});
  const EvaluationRun run = iterative_evaluation(mdp, pi, 1.0, 1e-4, 100'000);
  EXPECT_EQ(run.sweeps, toolkit.sweeps) << hint(
      "stop after the first synchronous sweep whose largest change max_s |v_{k+1}(s) − v_k(s)| is "
      "below θ (in-place sweeps stop sooner; the sum of the changes, later)");
  EXPECT_TRUE(run.converged) << hint("the run ended because max |Δ| < θ");
  EXPECT_LT((run.values - toolkit.values).lpNorm<Eigen::Infinity>(), 1e-9)
      << hint("the values after the last sweep, the same sweeps as the toolkit's");
  // A cap of 5 sweeps stops before θ is reached.
  const EvaluationRun capped = iterative_evaluation(mdp, pi, 1.0, 1e-4, 5);
  EXPECT_EQ(capped.sweeps, 5) << hint("never sweep more than max_sweeps times");
  EXPECT_FALSE(capped.converged) << hint("stopped by max_sweeps: converged = false");
}

}  // namespace
}  // namespace rl::exercises
