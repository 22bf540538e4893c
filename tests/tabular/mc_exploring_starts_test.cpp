// Monte Carlo ES (S&B §5.3): hand-computed first-visit and every-visit updates, the exploring
// start, the start-distribution helpers, and the optimal blackjack policy of Example 5.3 /
// Figure 5.2 against value iteration on the exact model.
#include "tabular/mc_exploring_starts.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "mdp/blackjack.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

namespace bj = mdp::blackjack;

// The episode (s0, a1, r 1) → (s1, a0, r 2) → (s0, a1, r −1) → end, with γ = 0.5. By hand:
// G_2 = −1, G_1 = 2 + 0.5·(−1) = 1.5, G_0 = 1 + 0.5·1.5 = 1.75. The pair (0, a1) occurs at t = 0
// and t = 2.
void feed_revisit_episode(MonteCarloES& agent) {
  EXPECT_EQ(agent.update({0, 1, 1.0, 1, false, false}).count, 0);  // nothing until the end
  EXPECT_EQ(agent.update({1, 0, 2.0, 0, false, false}).count, 0);
  agent.update({0, 1, -1.0, 2, true, false});
}

TEST(MonteCarloES, FirstVisitUpdateByHand) {
  MonteCarloES agent(3, 2, {.gamma = 0.5});
  feed_revisit_episode(agent);
  // First visit: t = 2 is skipped (the pair recurs at t = 0), so Q(1,a0) = G_1 = 1.5 and
  // Q(0,a1) = G_0 = 1.75, made in that order (backwards).
  ASSERT_EQ(agent.last_updates().size(), 2u);
  const Update& u1 = agent.last_updates()[0];
  EXPECT_EQ(u1.state, 1);
  EXPECT_EQ(u1.action, 0);
  EXPECT_EQ(u1.kind, Target::Return);
  EXPECT_DOUBLE_EQ(u1.target, 1.5);
  EXPECT_DOUBLE_EQ(u1.new_value, 1.5);
  EXPECT_DOUBLE_EQ(u1.alpha, 1.0);
  const Update& u0 = agent.last_updates()[1];
  EXPECT_EQ(u0.state, 0);
  EXPECT_DOUBLE_EQ(u0.target, 1.75);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 1.75);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 1.5);
  EXPECT_EQ(agent.visits(0, 1), 1);
  // Policy improvement: π(0) = argmax (0, 1.75) = a1; π(1) = argmax (1.5, 0) = a0.
  EXPECT_EQ(agent.policy(0), 1);
  EXPECT_EQ(agent.policy(1), 0);
  EXPECT_EQ(agent.episodes_done(), 1);

  // A second episode from s1: (s1, a0, r 0.5) → end. Q(1,a0) = (1.5 + 0.5)/2 = 1, α = 1/2.
  const Update u = agent.update({1, 0, 0.5, 2, true, false});
  EXPECT_EQ(u.count, 1);
  EXPECT_DOUBLE_EQ(u.alpha, 0.5);
  EXPECT_DOUBLE_EQ(u.old_value, 1.5);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 1.0);
  // (s1, a1, r 1) → end makes Q(1,·) = (1, 1): a tie keeps π(1) = a0.
  agent.update({1, 1, 1.0, 2, true, false});
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 1.0);
  EXPECT_EQ(agent.policy(1), 0);
}

TEST(MonteCarloES, EveryVisitUpdateByHand) {
  MonteCarloES agent(3, 2, {.gamma = 0.5, .visits = Visits::Every});
  feed_revisit_episode(agent);
  // Backwards: t = 2 gives Q(0,a1) = −1 (N = 1); t = 1 gives Q(1,a0) = 1.5; t = 0 averages
  // Q(0,a1) = (−1 + 1.75)/2 = 0.375 (N = 2).
  ASSERT_EQ(agent.last_updates().size(), 3u);
  EXPECT_DOUBLE_EQ(agent.last_updates()[0].new_value, -1.0);
  EXPECT_DOUBLE_EQ(agent.last_updates()[2].alpha, 0.5);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 0.375);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 1.5);
  EXPECT_EQ(agent.visits(0, 1), 2);
}

TEST(MonteCarloES, TheEpisodeEndReturnsTheFirstStepsUpdate) {
  MonteCarloES agent(3, 2, {.gamma = 0.5});
  agent.update({0, 1, 1.0, 1, false, false});
  agent.update({1, 0, 2.0, 0, false, false});
  const Update last = agent.update({0, 1, -1.0, 2, true, false});
  EXPECT_EQ(last.state, 0);
  EXPECT_EQ(last.action, 1);
  EXPECT_DOUBLE_EQ(last.new_value, 1.75);
  EXPECT_EQ(last.count, 2);  // two entries changed in this episode
}

TEST(MonteCarloES, TruncatedEpisodesAreAveragedAsTheyAre) {
  // A time limit ends the episode: G_0 = 3 + 1·4 = 7 is averaged (no bootstrapping in MC).
  MonteCarloES agent(3, 2);
  agent.update({0, 0, 3.0, 1, false, false});
  agent.update({1, 1, 4.0, 2, false, true});
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 7.0);
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 4.0);
}

TEST(MonteCarloES, BeginEpisodeForgetsAHalfRecordedEpisode) {
  MonteCarloES agent(3, 2);
  agent.update({0, 1, 5.0, 1, false, false});  // abandoned
  agent.begin_episode();
  agent.update({0, 1, 1.0, 1, false, false});
  agent.update({1, 0, 1.0, 2, true, false});
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 2.0);  // 1 + 1, without the abandoned 5
  EXPECT_EQ(agent.last_updates().size(), 2u);
}

TEST(MonteCarloES, FirstActionExploresThenFollowsThePolicy) {
  MonteCarloES agent(2, 2);
  agent.set_policy(0, 1);
  Rng rng = make_rng(3);
  // Nothing recorded: A_0 is uniform over the two actions. 2,000 draws: the share of a1 has
  // standard deviation 0.011, so [0.45, 0.55] is more than four of them.
  int ones = 0;
  for (int i = 0; i < 2000; ++i) ones += agent.act(0, rng);
  EXPECT_GT(ones, 900);
  EXPECT_LT(ones, 1100);
  // After the first step of an episode: π only.
  agent.update({1, 0, 0.0, 0, false, false});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(agent.act(0, rng), 1);
}

TEST(MonteCarloES, RejectsBadOptionsAndActions) {
  EXPECT_THROW(MonteCarloES(3, 2, {.gamma = 1.5}), InvalidOption);
  EXPECT_THROW(MonteCarloES(3, 2, {.initial_q = std::nan("")}), InvalidOption);
  try {
    MonteCarloES(3, 2, {.gamma = -0.1});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos) << e.what();
  }
  MonteCarloES agent(3, 2);
  EXPECT_THROW(agent.set_policy(0, 2), InvalidOption);
  EXPECT_THROW(agent.set_policy(3, 0), InvalidOption);
}

TEST(StartStates, ExploringStartsModelIsTheSameGameWithUniformStarts) {
  const mdp::FiniteMdp model = mdp::blackjack_model();
  const mdp::FiniteMdp es = exploring_starts_model(model);
  ASSERT_EQ(es.num_states(), model.num_states());
  for (State s = 0; s < model.num_states(); ++s) {
    EXPECT_EQ(es.is_terminal(s), model.is_terminal(s));
    // 200 decision states, 3 terminal outcomes: d0 = 1/200 on each decision state.
    EXPECT_DOUBLE_EQ(es.start_distribution()(s), s < bj::kDecisionStates ? 1.0 / 200.0 : 0.0);
    for (const Action a : model.legal_actions(s)) {
      const auto want = model.outcomes(s, a);
      const auto got = es.outcomes(s, a);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_EQ(got[k].next, want[k].next);
        EXPECT_EQ(got[k].prob, want[k].prob);
        EXPECT_EQ(got[k].reward, want[k].reward);
      }
    }
  }
  EXPECT_TRUE(es.grid().has_value());
}

TEST(StartStates, WithStartStateStartsThere) {
  const mdp::FiniteMdp model = mdp::blackjack_model();
  const State s0 = bj::encode(13, 2, true);
  mdp::MdpEnvironment env(with_start_state(model, s0));
  Rng rng = make_rng(1);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(env.reset(rng), s0);
  EXPECT_THROW(with_start_state(model, bj::kWin), InvalidOption);
  EXPECT_THROW(with_start_state(model, 203), InvalidOption);
}

TEST(MonteCarloES, FindsTheOptimalBlackjackPolicy) {
  // Example 5.3 / Figure 5.2: MC ES from the book's initial policy (stick only on 20 or 21) and
  // Q = 0, with exploring starts over the 200 states and both actions. π* from value iteration
  // on the exact model (no ties there). With seeds 1..5, 500,000 episodes gave 194–199 of the
  // 200 states right. Each pair starts ~1,250 episodes, so the standard error of Q(s,a) is ~0.03:
  // a state is allowed to be wrong only when its two exact action values are within 0.05
  // (the worst wrong state over those seeds had a gap of 0.040).
  const mdp::FiniteMdp model = mdp::blackjack_model();
  const ValueIterationResult exact = value_iteration(model, {.theta = 1e-12});
  ASSERT_TRUE(exact.converged);
  mdp::MdpEnvironment env(exploring_starts_model(model));
  MonteCarloES agent(env);
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    agent.set_policy(s, bj::decode(s).player_sum >= 20 ? bj::kStick : bj::kHit);
  }
  Rng rng = make_rng(1);
  for (int e = 0; e < 500'000; ++e) run_episode(env, agent, rng);
  int agree = 0;
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    if (exact.optimal_actions.contains(s, agent.policy(s))) {
      ++agree;
    } else {
      EXPECT_LT(std::abs(exact.q(s, bj::kStick) - exact.q(s, bj::kHit)), 0.05) << bj::state_name(s);
    }
  }
  EXPECT_GE(agree, 190);  // 95% of the states
  // Cells of Figure 5.2 whose exact action values differ by at least 0.12: stick on 20 whatever
  // the dealer shows; hit a soft 17 against a 7; without a usable ace stick on 14..16 against a
  // dealer's 4..6, and hit 12 against a 7.
  for (int d = 1; d <= 10; ++d) EXPECT_EQ(agent.policy(bj::encode(20, d, false)), bj::kStick);
  EXPECT_EQ(agent.policy(bj::encode(17, 7, true)), bj::kHit);
  for (int sum = 14; sum <= 16; ++sum) {
    for (int d = 4; d <= 6; ++d) EXPECT_EQ(agent.policy(bj::encode(sum, d, false)), bj::kStick);
  }
  EXPECT_EQ(agent.policy(bj::encode(12, 7, false)), bj::kHit);
}

TEST(MonteCarloES, IsDeterministicPerSeed) {
  const mdp::FiniteMdp model = exploring_starts_model(mdp::blackjack_model());
  const auto learn = [&](std::uint64_t seed) {
    mdp::MdpEnvironment env(model);
    MonteCarloES agent(env);
    Rng rng = make_rng(seed);
    run_episodes(env, agent, rng, 2000);
    return agent.q();
  };
  EXPECT_EQ(learn(5), learn(5));
  EXPECT_NE(learn(5), learn(6));
}

}  // namespace
}  // namespace rl::tabular
