// Checks of exercise 11, from one update by hand to Figure 6.4.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "exercises/11-q-learning/q_learning_update.hpp"
#include "exercises/11-q-learning/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/q_learning.hpp"
#include "tabular/sarsa.hpp"

namespace rl::exercises {
namespace {

using mdp::ActionValues;
using mdp::Transition;

const std::vector<Action> kAll4 = {0, 1, 2, 3};

TEST(QLearningUpdate, OneUpdateByHand) {
  ActionValues q = ActionValues::Zero(6, 4);
  q(2, 3) = -4.0;
  q(5, 0) = -3.0;  // Q(S′,·) = −3, −1, −7, −2: the max is −1
  q(5, 1) = -1.0;
  q(5, 2) = -7.0;
  q(5, 3) = -2.0;
  // target = R + γ max_a Q(S′,a) = −1 + 1·(−1) = −2; Q(S,A) = −4 + 0.5·(−2 − (−4)) = −3.
  const Transition t{
      .state = 2, .action = 3, .reward = -1.0, .next = 5, .terminated = false, .truncated = false};
  const double v = q_learning_update(q, t, kAll4, 0.5, 1.0);
  EXPECT_NEAR(q(2, 3), -3.0, 1e-12) << hint(
      "Q(S,A) + α [R + γ max_a Q(S′,a) − Q(S,A)] with Q(S,A) = −4, R = −1, max_a Q(S′,a) = −1, "
      "γ = 1 and α = 0.5 is −3");
  EXPECT_NEAR(v, -3.0, 1e-12) << hint("return the new value of Q(S,A)");
}

TEST(QLearningUpdate, DiscountsTheMax) {
  ActionValues q = ActionValues::Zero(3, 2);
  q(1, 0) = 10.0;
  q(1, 1) = 4.0;
  const Transition t{
      .state = 0, .action = 1, .reward = 2.0, .next = 1, .terminated = false, .truncated = false};
  // α = 1: Q(S,A) becomes the target, 2 + 0.9·10 = 11.
  q_learning_update(q, t, std::vector<Action>{0, 1}, 1.0, 0.9);
  EXPECT_NEAR(q(0, 1), 11.0, 1e-12) << hint("γ multiplies max_a Q(S′,a), not the reward");
}

TEST(QLearningUpdate, TheMaxRunsOverTheLegalActionsOnly) {
  ActionValues q = ActionValues::Zero(3, 3);
  q(2, 1) = -5.0;  // in S′ only actions 1 and 2 are legal: the 0 of action 0 is not a value
  q(2, 2) = -2.0;
  const Transition t{
      .state = 0, .action = 0, .reward = 0.0, .next = 2, .terminated = false, .truncated = false};
  q_learning_update(q, t, std::vector<Action>{1, 2}, 1.0, 1.0);
  EXPECT_NEAR(q(0, 0), -2.0, 1e-12) << hint(
      "take the max over next_actions, the actions legal in S′: the table's entries of other "
      "actions are unused (here they hold a 0 that no action can earn)");
}

TEST(QLearningUpdate, ATerminalNextStateHasNoValue) {
  ActionValues q = ActionValues::Constant(3, 2, 7.0);  // even S′'s row holds 7s
  q(0, 1) = -0.5;
  const Transition t{
      .state = 0, .action = 1, .reward = -1.0, .next = 2, .terminated = true, .truncated = false};
  // target = R = −1; Q(S,A) = −0.5 + 0.5·(−1 − (−0.5)) = −0.75.
  q_learning_update(q, t, std::vector<Action>{0, 1}, 0.5, 1.0);
  EXPECT_NEAR(q(0, 1), -0.75, 1e-12) << hint(
      "after a terminal S′ (t.terminated) nothing follows: the target is R alone, whatever the "
      "table holds for S′");
  q(0, 1) = -0.5;
  q_learning_update(q, t, {}, 0.5, 1.0);  // as the learner calls it: a terminal has no actions
  EXPECT_NEAR(q(0, 1), -0.75, 1e-12) << hint(
      "a terminal S′ has no legal actions: a max over none of them is not a value (−∞, or "
      "reading past the end); check t.terminated first");
}

TEST(QLearningUpdate, ATimeLimitIsNotTerminal) {
  ActionValues q = ActionValues::Zero(3, 2);
  q(2, 0) = -10.0;
  q(2, 1) = -20.0;
  const Transition t{
      .state = 1, .action = 0, .reward = -1.0, .next = 2, .terminated = false, .truncated = true};
  // The episode was cut, S′ is not terminal: target = −1 + 1·(−10) = −11, Q = 0 + 0.1·(−11).
  q_learning_update(q, t, std::vector<Action>{0, 1}, 0.1, 1.0);
  EXPECT_NEAR(q(1, 0), -1.1, 1e-12) << hint(
      "t.truncated means the episode was stopped by a time limit, not that S′ is terminal: "
      "bootstrap on max_a Q(S′,a) as usual; only t.terminated drops it");
}

TEST(QLearningUpdate, EqualsTheToolkitOnEveryStepOfCliffWalking) {
  // The toolkit's QLearning learns for 50 episodes; after each of its updates your function
  // gets the same transition and the same table (the entry is then set to the toolkit's value,
  // so one slip does not spread). The two must agree to rounding.
  const mdp::FiniteMdp cliff = mdp::cliff_walking();
  mdp::MdpEnvironment env(cliff);
  tabular::QLearning agent(env, {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1});
  ActionValues mine = agent.q();
  Rng rng = make_rng(42);
  int steps = 0;
  int wrong = 0;
  std::string first;
  for (int e = 0; e < 50; ++e) {
    tabular::run_episode(
        env, agent, rng, {.on_step = [&](const tabular::StepInfo& i) {
          const tabular::Update& u = i.update;
          ++steps;
          const double v = q_learning_update(mine, i.transition,
                                             agent.legal_actions()(i.transition.next), 0.5, 1.0);
          if (std::abs(v - u.new_value) > 1e-9 && wrong++ == 0) {
            first = fmt::format(
                "episode {}, step {}: Q(s={},a={}) = {} with R = {}, S′ = {}{}: yours gives {}, "
                "the toolkit {}",
                e + 1, i.step, u.state, u.action, u.old_value, u.reward, i.transition.next,
                i.transition.terminated ? " (terminal)" : "", v, u.new_value);
          }
          mine(u.state, u.action) = u.new_value;
        }});
  }
  EXPECT_EQ(wrong, 0) << "updates that differ from the toolkit's: " << wrong << " of " << steps
                      << "; the first: " << first
                      << hint("compare that step with eq. 6.8 worked by hand");
  EXPECT_TRUE(mine == agent.q()) << hint(
      "your function changed entries other than Q(S,A) during the run");
}

// The greedy episode from the start (ties: the first action): its steps, or -1 if it does not
// reach the goal within 200 steps.
int greedy_steps(const mdp::FiniteMdp& m, const ActionValues& q) {
  mdp::MdpEnvironment env(m);
  Rng rng = make_rng(1);
  State s = env.reset(rng);
  for (int t = 1; t <= 200; ++t) {
    Action best = 0;
    for (Action a = 1; a < static_cast<Action>(q.cols()); ++a) {
      if (q(s, a) > q(s, best)) best = a;
    }
    const mdp::StepResult r = env.step(best, rng);
    if (r.terminated) return t;
    s = r.next;
  }
  return -1;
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

TEST(Figure6_4, QLearningLearnsThePathAlongTheCliff) {
  // S&B Example 6.6 / Figure 6.4 (α = 0.5, ε = 0.1): Q-learning learns the optimal path right
  // along the cliff (13 steps), and its online sum of rewards per episode stays near −50 (its
  // ε-greedy steps fall off the edge now and then), below SARSA's near −25. 50 runs of 500
  // episodes; the means over the last 100 episodes have a standard error of about 1 (the
  // toolkit's runs spread by about 7), so ±5 around the toolkit's Q-learning on the same
  // streams is noise-proof, and the gap to SARSA (about 25) leaves a wide margin.
  const mdp::FiniteMdp cliff = mdp::cliff_walking();
  mdp::MdpEnvironment env(cliff);
  const int runs = 50;
  double yours = 0.0;
  double toolkit = 0.0;
  double sarsa = 0.0;
  int along_the_cliff = 0;
  for (int r = 0; r < runs; ++r) {
    const std::uint64_t seed = derive_seed(66, static_cast<std::uint64_t>(r));
    StudentQLearning agent(env, 0.5, 1.0, 0.1);
    Rng rng = make_rng(seed);
    yours += last_100(env, agent, rng) / runs;
    if (greedy_steps(cliff, agent.q()) == 13) ++along_the_cliff;
    tabular::QLearning q_learning(env, {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1});
    Rng rng_q = make_rng(seed);
    toolkit += last_100(env, q_learning, rng_q) / runs;
    tabular::Sarsa on_policy(env, {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1});
    Rng rng_s = make_rng(seed);
    sarsa += last_100(env, on_policy, rng_s) / runs;
  }
  EXPECT_GE(along_the_cliff, 45) << hint(
      "the greedy path of Q-learning should be the optimal one, 13 steps right along the cliff, "
      "in (nearly) every run");
  EXPECT_NEAR(yours, toolkit, 5.0)
      << hint("the online sum of rewards (the toolkit's Q-learning: about −50) should match");
  EXPECT_LT(yours, sarsa - 15.0) << hint(
      "Q-learning's online sum of rewards stays well below SARSA's (about −50 against −25): it "
      "learns the values of the greedy policy, not of the ε-greedy one it follows");
}

}  // namespace
}  // namespace rl::exercises
