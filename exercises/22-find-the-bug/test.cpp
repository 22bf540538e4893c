// Checks of exercise 22 (find the bug), from updates by hand to Figure 6.4.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "exercises/22-find-the-bug/expected_sarsa_update.hpp"
#include "exercises/22-find-the-bug/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/expected_sarsa.hpp"

namespace rl::exercises {
namespace {

using mdp::ActionValues;
using mdp::Transition;

// A table of 2 states and 4 actions with the row of S′ = 1 set to `next`, Q(0, 0) = q00.
ActionValues two_states(double q00, const std::array<double, 4>& next) {
  ActionValues q = ActionValues::Zero(2, 4);
  q(0, 0) = q00;
  for (int a = 0; a < 4; ++a) q(1, a) = next[static_cast<std::size_t>(a)];
  return q;
}

TEST(ExpectedSarsaUpdate, OneGreedyActionByHand) {
  // Q(S′,·) = 2, −1, 0, 3 and ε = 0.2: π = 0.05 for each action, plus 0.8 for the greedy one
  // (action 3), so Σ π Q = 0.05·(2 − 1 + 0 + 3) + 0.8·3 = 2.6. R = −1, γ = 0.5: the target is
  // −1 + 0.5·2.6 = 0.3, and Q(S,A) = 1 + 0.5·(0.3 − 1) = 0.65.
  ActionValues q = two_states(1.0, {2.0, -1.0, 0.0, 3.0});
  const Transition t{
      .state = 0, .action = 0, .reward = -1.0, .next = 1, .terminated = false, .truncated = false};
  const double v = expected_sarsa_update(q, t, 0.5, 0.5, 0.2);
  EXPECT_NEAR(q(0, 0), 0.65, 1e-12) << hint(
      "Σ_a π(a|S′) Q(S′,a) = 2.6 here: each action has ε/|A| = 0.05, the greedy one 0.8 more");
  EXPECT_NEAR(v, 0.65, 1e-12) << hint("return the new value of Q(S,A)");
}

TEST(ExpectedSarsaUpdate, TiedGreedyActionsShareOneMinusEpsilon) {
  // Q(S′,·) = 4, 4, 0, 0 and ε = 0.1: each action 0.025, the two greedy ones 0.45 more each:
  // Σ π Q = 0.025·8 + 0.9·4 = 3.8. α = 1, γ = 1, R = 0: Q(S,A) becomes 3.8.
  ActionValues q = two_states(0.0, {4.0, 4.0, 0.0, 0.0});
  const Transition t{
      .state = 0, .action = 0, .reward = 0.0, .next = 1, .terminated = false, .truncated = false};
  expected_sarsa_update(q, t, 1.0, 1.0, 0.1);
  EXPECT_NEAR(q(0, 0), 3.8, 1e-12)
      << hint("k tied greedy actions share 1 − ε: (1 − ε)/k each, on top of ε/|A|");
}

TEST(ExpectedSarsaUpdate, EpsilonZeroIsTheMaxAndEpsilonOneTheMean) {
  // Q(S′,·) = 1, 2, 6, −1: the max is 6 (ε = 0, Q-learning's target), the mean 2 (ε = 1).
  const Transition t{
      .state = 0, .action = 0, .reward = 0.0, .next = 1, .terminated = false, .truncated = false};
  ActionValues q = two_states(0.0, {1.0, 2.0, 6.0, -1.0});
  expected_sarsa_update(q, t, 1.0, 1.0, 0.0);
  EXPECT_NEAR(q(0, 0), 6.0, 1e-12) << hint("with ε = 0, π is greedy: Σ π Q = max_a Q(S′,a)");
  q = two_states(0.0, {1.0, 2.0, 6.0, -1.0});
  expected_sarsa_update(q, t, 1.0, 1.0, 1.0);
  EXPECT_NEAR(q(0, 0), 2.0, 1e-12) << hint("with ε = 1, π is uniform: Σ π Q = mean_a Q(S′,a)");
}

TEST(ExpectedSarsaUpdate, ATimeLimitIsNotTerminal) {
  // Cut by a time limit: S′ is not terminal. Q(S′,·) = −2, −4, −4, −4 and ε = 0.1:
  // Σ π Q = 0.025·(−14) + 0.9·(−2) = −2.15; the target is −1 + 1·(−2.15) = −3.15 and
  // Q(S,A) = 0 + 0.5·(−3.15) = −1.575.
  ActionValues q = two_states(0.0, {-2.0, -4.0, -4.0, -4.0});
  const Transition t{
      .state = 0, .action = 0, .reward = -1.0, .next = 1, .terminated = false, .truncated = true};
  expected_sarsa_update(q, t, 0.5, 1.0, 0.1);
  EXPECT_NEAR(q(0, 0), -1.575, 1e-12) << hint(
      "an episode stopped by a time limit has not ended in a terminal state: it bootstraps");
}

TEST(ExpectedSarsaUpdate, TheLastStepOfAnEpisode) {
  // Every entry starts optimistic at 5 (S&B §2.6), the row of S′ too. This step ends the
  // episode with R = −1; α = 0.5: Q(S,A) = 5 + 0.5·(−1 − 5) = 2.
  ActionValues q = two_states(5.0, {5.0, 5.0, 5.0, 5.0});
  const Transition t{
      .state = 0, .action = 0, .reward = -1.0, .next = 1, .terminated = true, .truncated = false};
  expected_sarsa_update(q, t, 0.5, 1.0, 0.1);
  EXPECT_NEAR(q(0, 0), 2.0, 1e-12) << hint(
      "Q(S,A) = 5 should move half-way to a target of −1. This transition differs from those "
      "of the checks above in one field: what does the book say follows it?");
}

TEST(ExpectedSarsaUpdate, EqualsTheToolkitOnEveryStepFromAnOptimisticStart) {
  // The toolkit's ExpectedSarsa learns cliff walking for 50 episodes from Q_0 = 5 in every
  // entry; after each of its updates your function gets the same transition and the same table
  // (the entry is then set to the toolkit's value, so one slip does not spread). The two must
  // agree to rounding.
  const mdp::FiniteMdp cliff = mdp::cliff_walking();
  mdp::MdpEnvironment env(cliff);
  tabular::ExpectedSarsa agent(env, {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1, .initial_q = 5.0});
  ActionValues mine = agent.q();
  Rng rng = make_rng(42);
  int steps = 0;
  int wrong = 0;
  std::string first;
  for (int e = 0; e < 50; ++e) {
    tabular::run_episode(
        env, agent, rng,
        {.on_step =
             [&](const tabular::StepInfo& i) {
               const tabular::Update& u = i.update;
               ++steps;
               const double v = expected_sarsa_update(mine, i.transition, 0.5, 1.0, 0.1);
               if (std::abs(v - u.new_value) > 1e-9 && wrong++ == 0) {
                 first = fmt::format(
                     "episode {}, step {}: Q(s={},a={}) = {} with R = {}, S′ = {}: "
                     "yours gives {}, the toolkit {}",
                     e + 1, i.step, u.state, u.action, u.old_value, u.reward, i.transition.next, v,
                     u.new_value);
               }
               mine(u.state, u.action) = u.new_value;
             }},
        {.max_steps = 100'000});
  }
  EXPECT_EQ(wrong, 0) << "updates that differ from the toolkit's: " << wrong << " of " << steps
                      << "; the first: " << first
                      << hint("look at that step's transition in full, and work it by hand");
  EXPECT_TRUE(mine == agent.q()) << hint("only Q(S,A) may change");
}

// The mean sum of rewards of episodes 401-500 of one run.
template <class Agent>
double last_100(mdp::MdpEnvironment& env, Agent& agent, Rng& rng) {
  double sum = 0.0;
  for (int e = 0; e < 500; ++e) {
    const double r = tabular::run_episode(env, agent, rng, {.max_steps = 10'000}).total_reward;
    if (e >= 400) sum += r / 100.0;
  }
  return sum;
}

TEST(Figure6_4, ExpectedSarsaOnCliffWalkingFromZero) {
  // S&B Example 6.6 with Expected SARSA (Figure 6.4 in lesson-control), Q_0 = 0, α = 0.5,
  // ε = 0.1: 50 runs of 500 episodes against the toolkit's on the same streams. The means over
  // the last 100 episodes have a standard error of about 1 point, so ±5 is noise-proof.
  const mdp::FiniteMdp cliff = mdp::cliff_walking();
  mdp::MdpEnvironment env(cliff);
  const int runs = 50;
  double yours = 0.0;
  double toolkit = 0.0;
  for (int r = 0; r < runs; ++r) {
    const std::uint64_t seed = derive_seed(69, static_cast<std::uint64_t>(r));
    StudentExpectedSarsa agent(env, 0.5, 1.0, 0.1);
    Rng rng = make_rng(seed);
    yours += last_100(env, agent, rng) / runs;
    tabular::ExpectedSarsa reference(env, {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1});
    Rng rng_t = make_rng(seed);
    toolkit += last_100(env, reference, rng_t) / runs;
  }
  EXPECT_NEAR(yours, toolkit, 5.0) << hint(
      "the online sum of rewards per episode should match the toolkit's Expected SARSA (about "
      "−20 over the last 100 episodes)");
}

}  // namespace
}  // namespace rl::exercises
