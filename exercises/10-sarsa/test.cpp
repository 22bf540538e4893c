// Checks of exercise 10, from one update by hand to Figure 6.3.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/rng.hpp"
#include "exercises/10-sarsa/sarsa_update.hpp"
#include "exercises/10-sarsa/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/sarsa.hpp"

namespace rl::exercises {
namespace {

using mdp::ActionValues;
using mdp::Transition;

TEST(SarsaUpdate, OneUpdateByHand) {
  ActionValues q = ActionValues::Zero(6, 3);
  q(3, 1) = -2.0;
  q(5, 2) = -4.0;
  // target = R + γ Q(S′,A′) = −1 + 0.9·(−4) = −4.6; Q(S,A) = −2 + 0.5·(−4.6 − (−2)) = −3.3.
  const Transition t{
      .state = 3, .action = 1, .reward = -1.0, .next = 5, .terminated = false, .truncated = false};
  const double v = sarsa_update(q, t, 2, 0.5, 0.9);
  EXPECT_NEAR(q(3, 1), -3.3, 1e-12) << hint(
      "Q(S,A) + α [R + γ Q(S′,A′) − Q(S,A)] with Q(S,A) = −2, R = −1, γ = 0.9, Q(S′,A′) = −4 and "
      "α = 0.5 is −3.3");
  EXPECT_NEAR(v, -3.3, 1e-12) << hint("return the new value of Q(S,A)");
}

TEST(SarsaUpdate, BootstrapsOnTheActionTakenNext) {
  ActionValues q = ActionValues::Zero(4, 3);
  q(2, 0) = 1.0;  // Q(S′,·) = 1, 5, −3: the best is 5, the mean 1, the action taken next −3
  q(2, 1) = 5.0;
  q(2, 2) = -3.0;
  const Transition t{
      .state = 0, .action = 1, .reward = 0.0, .next = 2, .terminated = false, .truncated = false};
  // α = 1, γ = 1: Q(S,A) becomes the target itself, 0 + Q(S′, A′ = 2) = −3.
  sarsa_update(q, t, 2, 1.0, 1.0);
  EXPECT_NEAR(q(0, 1), -3.0, 1e-12) << hint(
      "SARSA's target uses Q(S′,A′) for the action A′ = next_action that the agent will take "
      "in S′, not the largest Q(S′,·) (that would be Q-learning) nor an average");
}

TEST(SarsaUpdate, ATerminalNextStateHasNoValue) {
  ActionValues q = ActionValues::Constant(3, 2, 7.0);  // even S′'s row holds 7s
  q(0, 1) = -0.5;
  const Transition t{
      .state = 0, .action = 1, .reward = -1.0, .next = 2, .terminated = true, .truncated = false};
  // target = R = −1; Q(S,A) = −0.5 + 0.5·(−1 − (−0.5)) = −0.75.
  sarsa_update(q, t, -1, 0.5, 1.0);
  EXPECT_NEAR(q(0, 1), -0.75, 1e-12) << hint(
      "after a terminal S′ nothing follows: the target is R alone, whatever the table holds "
      "for S′ (and next_action is -1 there, not an action)");
}

TEST(SarsaUpdate, ATimeLimitIsNotTerminal) {
  ActionValues q = ActionValues::Zero(3, 2);
  q(2, 0) = -10.0;
  const Transition t{
      .state = 1, .action = 0, .reward = -1.0, .next = 2, .terminated = false, .truncated = true};
  // The episode was cut, S′ is not terminal: target = −1 + 1·(−10) = −11, Q = 0 + 0.1·(−11).
  sarsa_update(q, t, 0, 0.1, 1.0);
  EXPECT_NEAR(q(1, 0), -1.1, 1e-12) << hint(
      "t.truncated means the episode was stopped by a time limit, not that S′ is terminal: "
      "bootstrap on Q(S′,A′) as usual; only t.terminated drops it");
}

TEST(SarsaUpdate, ChangesOnlyTheEntryOfSAndA) {
  ActionValues q = ActionValues::Constant(5, 4, 2.0);
  const ActionValues before = q;
  const Transition t{
      .state = 4, .action = 3, .reward = 1.0, .next = 0, .terminated = false, .truncated = false};
  sarsa_update(q, t, 2, 0.25, 0.5);
  // target = 1 + 0.5·2 = 2 = Q(S,A): the TD error is 0 and nothing moves.
  EXPECT_NEAR(q(4, 3), 2.0, 1e-12)
      << hint("when the target equals Q(S,A) the update changes nothing");
  q(4, 3) = before(4, 3);
  EXPECT_TRUE(q == before) << hint(
      "only Q(S,A) = q(t.state, t.action) may change: Q(S′,A′) is read, not written");
}

TEST(SarsaUpdate, EqualsTheToolkitOnEveryStepOfTheWindyGridworld) {
  // The toolkit's Sarsa learns for 20 episodes; after each of its updates your function gets
  // the same transition and the same table (the entry is then set to the toolkit's value, so
  // one slip does not spread). The two must agree to rounding.
  const mdp::FiniteMdp windy = mdp::windy_gridworld();
  mdp::MdpEnvironment env(windy);
  tabular::Sarsa agent(env, {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1});
  ActionValues mine = agent.q();
  Rng rng = make_rng(42);
  int steps = 0;
  int wrong = 0;
  std::string first;
  for (int e = 0; e < 20; ++e) {
    tabular::run_episode(
        env, agent, rng,
        {.on_step =
             [&](const tabular::StepInfo& i) {
               const tabular::Update& u = i.update;
               ++steps;
               const double v = sarsa_update(mine, i.transition, u.next_action, 0.5, 1.0);
               if (std::abs(v - u.new_value) > 1e-9 && wrong++ == 0) {
                 first = fmt::format(
                     "episode {}, step {}: Q(s={},a={}) = {} with R = {}, S′ = {}, A′ = {}{}: "
                     "yours "
                     "gives {}, the toolkit {}",
                     e + 1, i.step, u.state, u.action, u.old_value, u.reward, i.transition.next,
                     u.next_action, i.transition.terminated ? " (terminal)" : "", v, u.new_value);
               }
               mine(u.state, u.action) = u.new_value;
             }},
        {.max_steps = 100'000});
  }
  EXPECT_EQ(wrong, 0) << "updates that differ from the toolkit's: " << wrong << " of " << steps
                      << "; the first: " << first
                      << hint("compare that step with eq. 6.7 worked by hand");
  EXPECT_TRUE(mine == agent.q()) << hint(
      "your function changed entries other than Q(S,A) during the run");
}

// Steps of the greedy episode (ties: the first action) from the start, or -1 if it does not
// reach the goal within 1000 steps.
int greedy_steps(const mdp::FiniteMdp& m, const ActionValues& q) {
  mdp::MdpEnvironment env(m);
  Rng rng = make_rng(1);
  State s = env.reset(rng);
  for (int t = 1; t <= 1000; ++t) {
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

// Runs `agent` for 170 episodes; returns the total time steps and adds the mean steps of
// episodes 121-170 to `late`. Stops early past 10^6 steps (an update that never learns the way).
template <class Agent>
long long windy_episodes(mdp::MdpEnvironment& env, Agent& agent, Rng& rng, double& late) {
  long long steps = 0;
  for (int e = 0; e < 170 && steps < 1'000'000; ++e) {
    const int n = tabular::run_episode(env, agent, rng, {.max_steps = 100'000}).steps;
    steps += n;
    if (e >= 120) late += n / 50.0;
  }
  return steps;
}

TEST(Figure6_3, SarsaLearnsTheWindyGridworldLikeTheBook) {
  // S&B Figure 6.3: 170 episodes take about 8000 time steps, the first episode thousands of
  // them, and the greedy path ends close to the shortest (15 steps). Ten runs of your SARSA and
  // of the toolkit's on the same ten streams. The mean total is held to the book's 8000 ± 1500
  // (the toolkit's runs spread over 8000-8900); the mean length of episodes 121-170 to the
  // toolkit's ± 3 steps (about 23 there: still learning, on the way to the book's 17). With a
  // constant α the greedy policy of some runs is caught in a loop after 170 episodes (as in
  // lesson-control); those learn on until it reaches G (at most 200 more episodes), and then
  // in at least 8 runs of 10 it takes at most 20 steps.
  const mdp::FiniteMdp windy = mdp::windy_gridworld();
  mdp::MdpEnvironment env(windy);
  const int runs = 10;
  double total = 0.0;
  double late = 0.0;
  double toolkit_late = 0.0;
  int short_paths = 0;
  for (int r = 0; r < runs; ++r) {
    const std::uint64_t seed = derive_seed(2024, static_cast<std::uint64_t>(r));
    StudentSarsa agent(env, 0.5, 1.0, 0.1);
    Rng rng = make_rng(seed);
    total += static_cast<double>(windy_episodes(env, agent, rng, late)) / runs;
    int g = greedy_steps(windy, agent.q());
    for (int more = 0; g < 0 && more < 200; ++more) {
      tabular::run_episode(env, agent, rng, {.max_steps = 100'000});
      g = greedy_steps(windy, agent.q());
    }
    if (g > 0 && g <= 20) ++short_paths;

    tabular::Sarsa toolkit(env, {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1});
    Rng toolkit_rng = make_rng(seed);
    windy_episodes(env, toolkit, toolkit_rng, toolkit_late);
  }
  late /= runs;
  toolkit_late /= runs;
  EXPECT_NEAR(total, 8000.0, 1500.0) << hint(
      "170 episodes should take about 8000 time steps in all: check the update against eq. 6.7");
  EXPECT_NEAR(late, toolkit_late, 3.0) << hint(
      "episodes 121-170 should take as many steps as with the toolkit's SARSA: fewer or more means "
      "another target");
  EXPECT_GE(short_paths, 8) << hint(
      "the greedy policy should reach G in at most 20 steps (the shortest path takes 15)");
}

}  // namespace
}  // namespace rl::exercises
