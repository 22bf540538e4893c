// Expected SARSA (S&B eq. 6.9): hand-computed updates (with a tie in the greedy set), convergence
// to q* with 1/N step sizes and a GLIE exploration schedule.
#include "tabular/expected_sarsa.hpp"

#include <gtest/gtest.h>

#include "control_test_models.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/q_value_iteration.hpp"

namespace rl::tabular {
namespace {

TEST(ExpectedSarsa, UpdateByHand) {
  // α = 0.5, γ = 0.9, ε = 0.2, Q(1,·) = (2, 4): π(·|1) = (0.1, 0.9),
  // Σ π Q = 0.1·2 + 0.9·4 = 3.8; target = 1 + 0.9·3.8 = 4.42; Q(0,1) = 0.5·4.42 = 2.21.
  ExpectedSarsa agent(3, 2, {.alpha = 0.5, .gamma = 0.9, .epsilon = 0.2});
  agent.set_q(1, 0, 2.0);
  agent.set_q(1, 1, 4.0);
  const Update u = agent.update({0, 1, 1.0, 1, false, false});
  EXPECT_EQ(u.kind, Target::Expected);
  EXPECT_DOUBLE_EQ(u.bootstrap, 3.8);
  EXPECT_DOUBLE_EQ(u.target, 4.42);
  EXPECT_DOUBLE_EQ(u.new_value, 2.21);
  // Terminal: target = R = −1, Q(1,0) = 2 + 0.5·(−3) = 0.5.
  const Update end = agent.update({1, 0, -1.0, 2, true, false});
  EXPECT_DOUBLE_EQ(end.target, -1.0);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 0.5);
}

TEST(ExpectedSarsa, TiedGreedyActionsShareTheGreedyProbability) {
  // 3 actions, ε = 0.3, Q(1,·) = (4, 4, 1): π = (0.45, 0.45, 0.1), Σ π Q = 3.7;
  // α = 1, γ = 1, r = 0: Q(0,0) = 3.7.
  ExpectedSarsa agent(2, 3, {.alpha = 1.0, .gamma = 1.0, .epsilon = 0.3});
  agent.set_q(1, 0, 4.0);
  agent.set_q(1, 1, 4.0);
  agent.set_q(1, 2, 1.0);
  EXPECT_DOUBLE_EQ(agent.update({0, 0, 0.0, 1, false, false}).new_value, 3.7);
}

TEST(ExpectedSarsa, ConvergesToQStarWithDecayingStepSizesAndExploration) {
  // As for SARSA (see sarsa_test.cpp): α = 1/N, ε_k = 1/√(1 + k), the target policy is the same
  // ε-greedy policy and becomes greedy as ε → 0. Over seeds 1..5 after 200,000 episodes: optimal
  // pairs 0.017–0.020 (tolerance 0.05), all pairs 0.18–0.37, 0.29–0.37 times their error after
  // 20,000 episodes (asserted < 0.5).
  const mdp::FiniteMdp mdp = testing::small_deterministic_mdp();
  const QValueIterationResult exact = q_value_iteration(mdp, {.gamma = 0.9, .theta = 1e-12});
  mdp::MdpEnvironment env(mdp);
  ExpectedSarsa agent(env, {.alpha = StepSize::inverse_count(),
                            .gamma = 0.9,
                            .epsilon = EpsilonSchedule::polynomial(1.0, 1.0, 0.5)});
  Rng rng = make_rng(5);
  run_episodes(env, agent, rng, 20000);
  const double early = testing::max_error(mdp, agent.q(), exact.q);
  run_episodes(env, agent, rng, 180000);
  EXPECT_TRUE(testing::greedy_is_optimal(mdp, agent.q(), exact.optimal_actions));
  EXPECT_LT(testing::max_error_on_optimal_pairs(mdp, agent.q(), exact.q, exact.optimal_actions),
            0.05);
  EXPECT_LT(testing::max_error(mdp, agent.q(), exact.q), 0.5 * early);
}

TEST(ExpectedSarsa, RejectsBadOptions) {
  EXPECT_THROW(ExpectedSarsa(2, 2, {.alpha = 1.01}), InvalidOption);
  EXPECT_THROW(ExpectedSarsa(2, 2, {.epsilon = -0.1}), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
