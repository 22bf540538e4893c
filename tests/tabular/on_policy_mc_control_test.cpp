// On-policy first-visit MC control with ε-soft policies (S&B §5.4): hand-computed updates, the
// ε-soft policy's probabilities, ε schedules, and learning on blackjack judged by the exact value
// of the learned policies (policy evaluation on the exact model).
#include "tabular/on_policy_mc_control.hpp"

#include <string>

#include <gtest/gtest.h>

#include "mdp/blackjack.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

namespace bj = mdp::blackjack;

TEST(OnPolicyMcControl, FirstVisitUpdateByHand) {
  // (s0, a1, r 1) → (s1, a0, r 2) → (s0, a1, r −1) → end, γ = 0.5:
  // G_2 = −1, G_1 = 2 − 0.5 = 1.5, G_0 = 1 + 0.75 = 1.75; t = 2 is not a first visit of (0, a1).
  OnPolicyMcControl agent(3, 2, {.gamma = 0.5, .epsilon = 0.2});
  EXPECT_EQ(agent.update({0, 1, 1.0, 1, false, false}).count, 0);
  EXPECT_EQ(agent.update({1, 0, 2.0, 0, false, false}).count, 0);
  const Update last = agent.update({0, 1, -1.0, 2, true, false});
  EXPECT_EQ(last.count, 2);
  EXPECT_EQ(last.state, 0);
  EXPECT_DOUBLE_EQ(last.target, 1.75);
  ASSERT_EQ(agent.last_updates().size(), 2u);
  EXPECT_EQ(agent.last_updates()[0].state, 1);
  EXPECT_DOUBLE_EQ(agent.last_updates()[0].target, 1.5);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 1.75);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 1.5);
  // A second return of (1, a0): the mean (1.5 + 0.5)/2 = 1 with α = 1/2.
  const Update u = agent.update({1, 0, 0.5, 2, true, false});
  EXPECT_DOUBLE_EQ(u.alpha, 0.5);
  EXPECT_DOUBLE_EQ(agent.q()(1, 0), 1.0);
  EXPECT_EQ(agent.visits(1, 0), 2);
  EXPECT_EQ(agent.episodes_done(), 2);
}

TEST(OnPolicyMcControl, EpsilonSoftPolicyByHand) {
  // ε = 0.2, two actions: the greedy one gets 1 − 0.2 + 0.1 = 0.9, the other 0.1; a tie 0.5 each.
  OnPolicyMcControl agent(2, 2, {.epsilon = 0.2});
  agent.set_q(0, 1, 3.0);
  const mdp::TabularPolicy pi = agent.policy();
  EXPECT_DOUBLE_EQ(pi.prob(0, 1), 0.9);
  EXPECT_DOUBLE_EQ(pi.prob(0, 0), 0.1);
  EXPECT_DOUBLE_EQ(pi.prob(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(pi.prob(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(agent.greedy_policy().prob(0, 1), 1.0);
  // act() samples the same policy: 4,000 draws, share of a0 sd 0.005, so [0.08, 0.12] is 4 sd.
  Rng rng = make_rng(2);
  int zeros = 0;
  for (int i = 0; i < 4000; ++i) zeros += agent.act(0, rng) == 0 ? 1 : 0;
  EXPECT_GT(zeros, 320);
  EXPECT_LT(zeros, 480);
}

TEST(OnPolicyMcControl, EpsilonFollowsItsSchedulePerEpisode) {
  OnPolicyMcControl agent(2, 2, {.epsilon = EpsilonSchedule::linear(1.0, 0.0, 10)});
  EXPECT_DOUBLE_EQ(agent.epsilon(), 1.0);
  agent.update({0, 0, 0.0, 1, false, false});
  EXPECT_DOUBLE_EQ(agent.epsilon(), 1.0);  // not before the episode ends
  agent.update({1, 0, 0.0, 1, true, false});
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.9);
}

TEST(OnPolicyMcControl, RejectsBadOptions) {
  EXPECT_THROW(OnPolicyMcControl(2, 2, {.gamma = 2.0}), InvalidOption);
  try {
    OnPolicyMcControl(2, 2, {.epsilon = 1.5});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("epsilon"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OnPolicyMcControl(0, 2), InvalidOption);
}

// J(π) = Σ_s d0(s) v_π(s): the expected return of a game under π, exactly.
double expected_return(const mdp::FiniteMdp& model, const mdp::TabularPolicy& pi) {
  return model.start_distribution().dot(evaluate_policy_exact(model, pi, 1.0));
}

TEST(OnPolicyMcControl, ImprovesTheBlackjackPolicy) {
  // On the Blackjack environment (real dealing), ε = 0.1, from Q = 0 (all ties: the uniform
  // policy). Judged by the exact expected return J(π) = Σ d0(s) v_π(s) from the model:
  // J(uniform) = −0.424, J* = −0.0926. Over seeds 1..6, J of the learned ε-soft policy was
  // −0.240..−0.171 after 1,000 games and −0.135..−0.129 after 100,000, and its greedy part
  // −0.107..−0.099; each bound below leaves a margin of at least 0.015.
  const mdp::FiniteMdp model = mdp::blackjack_model();
  const double optimal = model.start_distribution().dot(value_iteration(model, {}).values);
  const double uniform = expected_return(model, mdp::TabularPolicy::uniform(model));
  EXPECT_NEAR(uniform, -0.424, 1e-3);
  EXPECT_NEAR(optimal, -0.0926, 1e-4);

  mdp::Blackjack env;
  OnPolicyMcControl agent(env, {.epsilon = 0.1});
  EXPECT_NEAR(expected_return(model, agent.policy()), uniform, 1e-12);
  Rng rng = make_rng(1);
  double first = 0.0;
  for (int e = 0; e < 1000; ++e) first += run_episode(env, agent, rng).total_reward;
  const double early = expected_return(model, agent.policy());
  for (int e = 0; e < 89'000; ++e) run_episode(env, agent, rng);
  double last = 0.0;
  for (int e = 0; e < 10'000; ++e) last += run_episode(env, agent, rng).total_reward;
  const double late = expected_return(model, agent.policy());
  const double greedy = expected_return(model, agent.greedy_policy());
  EXPECT_GT(early, -0.26);
  EXPECT_GT(late, -0.15);
  EXPECT_GT(late, early + 0.02);  // still improving after the first 1,000 games
  EXPECT_GT(greedy, -0.125);      // the greedy part is near optimal
  EXPECT_LE(greedy, optimal + 1e-12);
  // The games played also win more: the first 1,000 averaged −0.21, the last 10,000 −0.136.
  EXPECT_GT(last / 10'000, first / 1000);
}

TEST(OnPolicyMcControl, IsDeterministicPerSeed) {
  const auto learn = [](std::uint64_t seed) {
    mdp::Blackjack env;
    OnPolicyMcControl agent(env);
    Rng rng = make_rng(seed);
    run_episodes(env, agent, rng, 3000);
    return agent.q();
  };
  EXPECT_EQ(learn(9), learn(9));
  EXPECT_NE(learn(9), learn(10));
}

}  // namespace
}  // namespace rl::tabular
