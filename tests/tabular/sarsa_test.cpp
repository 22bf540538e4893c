// SARSA (S&B eq. 6.7): a hand-computed update, the on-policy next action, convergence to q*
// with 1/N step sizes and a GLIE exploration schedule.
#include "tabular/sarsa.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include "control_test_models.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/q_value_iteration.hpp"

namespace rl::tabular {
namespace {

TEST(Sarsa, UpdateByHand) {
  // α = 0.5, γ = 0.9, Q(1,·) = (2, 4).
  Sarsa agent(3, 2, {.alpha = 0.5, .gamma = 0.9});
  agent.set_q(1, 0, 2.0);
  agent.set_q(1, 1, 4.0);
  // (s=0, a=1, r=1, s′=1) and A′ = 0 (not the greedy 1): target = 1 + 0.9·Q(1,0) = 2.8,
  // Q(0,1) = 0 + 0.5·2.8 = 1.4
  const Update u = agent.update({0, 1, 1.0, 1, false, false}, 0);
  EXPECT_EQ(u.kind, Target::Sarsa);
  EXPECT_EQ(u.next_action, 0);
  EXPECT_DOUBLE_EQ(u.bootstrap, 2.0);
  EXPECT_DOUBLE_EQ(u.target, 2.8);
  EXPECT_DOUBLE_EQ(u.td_error, 2.8);
  EXPECT_DOUBLE_EQ(u.new_value, 1.4);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 1.4);
  // (s=1, a=1, r=−2, terminal): target = −2, Q(1,1) = 4 + 0.5·(−6) = 1; A′ is not needed.
  const Update end = agent.update({1, 1, -2.0, 2, true, false}, kNoAction);
  EXPECT_EQ(end.kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(end.target, -2.0);
  EXPECT_DOUBLE_EQ(agent.q()(1, 1), 1.0);
}

TEST(Sarsa, NeedsTheNextActionOnNonTerminalTransitions) {
  Sarsa agent(2, 2);
  EXPECT_THROW(agent.update({0, 0, 0.0, 1, false, false}, kNoAction), std::invalid_argument);
  EXPECT_THROW(agent.update({0, 0, 0.0, 1, false, true}, kNoAction), std::invalid_argument);
}

TEST(Sarsa, ConvergesToQStarWithDecayingStepSizesAndExploration) {
  // α = 1/N(s,a) and ε_k = 1/√(1 + k) over episodes k: greedy in the limit with infinite
  // exploration (Σ ε_k = ∞), the conditions under which SARSA converges to q* (Singh et al. 2000).
  // The pairs of the optimal policy converge fast; the others are tried only with probability
  // ε_k/2 and are averages over targets from the exploring early episodes, so they converge
  // slowly (error ∝ k^−1/2 at best). Over seeds 1..5 after 200,000 episodes: optimal pairs
  // 0.015–0.019 (tolerance 0.05), all pairs 0.13–0.36 and 0.30–0.36 times their error after
  // 20,000 episodes (asserted < 0.5: the error keeps shrinking).
  const mdp::FiniteMdp mdp = testing::small_deterministic_mdp();
  const QValueIterationResult exact = q_value_iteration(mdp, {.gamma = 0.9, .theta = 1e-12});
  ASSERT_TRUE(exact.converged);
  mdp::MdpEnvironment env(mdp);
  Sarsa agent(env, {.alpha = StepSize::inverse_count(),
                    .gamma = 0.9,
                    .epsilon = EpsilonSchedule::polynomial(1.0, 1.0, 0.5)});
  Rng rng = make_rng(3);
  run_episodes(env, agent, rng, 20000);
  const double early = testing::max_error(mdp, agent.q(), exact.q);
  run_episodes(env, agent, rng, 180000);
  EXPECT_NEAR(agent.epsilon(), 1.0 / std::sqrt(200001.0), 1e-12);
  EXPECT_TRUE(testing::greedy_is_optimal(mdp, agent.q(), exact.optimal_actions));
  EXPECT_LT(testing::max_error_on_optimal_pairs(mdp, agent.q(), exact.q, exact.optimal_actions),
            0.05);
  EXPECT_LT(testing::max_error(mdp, agent.q(), exact.q), 0.5 * early);
}

TEST(Sarsa, RejectsBadOptions) {
  EXPECT_THROW(Sarsa(2, 2, {.alpha = -0.5}), InvalidOption);
  EXPECT_THROW(Sarsa(2, 2, {.gamma = 2.0}), InvalidOption);
  EXPECT_THROW(Sarsa(2, 2, {.epsilon = EpsilonSchedule::linear(1.5, 0.0, 10)}), InvalidOption);
  EXPECT_THROW(Sarsa(2, 2, {.epsilon = EpsilonSchedule::polynomial(1.0, 1.0, 2.0)}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
