// Trajectories: hand-computed returns, first-visit masks, episodes run on an MdpEnvironment.
#include "mdp/trajectory.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "mdp/mdp_environment.hpp"

namespace rl::mdp {
namespace {

TEST(DiscountedReturns, HandComputedForGamma09) {
  const std::vector<double> rewards = {1.0, 0.0, 2.0, -1.0};  // R_1 .. R_4
  // G_3 = −1;  G_2 = 2 + 0.9(−1) = 1.1;  G_1 = 0 + 0.9·1.1 = 0.99;  G_0 = 1 + 0.9·0.99 = 1.891
  const std::vector<double> g = discounted_returns(rewards, 0.9);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_NEAR(g[0], 1.891, 1e-12);
  EXPECT_NEAR(g[1], 0.99, 1e-12);
  EXPECT_NEAR(g[2], 1.1, 1e-12);
  EXPECT_NEAR(g[3], -1.0, 1e-12);
}

TEST(DiscountedReturns, EdgeGammas) {
  const std::vector<double> rewards = {1.0, 0.0, 2.0, -1.0};
  EXPECT_EQ(discounted_returns(rewards, 1.0), (std::vector<double>{2.0, 1.0, 1.0, -1.0}));
  EXPECT_EQ(discounted_returns(rewards, 0.0), rewards);
  EXPECT_TRUE(discounted_returns({}, 0.5).empty());
}

TEST(DiscountedReturns, RejectsGammaOutsideZeroOne) {
  const std::vector<double> rewards = {1.0};
  for (double gamma : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      discounted_returns(rewards, gamma);
      ADD_FAILURE() << "gamma " << gamma << " must be rejected";
    } catch (const InvalidOption& e) {
      EXPECT_EQ(std::string(e.what()), "discounted_returns: gamma " +
                                           std::string(std::isnan(gamma) ? "nan"
                                                       : gamma < 0       ? "-0.1"
                                                                         : "1.5") +
                                           " is out of range [0, 1]");
    }
  }
}

TEST(FirstVisitMask, States) {
  const std::vector<State> states = {0, 1, 0, 2, 1, 2, 5};
  EXPECT_EQ(first_visit_mask(states),
            (std::vector<bool>{true, true, false, true, false, false, true}));
  EXPECT_TRUE(first_visit_mask(std::vector<State>{}).empty());
}

TEST(FirstVisitMask, StateActionPairs) {
  const std::vector<State> states = {0, 0, 1, 0, 1, 0};
  const std::vector<Action> actions = {1, 0, 1, 1, 1, 0};
  // (0,1) (0,0) (1,1) first; (0,1) (1,1) (0,0) repeated.
  EXPECT_EQ(first_visit_mask(states, actions),
            (std::vector<bool>{true, true, true, false, false, false}));
  // Swapped s and a are different pairs.
  EXPECT_EQ(first_visit_mask(std::vector<State>{1, 2}, std::vector<Action>{2, 1}),
            (std::vector<bool>{true, true}));
  EXPECT_THROW(first_visit_mask(states, std::vector<Action>{1, 0}), InvalidModel);
}

// A deterministic corridor 0 → 1 → 2 (terminal) under action 1, rewards −1 then +5;
// action 0 stays put with reward 0.
FiniteMdp corridor() {
  MdpBuilder b(3, 2);
  b.add_transition(0, 0, 1.0, 0, 0.0).add_transition(0, 1, 1.0, 1, -1.0);
  b.add_transition(1, 0, 1.0, 1, 0.0).add_transition(1, 1, 1.0, 2, 5.0);
  b.set_terminal(2).set_start(0);
  return b.build();
}

TEST(RunEpisode, RecordsTheEpisode) {
  const FiniteMdp mdp = corridor();
  MdpEnvironment env(mdp);
  Rng rng = make_rng(0);
  const Episode ep = run_episode(
      env, [](State, Rng&) { return Action{1}; }, rng, 100);
  EXPECT_EQ(ep.states, (std::vector<State>{0, 1}));
  EXPECT_EQ(ep.actions, (std::vector<Action>{1, 1}));
  EXPECT_EQ(ep.rewards, (std::vector<double>{-1.0, 5.0}));
  EXPECT_EQ(ep.final_state, 2);
  EXPECT_EQ(ep.length(), 2);
  EXPECT_TRUE(ep.terminated);
  EXPECT_FALSE(ep.truncated);
}

TEST(RunEpisode, MaxStepsAndTimeLimitTruncate) {
  const FiniteMdp mdp = corridor();
  MdpEnvironment env(mdp);
  Environment& any = env;  // also works through the abstract interface
  Rng rng = make_rng(0);
  auto stay = [](State, Rng&) { return Action{0}; };
  const Episode ep = run_episode(any, stay, rng, 7);
  EXPECT_EQ(ep.length(), 7);
  EXPECT_FALSE(ep.terminated);
  EXPECT_TRUE(ep.truncated);
  EXPECT_EQ(ep.final_state, 0);

  MdpEnvironment limited(mdp, {.time_limit = 4});
  const Episode short_ep = run_episode(limited, stay, rng, 100);
  EXPECT_EQ(short_ep.length(), 4);
  EXPECT_TRUE(short_ep.truncated);

  EXPECT_THROW(run_episode(env, stay, rng, 0), InvalidOption);
}

}  // namespace
}  // namespace rl::mdp
