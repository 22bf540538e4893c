// n-step SARSA (S&B §7.2, eqs. 7.4–7.5): a hand-computed episode with n = 2 (including the
// updates at termination and at truncation), n = 1 equals SARSA exactly, protocol checks.
#include "tabular/n_step_sarsa.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/sarsa.hpp"

namespace rl::tabular {
namespace {

// The episode S0=0, A0=0, R1=1, S1=1, A1=1, R2=2, S2=2, A2=0, R3=3, then S3 (terminal or, when
// truncated, state 0 with A3 = 1). n = 2, α = 0.5, γ = 0.5, Q(2,0) = 4 and Q(0,1) = 8 initially.
NStepSarsa two_step_agent() {
  NStepSarsa agent(3, 2, {.n = 2, .alpha = 0.5, .gamma = 0.5});
  agent.set_q(2, 0, 4.0);
  agent.set_q(0, 1, 8.0);
  return agent;
}

TEST(NStepSarsa, EpisodeByHandWithTermination) {
  NStepSarsa agent = two_step_agent();
  // t = 0: τ = −1, nothing to update yet.
  EXPECT_EQ(agent.update({0, 0, 1.0, 1, false, false}, 1).count, 0);
  EXPECT_TRUE(agent.last_updates().empty());
  // t = 1: τ = 0, G = R1 + γ R2 + γ² Q(S2,A2) = 1 + 0.5·2 + 0.25·4 = 3; Q(0,0) = 0.5·3 = 1.5.
  const Update u0 = agent.update({1, 1, 2.0, 2, false, false}, 0);
  EXPECT_EQ(u0.count, 1);
  EXPECT_EQ(u0.kind, Target::NStep);
  EXPECT_EQ(u0.state, 0);
  EXPECT_DOUBLE_EQ(u0.reward, 2.0);     // 1 + 0.5·2
  EXPECT_DOUBLE_EQ(u0.discount, 0.25);  // γ²
  EXPECT_DOUBLE_EQ(u0.bootstrap, 4.0);  // Q(S2, A2)
  EXPECT_DOUBLE_EQ(u0.target, 3.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 1.5);
  // t = 2, terminal at T = 3: τ = 1, G = R2 + γ R3 = 3.5, Q(1,1) = 1.75; then τ = 2, G = R3 = 3,
  // Q(2,0) = 4 + 0.5·(3 − 4) = 3.5.
  const Update last = agent.update({2, 0, 3.0, 1, true, false}, kNoAction);
  EXPECT_EQ(last.count, 2);
  ASSERT_EQ(agent.last_updates().size(), 2u);
  EXPECT_EQ(agent.last_updates()[0].state, 1);
  EXPECT_DOUBLE_EQ(agent.last_updates()[0].target, 3.5);
  EXPECT_EQ(agent.last_updates()[1].kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(agent.last_updates()[1].target, 3.0);
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 1.75);
  EXPECT_DOUBLE_EQ(agent.q()(2, 0), 3.5);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 8.0);  // untouched
  EXPECT_EQ(agent.episodes_done(), 1);
}

TEST(NStepSarsa, TruncatedEpisodeBootstrapsFromTheLastState) {
  NStepSarsa agent = two_step_agent();
  agent.update({0, 0, 1.0, 1, false, false}, 1);
  agent.update({1, 1, 2.0, 2, false, false}, 0);
  // t = 2 truncated at S3 = 0 with A3 = 1 (Q(0,1) = 8):
  //   τ = 1: G = R2 + γ R3 + γ² Q(0,1) = 2 + 1.5 + 2 = 5.5, Q(1,1) = 2.75;
  //   τ = 2: G = R3 + γ Q(0,1) = 3 + 4 = 7, Q(2,0) = 4 + 0.5·3 = 5.5.
  agent.update({2, 0, 3.0, 0, false, true}, 1);
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 2.75);
  EXPECT_DOUBLE_EQ(agent.q()(2, 0), 5.5);
  // A new episode starts cleanly afterwards.
  EXPECT_EQ(agent.update({2, 1, 0.0, 0, false, false}, 0).count, 0);
}

TEST(NStepSarsa, RejectsATransitionThatDoesNotContinueTheEpisode) {
  NStepSarsa agent(3, 2, {.n = 3});
  agent.update({0, 0, 0.0, 1, false, false}, 1);
  EXPECT_THROW(agent.update({2, 1, 0.0, 0, false, false}, 0), std::logic_error);  // S must be 1
  EXPECT_THROW(agent.update({1, 0, 0.0, 0, false, false}, 0), std::logic_error);  // A must be 1
  agent.begin_episode();  // drop the partial episode
  EXPECT_NO_THROW(agent.update({2, 1, 0.0, 0, false, false}, 0));
  EXPECT_THROW(agent.update({0, 0, 0.0, 1, false, false}, kNoAction), std::invalid_argument);
}

TEST(NStepSarsa, WithNEqualToOneItIsSarsaExactly) {
  // Same seed, same environment (stochastic wind, a 30-step time limit so that truncation is
  // exercised too): every Q entry must be bit-for-bit equal after 200 episodes.
  mdp::MdpEnvironment env(mdp::windy_gridworld({.stochastic_wind = true}), {.time_limit = 30});
  NStepSarsa n_step(env, {.n = 1, .alpha = 0.5, .gamma = 0.9, .epsilon = 0.1});
  Sarsa sarsa(env, {.alpha = 0.5, .gamma = 0.9, .epsilon = 0.1});
  Rng rng_a = make_rng(77);
  Rng rng_b = make_rng(77);
  const auto a = run_episodes(env, n_step, rng_a, 200);
  const auto b = run_episodes(env, sarsa, rng_b, 200);
  for (std::size_t e = 0; e < a.size(); ++e) ASSERT_EQ(a[e].steps, b[e].steps) << "episode " << e;
  EXPECT_TRUE((n_step.q().array() == sarsa.q().array()).all());
  EXPECT_NE(sarsa.q().cwiseAbs().maxCoeff(), 0.0);  // it did learn something
}

TEST(NStepSarsa, LongerNSpreadsTheGoalRewardFurtherBackInOneEpisode) {
  // On a 1 × 6 corridor (move right to the goal, reward 1 at the end, 0 otherwise, γ = 1) one
  // greedy episode with Q0 = 0 updates only the last pair for n = 1 and the last n pairs for n.
  mdp::MdpBuilder b(7, 1);
  for (State s = 0; s < 6; ++s) b.add_transition(s, 0, 1.0, s + 1, s == 5 ? 1.0 : 0.0);
  b.set_terminal(6).set_start(0);
  mdp::MdpEnvironment env(b.build());
  for (const int n : {1, 3, 6}) {
    NStepSarsa agent(env, {.n = n, .alpha = 1.0, .gamma = 1.0, .epsilon = 0.0});
    Rng rng = make_rng(1);
    run_episode(env, agent, rng);
    int nonzero = 0;
    for (State s = 0; s < 6; ++s) nonzero += agent.q()(s, 0) != 0.0;
    EXPECT_EQ(nonzero, n) << "n = " << n;
  }
}

TEST(NStepSarsa, RejectsBadOptions) {
  EXPECT_THROW(NStepSarsa(2, 2, {.n = 0}), InvalidOption);
  EXPECT_THROW(NStepSarsa(2, 2, {.alpha = 2.0}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
