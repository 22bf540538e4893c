#include "tabular/dp_backup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/sweep_model.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

using ::testing::HasSubstr;

// Three states, γ = 0.9, v = (4, 10, 99) with state 2 terminal (its 99 must count as 0):
//   s0, a0: p = 0.5 → s1 (r = 1), p = 0.5 → s2 (r = 3)    r(0,0) = 2
//   s0, a1: p = 1   → s0 (r = −1)                         r(0,1) = −1
//   s1, a0: p = 0.25 → s0 (r = 0), p = 0.75 → s1 (r = 2)  r(1,0) = 1.5
// By hand:
//   q(0,0) = 2 + 0.9·(0.5·10 + 0.5·0)   = 6.5
//   q(0,1) = −1 + 0.9·4                 = 2.6
//   q(1,0) = 1.5 + 0.9·(0.25·4 + 0.75·10) = 1.5 + 0.9·8.5 = 9.15
//   v'(0) = max(6.5, 2.6) = 6.5,  v'(1) = 9.15,  v'(2) = 0
mdp::FiniteMdp tiny_model() {
  mdp::MdpBuilder b(3, 2);
  b.add_transition(0, 0, 0.5, 1, 1.0).add_transition(0, 0, 0.5, 2, 3.0);
  b.add_transition(0, 1, 1.0, 0, -1.0);
  b.add_transition(1, 0, 0.25, 0, 0.0).add_transition(1, 0, 0.75, 1, 2.0);
  b.set_terminal(2).set_start(0);
  return b.build();
}

const Values kV = (Values(3) << 4.0, 10.0, 99.0).finished();

TEST(ExpectedUpdate, HandComputedActionValues) {
  const auto mdp = tiny_model();
  EXPECT_DOUBLE_EQ(expected_update(mdp, kV, 0.9, 0, 0), 6.5);
  EXPECT_DOUBLE_EQ(expected_update(mdp, kV, 0.9, 0, 1), 2.6);
  EXPECT_DOUBLE_EQ(expected_update(mdp, kV, 0.9, 1, 0), 9.15);
  EXPECT_DOUBLE_EQ(expected_update(mdp, kV, 0.0, 1, 0), 1.5);  // γ = 0: the expected reward
}

TEST(BellmanOptimalityBackup, HandComputedBackupOfOneState) {
  const auto mdp = tiny_model();
  EXPECT_DOUBLE_EQ(bellman_optimality_backup(mdp, kV, 0.9, 0), 6.5);
  EXPECT_DOUBLE_EQ(bellman_optimality_backup(mdp, kV, 0.9, 1), 9.15);
  EXPECT_EQ(bellman_optimality_backup(mdp, kV, 0.9, 2), 0.0);  // terminal
  // With a larger v(0) the other action wins: q(0,1) = −1 + 0.9·20 = 17 > q(0,0) = 6.5.
  const Values v = (Values(3) << 20.0, 10.0, 0.0).finished();
  EXPECT_DOUBLE_EQ(bellman_optimality_backup(mdp, v, 0.9, 0), 17.0);
}

TEST(BellmanOptimalityBackup, PackedModelGivesTheSameValues) {
  const auto mdp = tiny_model();
  const SweepModel packed(mdp);
  ASSERT_FALSE(packed.deterministic);
  const Values v = (Values(3) << 4.0, 10.0, 0.0).finished();  // v(terminal) = 0 for the packed
  EXPECT_DOUBLE_EQ(bellman_optimality_backup(packed, v.data(), 0.9, 0), 6.5);
  EXPECT_DOUBLE_EQ(bellman_optimality_backup(packed, v.data(), 0.9, 1), 9.15);
  EXPECT_EQ(bellman_optimality_backup(packed, v.data(), 0.9, 2), 0.0);
  EXPECT_DOUBLE_EQ(expected_update(packed, v.data(), 0.9, 0), 6.5);  // pair 0 = (s0, a0)
  EXPECT_DOUBLE_EQ(expected_update(packed, v.data(), 0.9, 1), 2.6);
  EXPECT_DOUBLE_EQ(expected_update(packed, v.data(), 0.9, 2), 9.15);
}

TEST(BellmanOptimalityBackup, DeterministicModelByHand) {
  // Example 4.1's 4×4 gridworld (−1 a step, corners terminal), v = −1 everywhere but the
  // terminals: from state 1 "left" reaches the terminal 0, so v'(1) = −1 + 0.5·0 = −1; from
  // state 5 every move reaches a non-terminal, v'(5) = −1 + 0.5·(−1) = −1.5.
  const auto mdp = mdp::small_gridworld_4_1();
  Values v = Values::Constant(16, -1.0);
  v[0] = v[15] = 0.0;
  const SweepModel packed(mdp);
  ASSERT_TRUE(packed.deterministic);
  for (const State s : {1, 5}) {
    const double expected = s == 1 ? -1.0 : -1.5;
    EXPECT_DOUBLE_EQ(bellman_optimality_backup(mdp, v, 0.5, s), expected) << s;
    EXPECT_DOUBLE_EQ(bellman_optimality_backup(packed, v.data(), 0.5, s), expected) << s;
  }
}

TEST(BellmanOptimalityBackup, PackedAndPlainAgreeBitForBitOnRandomModels) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto mdp = testing::random_test_mdp(30, 3, seed, 3);
    const SweepModel packed(mdp);
    Rng rng = make_rng(seed);
    Values v(30);
    for (State s = 0; s < 30; ++s) v[s] = mdp.is_terminal(s) ? 0.0 : 10.0 * uniform01(rng) - 5.0;
    for (State s = 0; s < 30; ++s) {
      EXPECT_EQ(bellman_optimality_backup(mdp, v, 0.9, s),
                bellman_optimality_backup(packed, v.data(), 0.9, s))
          << "seed " << seed << ", state " << s;
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
        EXPECT_EQ(expected_update(mdp, v, 0.9, s, mdp.pair_action(k)),
                  expected_update(packed, v.data(), 0.9, k));
      }
    }
  }
}

TEST(BellmanOptimalityBackup, OneValueIterationSweepIsTheBackupOfEveryState) {
  const auto mdp = testing::random_test_mdp(50, 4, 11, 5);
  const Values v0 = Values::Zero(50);
  ValueIteration vi(mdp, {.gamma = 0.9}, v0);
  vi.sweep();
  vi.sweep();
  Values v1(50);
  for (State s = 0; s < 50; ++s) v1[s] = bellman_optimality_backup(mdp, v0, 0.9, s);
  Values v2(50);
  for (State s = 0; s < 50; ++s) v2[s] = bellman_optimality_backup(mdp, v1, 0.9, s);
  EXPECT_TRUE(vi.values() == v2);  // bit for bit
  EXPECT_TRUE(bellman_optimality_backup(mdp, v1, 0.9) == v2);
}

TEST(BellmanOptimalityBackup, ChecksItsArguments) {
  const auto mdp = tiny_model();
  EXPECT_THROW(bellman_optimality_backup(mdp, Values::Zero(2), 0.9, 0), InvalidModel);
  EXPECT_THROW(bellman_optimality_backup(mdp, kV, 0.9, 3), InvalidModel);
  EXPECT_THROW(bellman_optimality_backup(mdp, kV, 0.9, -1), InvalidModel);
  try {
    expected_update(mdp, kV, 0.9, 1, 1);
    FAIL() << "no exception";
  } catch (const InvalidModel& e) {
    EXPECT_THAT(e.what(), HasSubstr("action 1 is not legal in state 1"));
  }
  EXPECT_THROW(expected_update(mdp, kV, 0.9, 2, 0), InvalidModel);  // terminal: no actions
}

}  // namespace
}  // namespace rl::tabular
