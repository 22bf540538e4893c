// Checks of exercise 08, from one episode worked by hand to Figure 5.1.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "exercises/08-first-visit-mc/first_visit_mc.hpp"
#include "exercises/08-first-visit-mc/student_mc.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/blackjack.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/policy.hpp"
#include "mdp/random_walk.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/mc_prediction.hpp"
#include "tabular/policy_evaluation.hpp"

namespace rl::exercises {
namespace {

// The walk's single action, one episode.
mdp::Episode walk_episode(mdp::MdpEnvironment& env, Rng& rng) {
  return mdp::run_episode(
      env, [](State, Rng&) { return Action{0}; }, rng, 100'000);
}

TEST(FirstVisitReturns, UndiscountedReturnsAreSumsOfTheRewardsThatFollow) {
  // S_0 = 1, S_1 = 2, S_2 = 3 with R_1 = 1, R_2 = 2, R_3 = 3 and γ = 1, backwards:
  // G_2 = 3, G_1 = 2 + 3 = 5, G_0 = 1 + 5 = 6.
  const std::vector<FirstVisitReturn> r = first_visit_returns({1, 2, 3}, {1.0, 2.0, 3.0}, 1.0);
  ASSERT_EQ(r.size(), 3U) << hint("three different states: one return each");
  EXPECT_EQ(r[0].state, 1) << hint("entries come in the order of the first visits: S_0 first");
  EXPECT_NEAR(r[0].g, 6.0, 1e-12) << hint(
      "G_0 = R_1 + R_2 + R_3: the return starts with the reward right after S_0 (rewards[0])");
  EXPECT_NEAR(r[1].g, 5.0, 1e-12) << hint("G_1 = R_2 + R_3 = 2 + 3");
  EXPECT_NEAR(r[2].g, 3.0, 1e-12) << hint("G_2 = R_3: the last return is the last reward alone");
}

TEST(FirstVisitReturns, DiscountsBackwards) {
  // γ = 0.5, R_1 = 1, R_2 = 2, R_3 = 4: G_2 = 4, G_1 = 2 + 0.5·4 = 4, G_0 = 1 + 0.5·4 = 3.
  const std::vector<FirstVisitReturn> r = first_visit_returns({5, 6, 7}, {1.0, 2.0, 4.0}, 0.5);
  ASSERT_EQ(r.size(), 3U) << hint("three different states: one return each");
  EXPECT_NEAR(r[2].g, 4.0, 1e-12) << hint("G_2 = R_3 = 4 (G_3 = 0 after the terminal state)");
  EXPECT_NEAR(r[1].g, 4.0, 1e-12) << hint("G_1 = R_2 + γ G_2 = 2 + 0.5·4: G ← γG + R, not G + γR");
  EXPECT_NEAR(r[0].g, 3.0, 1e-12) << hint(
      "G_0 = R_1 + γ R_2 + γ² R_3 = 1 + 1 + 1: the discount multiplies the later rewards");
}

TEST(FirstVisitReturns, ARepeatedStateKeepsTheReturnOfItsFirstVisit) {
  // A B A C (states 1 2 1 3), R = 0, 1, 0, 2, γ = 0.9, backwards:
  //   G_3 = 2,  G_2 = 0 + 0.9·2 = 1.8,  G_1 = 1 + 0.9·1.8 = 2.62,  G_0 = 0 + 0.9·2.62 = 2.358.
  // First visits: A at t = 0 (2.358), B at t = 1 (2.62), C at t = 3 (2). Every-visit MC would
  // also use A's second return 1.8 (their mean is 2.079).
  const std::vector<FirstVisitReturn> r =
      first_visit_returns({1, 2, 1, 3}, {0.0, 1.0, 0.0, 2.0}, 0.9);
  ASSERT_EQ(r.size(), 3U) << hint(
      "A occurs twice, but first-visit MC keeps one return per state: 3 entries for A, B, C");
  EXPECT_EQ(r[0].state, 1) << hint("A is visited first (t = 0)");
  EXPECT_EQ(r[1].state, 2) << hint("B is the second state first visited (t = 1)");
  EXPECT_EQ(r[2].state, 3) << hint("C is first visited last (t = 3)");
  EXPECT_NEAR(r[0].g, 2.358, 1e-12) << hint(
      "A's return is G_0 = 2.358, from its first visit; 1.8 is G_2, the return of its second "
      "visit (keep the first t, not the last one seen while walking backwards)");
  EXPECT_NEAR(r[1].g, 2.62, 1e-12) << hint("B's return is G_1 = 1 + 0.9·1.8 = 2.62");
  EXPECT_NEAR(r[2].g, 2.0, 1e-12) << hint("C's return is G_3 = R_4 = 2");
}

TEST(FirstVisitReturns, AnEmptyEpisodeHasNoReturns) {
  // The returns of one step first, so that the check cannot pass before anything is written.
  const std::vector<FirstVisitReturn> one = first_visit_returns({4}, {-1.0}, 0.5);
  ASSERT_EQ(one.size(), 1U) << hint("one step, one state: one return");
  EXPECT_NEAR(one[0].g, -1.0, 1e-12) << hint("the return of the last step is its reward alone");
  EXPECT_TRUE(first_visit_returns({}, {}, 1.0).empty())
      << hint("no steps, no states: return an empty vector");
}

TEST(FirstVisitMc, EqualsTheToolkitOnTheRandomWalk) {
  // 1000 episodes of the 5-state walk (states repeat often: C B C D ...) with γ = 0.9, learned
  // by your returns and by tabular::McPrediction (first visit, 1/N) from the same episodes.
  // (With γ = 1 every visit of a walk's state has the same return, the episode's outcome, so
  // only γ < 1 tells the first visit from a later one.)
  const mdp::FiniteMdp walk = mdp::random_walk();
  mdp::MdpEnvironment env(walk);
  Rng rng = make_rng(8);
  StudentFirstVisitMc yours(walk.num_states());
  tabular::McPrediction toolkit(walk.num_states(), {.visits = tabular::Visits::First,
                                                    .alpha = tabular::StepSize::inverse_count(),
                                                    .gamma = 0.9});
  for (int e = 0; e < 1000; ++e) {
    const mdp::Episode ep = walk_episode(env, rng);
    yours.learn(ep, 0.9);
    toolkit.update_episode(ep);
  }
  for (State s = 1; s <= 5; ++s) {
    EXPECT_EQ(yours.count(s), toolkit.count(s))
        << walk.state_name(s)
        << hint("the number of first-visit returns of a state: one per episode that visits it");
    EXPECT_NEAR(yours.v()[static_cast<std::size_t>(s)], toolkit.v()(s), 1e-9)
        << walk.state_name(s)
        << hint("the same episodes should give the toolkit's first-visit averages exactly");
  }
}

TEST(FirstVisitMc, FindsTheTrueValuesOfTheRandomWalk) {
  // Example 6.2: v(A..E) = 1/6, 2/6, ..., 5/6 with γ = 1. Each first-visit return is 0 or 1
  // (standard deviation at most 0.5), and every state is visited in at least 60% of 5000
  // episodes (A: the chance of reaching A from C before the right end, 3/5), so each mean has a
  // standard error below 0.5 / sqrt(3000) ≈ 0.009; the tolerance 0.04 is over four of them.
  const mdp::FiniteMdp walk = mdp::random_walk();
  mdp::MdpEnvironment env(walk);
  Rng rng = make_rng(6);
  StudentFirstVisitMc mc(walk.num_states());
  for (int e = 0; e < 5000; ++e) mc.learn(walk_episode(env, rng), 1.0);
  for (State s = 1; s <= 5; ++s) {
    EXPECT_NEAR(mc.v()[static_cast<std::size_t>(s)], s / 6.0, 0.04)
        << walk.state_name(s)
        << hint("the mean of the first-visit returns converges to v(s) = s/6 here");
  }
}

// π(s) = stick only on 20 or 21 (Figure 5.1), as a policy over the blackjack model's states.
mdp::TabularPolicy stick_on_20(const mdp::FiniteMdp& model) {
  namespace bj = mdp::blackjack;
  std::vector<Action> actions(bj::kNumStates, bj::kStick);
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    actions[static_cast<std::size_t>(s)] = bj::decode(s).player_sum >= 20 ? bj::kStick : bj::kHit;
  }
  return mdp::TabularPolicy::deterministic(model, actions);
}

TEST(Figure5_1, UsableAceValuesApproachTheExactOnes) {
  // Figure 5.1 after 500,000 games: the estimates "lie within a few hundredths" of v_π, which
  // is an exact linear solve on the blackjack model here. A usable ace is dealt in about one
  // game in twelve, so each of its 100 states has a few hundred returns or more, of standard
  // deviation ≤ 1: the RMS over the panel is about 0.037 on these games (the toolkit's
  // McPrediction gets the same), and 0.06 leaves room for that noise.
  namespace bj = mdp::blackjack;
  const mdp::FiniteMdp model = mdp::blackjack_model();
  const mdp::TabularPolicy pi = stick_on_20(model);
  const mdp::Values exact = tabular::evaluate_policy_exact(model, pi, 1.0);
  mdp::Blackjack env;
  Rng rng = make_rng(51);
  StudentFirstVisitMc mc(bj::kNumStates);
  for (int e = 0; e < 500'000; ++e) {
    mc.learn(mdp::run_episode(
                 env, [&](State s, Rng& r) { return pi.sample(s, r); }, rng, 100),
             1.0);
  }
  double squares = 0.0;
  int states = 0;
  for (int sum = 12; sum <= 21; ++sum) {
    for (int dealer = 1; dealer <= 10; ++dealer) {
      const State s = bj::encode(sum, dealer, true);
      const double d = mc.v()[static_cast<std::size_t>(s)] - exact(s);
      squares += d * d;
      ++states;
    }
  }
  EXPECT_LT(std::sqrt(squares / states), 0.06) << hint(
      "the usable-ace panel of Figure 5.1 after 500,000 games is close to v_π: check "
      "the returns of a game's first visits");
  // The book's upper-left panel: a soft 21 against a 10 is worth about +0.9 (it sticks and
  // wins or draws), a soft 13 against a 10 about −0.3.
  EXPECT_NEAR(mc.v()[static_cast<std::size_t>(bj::encode(21, 10, true))],
              exact(bj::encode(21, 10, true)), 0.05)
      << hint("a soft 21 against a 10 is worth about +0.89");
  EXPECT_NEAR(mc.v()[static_cast<std::size_t>(bj::encode(13, 10, true))],
              exact(bj::encode(13, 10, true)), 0.1)
      << hint("a soft 13 against a 10 is worth about −0.32");
}

}  // namespace
}  // namespace rl::exercises
