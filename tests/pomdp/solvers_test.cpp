// Exact value iteration, PBVI, QMDP and the most-likely-state heuristic on tiger, against the
// α-vectors computed by hand and against each other.
#include "pomdp/exact_value_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pomdp/alpha_vectors.hpp"
#include "pomdp/heaven_hell.hpp"
#include "pomdp/most_likely_state.hpp"
#include "pomdp/pbvi.hpp"
#include "pomdp/problems.hpp"
#include "pomdp/qmdp.hpp"

namespace rl::pomdp {
namespace {

Belief left_belief(double p) {
  Belief b(2);
  b << p, 1.0 - p;
  return b;
}

// Tiger solved by exact value iteration to sup |V_t − V_{t−1}| ≤ 1e-7 (about 330 backups, 9 vectors
// at the end). Each test runs in a process of its own, so one test checks the converged solution
// and the others compare against its value at b = ½, 19.371368 (asserted there).
const ExactValueIterationResult& converged_tiger() {
  static const ExactValueIterationResult r = exact_value_iteration(tiger(), {.epsilon = 1e-7});
  return r;
}
constexpr double kTigerValueAtHalf = 19.371368;

// Each expected (α(left), α(right), action) has one vector in v within 1e-9, and nothing else.
void expect_vectors(const ValueFunction& v, const std::vector<std::array<double, 3>>& expected) {
  ASSERT_EQ(v.size(), static_cast<int>(expected.size()));
  for (const auto& e : expected) {
    const bool found = std::any_of(v.vectors.begin(), v.vectors.end(), [&](const AlphaVector& x) {
      return std::abs(x.alpha(0) - e[0]) < 1e-9 && std::abs(x.alpha(1) - e[1]) < 1e-9 &&
             x.action == static_cast<Action>(e[2]);
    });
    EXPECT_TRUE(found) << "(" << e[0] << ", " << e[1] << ") action " << e[2];
  }
}

TEST(ExactValueIteration, TigerHorizonOneAndTwoByHand) {
  const FinitePomdp p = tiger();  // actions: 0 listen, 1 open-left, 2 open-right
  const ExactValueIterationResult r =
      exact_value_iteration(p, {.horizon = 2, .epsilon = 0.0, .keep_history = true});
  ASSERT_EQ(r.history.size(), 3u);
  // Horizon 1: the rewards themselves.
  expect_vectors(r.history[1], {{-1, -1, 0}, {-100, 10, 1}, {10, -100, 2}});
  // Horizon 2, α(s) = R(s,a) + γ Σ_s′ T(s′|s,a) Σ_o Z(o|s′,a) α_o(s′) with γ = 0.95:
  //  listen, then listen whatever is heard:      −1 + 0.95·(−1)                     = −1.95
  //  listen, then open right on hear-left and listen on hear-right:
  //    α(left)  = −1 + 0.95·(0.85·10 + 0.15·(−1))       = 6.9325
  //    α(right) = −1 + 0.95·(0.15·(−100) + 0.85·(−1))   = −16.0575
  //  and its mirror (open left on hear-right);
  //  open a door, then listen (the door resets the tiger, so nothing is known):
  //    open-left:  (−100 + 0.95·(−1), 10 + 0.95·(−1)) = (−100.95, 9.05), and its mirror.
  // Every other plan (listen then open regardless, or open twice) is below these everywhere.
  expect_vectors(r.history[2], {{-1.95, -1.95, 0},
                                {6.9325, -16.0575, 0},
                                {-16.0575, 6.9325, 0},
                                {-100.95, 9.05, 1},
                                {9.05, -100.95, 2}});
}

TEST(ExactValueIteration, TigerConvergedValueThresholdsAndFixedPoint) {
  const FinitePomdp p = tiger();
  const ExactValueIterationResult& r = converged_tiger();
  ASSERT_TRUE(r.converged);
  // The optimal value of tiger at b = (½, ½) with γ = 0.95 is 19.37 (the value reported for it
  // in the POMDP literature, e.g. Cassandra's tiger results).
  EXPECT_NEAR(r.value.value(left_belief(0.5)), 19.37, 0.01);
  // Listen in the middle, open the door away from the tiger when fairly sure; symmetric.
  const std::vector<EnvelopePiece> pieces =
      envelope_on_segment(r.value, left_belief(0.0), left_belief(1.0));
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].action, 1);  // b(left) near 0: open left
  EXPECT_EQ(pieces[1].action, 0);  // listen
  EXPECT_EQ(pieces[2].action, 2);  // b(left) near 1: open right
  EXPECT_NEAR(pieces[0].end, 1.0 - pieces[2].begin, 1e-6);
  // The value's own breakpoints: at a threshold the two regions' vectors are equal.
  const double t = pieces[2].begin;
  const Eigen::VectorXd& listen = r.value.vectors[static_cast<std::size_t>(pieces[1].vector)].alpha;
  EXPECT_GT(t, 0.85);    // one listen (b = 0.85) is not enough to open
  EXPECT_LT(t, 0.9698);  // two consistent listens are
  EXPECT_LE(listen.dot(left_belief(t)), r.value.value(left_belief(t)) + 1e-9);
  EXPECT_NEAR(r.value.value(left_belief(0.5)), kTigerValueAtHalf, 1e-5);
  // The converged V is (nearly) a fixed point: one more backup moves it by at most about 1e-7,
  // checked on a grid of beliefs.
  const ValueFunction next = exact_backup(p, r.value);
  for (int i = 0; i <= 20; ++i) {
    const Belief b = left_belief(i / 20.0);
    EXPECT_NEAR(next.value(b), r.value.value(b), 1e-6) << "b(left) = " << i / 20.0;
  }
}

TEST(ExactValueIteration, HeavenAndHellAsksThePriestAtHorizonSeven) {
  // The shortest plan that asks and reaches heaven: down, ask (−0.1 after one step), up, up, up,
  // left, left into heaven (+1 on the 7th step): −0.1 γ + γ⁶ = 0.640092. Without asking every
  // exit is a coin flip worth 0. The candidate vectors here are nearly parallel, which is what
  // the simplex's pivoting rule must survive.
  const HeavenHell hh = heaven_hell();
  const ExactValueIterationResult r =
      exact_value_iteration(hh.pomdp, {.horizon = 7, .epsilon = 0.0});
  ASSERT_FALSE(r.exploded);
  EXPECT_NEAR(r.value.value(hh.pomdp.initial_belief()), -0.1 * 0.95 + std::pow(0.95, 6), 1e-12);
  EXPECT_EQ(r.value.action(hh.pomdp.initial_belief()), kHeavenHellDown);
  // At horizon 6 heaven is out of reach after asking, so nothing beats 0.
  const ExactValueIterationResult six =
      exact_value_iteration(hh.pomdp, {.horizon = 6, .epsilon = 0.0});
  EXPECT_NEAR(six.value.value(hh.pomdp.initial_belief()), 0.0, 1e-12);
}

TEST(Pbvi, WithinOnePercentOfExactOnTiger) {
  const FinitePomdp p = tiger();
  const double exact = kTigerValueAtHalf;  // asserted in TigerConvergedValueThresholdsAndFixedPoint
  const PbviResult r = pbvi(p, {.expansions = 6, .backups = 500});
  const double v = r.value.value(p.initial_belief());
  EXPECT_NEAR(v, exact, 0.01 * std::abs(exact));
  EXPECT_LE(v, exact + 1e-5);  // a lower bound
  EXPECT_GT(r.beliefs.size(), 1u);
}

TEST(Pbvi, BackupAtOneBeliefMatchesTheExactBackup) {
  // With B = {b}, the point-based backup of V gives the exact backup's best vector at b.
  const FinitePomdp p = tiger();
  const ValueFunction v1 = exact_value_iteration(p, {.horizon = 1, .epsilon = 0.0}).value;
  const ValueFunction v2 = exact_backup(p, v1);
  for (double q : {0.1, 0.5, 0.8, 0.95}) {
    const Belief b = left_belief(q);
    const ValueFunction pb = point_based_backup(p, v1, {b});
    ASSERT_EQ(pb.size(), 1);
    EXPECT_NEAR(pb.value(b), v2.value(b), 1e-12) << q;
  }
}

TEST(Qmdp, TigerByHandAndOptimistic) {
  // The fully observed tiger: open the safe door every step, V_MDP = 10 / (1 − 0.95) = 200;
  // Q(left, listen) = −1 + 0.95·200 = 189, Q(left, open-right) = 10 + 190 = 200,
  // Q(left, open-left) = −100 + 190 = 90.
  const FinitePomdp p = tiger();
  const QmdpSolution q = qmdp(p);
  EXPECT_NEAR(q.q(0, 0), 189.0, 1e-6);
  EXPECT_NEAR(q.q(0, 2), 200.0, 1e-6);
  EXPECT_NEAR(q.q(0, 1), 90.0, 1e-6);
  // At b = ½ it listens (189 > ½·200 + ½·90 = 145), and its value is far above the exact one.
  EXPECT_EQ(q.value.action(left_belief(0.5)), 0);
  EXPECT_GT(q.value.value(left_belief(0.5)), kTigerValueAtHalf);
  // It opens once ½·… : 200 b + 90 (1 − b) > 189, i.e. b(left) > 0.9.
  EXPECT_EQ(q.value.action(left_belief(0.899)), 0);
  EXPECT_EQ(q.value.action(left_belief(0.901)), 2);
}

TEST(MostLikelyState, CommitsToTheTopState) {
  const FinitePomdp p = tiger();
  const MostLikelyState mls(qmdp(p).q);
  EXPECT_EQ(mls.most_likely(left_belief(0.6)), 0);
  EXPECT_EQ(mls.act(left_belief(0.6)), 2);  // sure the tiger is left: open right at once
  EXPECT_EQ(mls.act(left_belief(0.4)), 1);
  EXPECT_EQ(mls.most_likely(left_belief(0.5)), 0);  // the first of equals
}

TEST(AlphaVectors, PruneKeepsOnlyTheEnvelope) {
  std::vector<AlphaVector> v = {
      {Eigen::Vector2d(1, 0), 0},      {Eigen::Vector2d(0, 1), 1},
      {Eigen::Vector2d(0.9, 0.05), 2},  // below the envelope, dominated by no one vector
      {Eigen::Vector2d(0.6, 0.6), 3},   // above ½ in the middle
      {Eigen::Vector2d(0.5, -1), 4},    // dominated by (1, 0)
      {Eigen::Vector2d(1, 0), 5}};      // a duplicate
  PruneStats stats;
  const std::vector<AlphaVector> kept = prune(v, 1e-9, &stats);
  std::vector<Action> actions;
  for (const AlphaVector& a : kept) actions.push_back(a.action);
  std::sort(actions.begin(), actions.end());
  EXPECT_EQ(actions, (std::vector<Action>{0, 1, 3}));
  EXPECT_EQ(stats.candidates, 6);
  EXPECT_EQ(stats.dominated, 2);
  EXPECT_EQ(stats.filtered, 1);
}

TEST(AlphaVectors, WitnessAndDifference) {
  ValueFunction v{{{Eigen::Vector2d(1, 0), 0}, {Eigen::Vector2d(0, 1), 1}}};
  // (0.6, 0.6) beats max(b, 1 − b) by 0.1 at b = ½.
  const Witness w = find_witness(Eigen::Vector2d(0.6, 0.6), v.vectors);
  EXPECT_NEAR(w.delta, 0.1, 1e-12);
  EXPECT_NEAR(w.belief(0), 0.5, 1e-12);
  ValueFunction u = v;
  u.vectors.push_back({Eigen::Vector2d(0.6, 0.6), 2});
  EXPECT_NEAR(max_difference(u, v), 0.1, 1e-12);
  const std::vector<EnvelopePiece> pieces =
      envelope_on_segment(u, left_belief(0.0), left_belief(1.0));
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_NEAR(pieces[0].end, 0.4, 1e-12);
  EXPECT_NEAR(pieces[1].end, 0.6, 1e-12);
  EXPECT_EQ(pieces[1].action, 2);
}

TEST(PomdpSolvers, RejectBadOptions) {
  const FinitePomdp p = tiger();
  EXPECT_THROW(exact_value_iteration(p, {.horizon = -1}), InvalidOption);
  EXPECT_THROW(exact_value_iteration(p, {.prune_tolerance = 0.0}), InvalidOption);
  EXPECT_THROW(pbvi(p, {.backups = 0}), InvalidOption);
  EXPECT_THROW(pbvi(p, {.max_beliefs = 0}), InvalidOption);
  EXPECT_THROW(qmdp(p, {.theta = -1.0}), InvalidOption);
  EXPECT_THROW(qmdp(tiger({.gamma = 1.0})), InvalidOption);
  EXPECT_THROW(exact_value_iteration(tiger({.gamma = 1.0})), InvalidOption);
  EXPECT_NO_THROW(exact_value_iteration(tiger({.gamma = 1.0}), {.horizon = 3, .epsilon = 0.0}));
}

}  // namespace
}  // namespace rl::pomdp
