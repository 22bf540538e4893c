// The feature gridworld against hand-counted paths; sampling and checking demonstrations.
#include "tabular/irl_problem.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

using ::testing::HasSubstr;

constexpr Action kUp = 0, kLeft = 2;

TEST(IrlProblem, FeatureGridworldLayout) {
  const FeatureGridworld w = feature_gridworld();
  ASSERT_EQ(w.mdp.num_states(), 100);
  ASSERT_EQ(w.features.rows(), 100);
  ASSERT_EQ(w.features.cols(), 2);
  EXPECT_EQ(w.feature_names, (std::vector<std::string>{"step", "mud"}));
  EXPECT_TRUE(w.mdp.is_terminal(0));  // G at (0,0)
  EXPECT_EQ(w.mdp.terminal_states().size(), 1u);
  EXPECT_EQ(w.features.col(0).sum(), 99.0);  // every cell but G
  EXPECT_EQ(w.features.col(1).sum(), 15.0);  // the M of the picture
  EXPECT_EQ(w.features(41, 1), 1.0);         // (4,1)
  EXPECT_EQ(w.features(49, 1), 0.0);         // (4,9), the way round
  EXPECT_EQ(w.demo_starts.size(), 28u);
  EXPECT_EQ(w.true_theta, Eigen::Vector2d(-1.0, -3.0));
  ASSERT_TRUE(w.mdp.grid().has_value());
}

// v* by hand (γ = 1, a state's reward paid on leaving it): from (9,0) straight up through the
// mud at (4,0), 9 states of −1 and 3 more for the mud: −12. From (5,8) round the mud by (5,9)
// and (4,9), then left along row 3 and up: 15 states, −15 (through (4,8): 13 states and the mud,
// −16). From (5,7) through (4,7): 12 states and the mud, −15 (round: 16 states).
TEST(IrlProblem, HiddenRewardOptimalValuesByHand) {
  const FeatureGridworld w = feature_gridworld();
  const mdp::FiniteMdp expert = state_reward_mdp(w.mdp, w.features * w.true_theta);
  const ValueIterationResult vi = value_iteration(expert, {.gamma = 1.0});
  ASSERT_TRUE(vi.converged);
  EXPECT_NEAR(vi.values[90], -12.0, 1e-9);
  EXPECT_NEAR(vi.values[58], -15.0, 1e-9);
  EXPECT_NEAR(vi.values[57], -15.0, 1e-9);
  EXPECT_NEAR(vi.values[99], -18.0, 1e-9);            // (9,9): up column 9 and along row 3, no mud
  EXPECT_TRUE(vi.optimal_actions.contains(58, 3));    // (5,8): right, round the mud
  EXPECT_TRUE(vi.optimal_actions.contains(57, kUp));  // (5,7): up, into it
}

// The expert's demonstrations move only up and left (and right once from (5,8)), so they never
// enter the lower right block, whatever the seed.
TEST(IrlProblem, DemonstrationsNeverEnterTheLowerRightBlock) {
  const FeatureGridworld w = feature_gridworld();
  const mdp::TabularPolicy expert =
      value_iteration(state_reward_mdp(w.mdp, w.features * w.true_theta), {.gamma = 1.0}).policy;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const Eigen::VectorXd visits =
        state_visit_counts(100, sample_demonstrations(w.mdp, expert, w.demo_starts, 100, 30, rng));
    for (int row = 6; row <= 9; ++row) {
      for (int col = 5; col <= 9; ++col) EXPECT_EQ(visits[10 * row + col], 0.0) << row << col;
    }
    EXPECT_GT(visits[59], 0.0);  // (5,9), on the way round from (5,8)
  }
}

TEST(IrlProblem, StateRewardMdpKeepsTheDynamics) {
  const FeatureGridworld w = feature_gridworld({.slip = 0.2});
  Eigen::VectorXd r(100);
  for (int s = 0; s < 100; ++s) r[s] = 0.5 * s;
  const mdp::FiniteMdp m = state_reward_mdp(w.mdp, r);
  ASSERT_EQ(m.num_pairs(), w.mdp.num_pairs());
  for (State s = 0; s < 100; ++s) {
    for (const Action a : w.mdp.legal_actions(s)) {
      EXPECT_DOUBLE_EQ(m.expected_reward(s, a), 0.5 * s);
      ASSERT_EQ(m.outcomes(s, a).size(), w.mdp.outcomes(s, a).size());
      for (std::size_t i = 0; i < m.outcomes(s, a).size(); ++i) {
        EXPECT_EQ(m.outcomes(s, a)[i].next, w.mdp.outcomes(s, a)[i].next);
        EXPECT_EQ(m.outcomes(s, a)[i].prob, w.mdp.outcomes(s, a)[i].prob);
      }
    }
  }
  EXPECT_TRUE(m.grid().has_value());
  EXPECT_THROW(state_reward_mdp(w.mdp, Eigen::VectorXd::Zero(3)), InvalidModel);
}

TEST(IrlProblem, SampledDemonstrationsAreValidAndStopAtGOrTheLimit) {
  const FeatureGridworld w = feature_gridworld({.slip = 0.3});
  const mdp::TabularPolicy uniform = mdp::TabularPolicy::uniform(w.mdp);
  Rng rng(3);
  const std::vector<Demonstration> demos =
      sample_demonstrations(w.mdp, uniform, w.demo_starts, 56, 12, rng);
  ASSERT_EQ(demos.size(), 56u);
  validate_demonstrations(w.mdp, demos, 12, "test");
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demonstration& d = demos[i];
    EXPECT_EQ(d.states.front(), w.demo_starts[i % 28]);
    EXPECT_TRUE(d.length() == 12 || w.mdp.is_terminal(d.states.back()));
  }
  const Eigen::VectorXd d0 = empirical_start_distribution(100, demos);
  EXPECT_NEAR(d0.sum(), 1.0, 1e-12);
  EXPECT_NEAR(d0[90], 2.0 / 56.0, 1e-12);
  Eigen::VectorXd counts = state_visit_counts(100, demos);
  double states = 0;
  for (const Demonstration& d : demos) states += d.length();
  EXPECT_EQ(counts.sum(), states);
}

TEST(IrlProblem, RejectsBadDemonstrations) {
  const FeatureGridworld w = feature_gridworld();
  auto message = [&](const std::vector<Demonstration>& demos, int max_states) {
    try {
      validate_demonstrations(w.mdp, demos, max_states, "test");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message({}, 0), HasSubstr("demonstrations = none: allowed: at least one"));
  EXPECT_THAT(message({Demonstration{{31, 21, 11}, {kUp, kUp}}}, 2),
              HasSubstr("visits 3 states: allowed: 1 to 2"));
  EXPECT_THAT(message({Demonstration{{31, 21}, {kUp, kUp}}}, 0),
              HasSubstr("one action fewer than states"));
  EXPECT_THAT(message({Demonstration{{31, 11}, {kUp}}}, 0), HasSubstr("cannot follow"));
  EXPECT_THAT(message({Demonstration{{1, 0, 0}, {kLeft, kUp}}}, 0),
              HasSubstr("a terminal state only at the end"));
  EXPECT_THAT(message({Demonstration{{31, -1}, {kUp}}}, 0), HasSubstr("allowed: 0 to 99"));
  EXPECT_THROW(feature_gridworld({.slip = 0.6}), InvalidOption);
  Rng rng(1);
  EXPECT_THROW(sample_trajectory(w.mdp, mdp::TabularPolicy::uniform(w.mdp), 5, 0, rng),
               InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
