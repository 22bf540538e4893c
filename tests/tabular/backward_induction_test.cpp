#include "tabular/backward_induction.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/road_map.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

using namespace mdp::road_map;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(BackwardInduction, RoadMapOfTheLecture) {
  // Lecture "Deep RL Part II": V(M) = −6, Q(L, south) = −13, V(L) = −3 + V(M) = −9.
  const auto mdp = mdp::road_map_problem();
  const BackwardInductionResult r = backward_induction(mdp, 2);
  ASSERT_EQ(r.values.size(), 3u);
  EXPECT_DOUBLE_EQ(r.values[0][kM], -6.0);
  EXPECT_DOUBLE_EQ(r.values[0][kL], -9.0);
  EXPECT_DOUBLE_EQ(r.values[0][kR], 0.0);
  EXPECT_THAT(r.optimal_actions[0][kL], ElementsAre(kEast));
  EXPECT_THAT(r.optimal_actions[0][kM], ElementsAre(kSouth));
  // One step to go (stage 1): from L the drive to M ends the horizon after −3, better than −13.
  EXPECT_DOUBLE_EQ(r.values[1][kL], -3.0);
  EXPECT_DOUBLE_EQ(r.values[2][kL], 0.0);
  EXPECT_DOUBLE_EQ(r.policies[0].prob(kL, kEast), 1.0);
}

TEST(BackwardInduction, RoadMapSolvedOnceInTheLecturesOrder) {
  const auto mdp = mdp::road_map_problem();
  const AcyclicSolution s = solve_acyclic(mdp);
  EXPECT_DOUBLE_EQ(s.values[kM], -6.0);
  EXPECT_DOUBLE_EQ(s.values[kL], -9.0);
  EXPECT_THAT(s.order, ElementsAre(kR, kM, kL));  // start in R, then M, then L
  EXPECT_THAT(s.optimal_actions[kL], ElementsAre(kEast));
}

TEST(BackwardInduction, HorizonHIsHSweepsOfValueIteration) {
  // v₀ of an H-step problem is v after H synchronous value-iteration sweeps from 0.
  const auto mdp = mdp::sutton_barto_gridworld_3_5();
  for (int horizon : {1, 2, 7}) {
    const BackwardInductionResult r = backward_induction(mdp, horizon, 0.9);
    const ValueIterationResult v =
        value_iteration(mdp, {.gamma = 0.9, .theta = 0.0, .max_sweeps = horizon});
    EXPECT_LT((r.values[0] - v.values).lpNorm<Eigen::Infinity>(), 1e-12) << horizon;
  }
}

TEST(BackwardInduction, CyclesAndBadOptionsAreReported) {
  const auto mdp = mdp::small_gridworld_4_1();
  try {
    solve_acyclic(mdp);
    FAIL();
  } catch (const InvalidModel& e) {
    EXPECT_THAT(e.what(), HasSubstr("cycle"));
  }
  EXPECT_THROW(backward_induction(mdp, -1), InvalidOption);
  EXPECT_THROW(backward_induction(mdp, 3, 1.5), InvalidOption);
  EXPECT_EQ(backward_induction(mdp, 0).values.size(), 1u);
}

}  // namespace
}  // namespace rl::tabular
