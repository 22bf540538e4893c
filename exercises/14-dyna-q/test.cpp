// Checks of exercise 14, from one planning update by hand to Figure 8.2.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/rng.hpp"
#include "exercises/14-dyna-q/dyna_q.hpp"
#include "exercises/14-dyna-q/student_dyna.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/dyna_q.hpp"
#include "tabular/episode_loop.hpp"

namespace rl::exercises {
namespace {

// A model of 4 states and 2 actions; Q starts at 0.
struct Small {
  tabular::LegalActions legal{4, 2};
  tabular::DeterministicModel model{4, 2};
  tabular::ActionValues q = tabular::ActionValues::Zero(4, 2);
};

TEST(DynaPlanning, OnePlanningUpdateByHand) {
  // The model knows one pair: (0, 1) → R = 0, S′ = 1. With Q(1,·) = (0.5, 2), α = 0.1, γ = 0.95:
  //   target = 0 + 0.95·max(0.5, 2) = 1.9,  Q(0,1) = 0 + 0.1·(1.9 − 0) = 0.19.
  Small m;
  m.model.record(
      {.state = 0, .action = 1, .reward = 0.0, .next = 1, .terminated = false, .truncated = false});
  m.q(1, 0) = 0.5;
  m.q(1, 1) = 2.0;
  Rng rng = make_rng(1);
  dyna_q_planning(m.q, m.model, m.legal, 1, 0.1, 0.95, rng);
  EXPECT_NEAR(m.q(0, 1), 0.19, 1e-12) << hint(
      "one planning update of the only pair in the model: Q(0,1) + α [R + γ max_a Q(1,a) − "
      "Q(0,1)] = 0.1·(0 + 0.95·2)");
  EXPECT_EQ(m.q(0, 0), 0.0) << hint("(0, 0) was never tried: planning only replays tried pairs");
  EXPECT_EQ(m.q(1, 1), 2.0) << hint("only Q(S,A) of the simulated step changes, not Q(S′,·)");
}

TEST(DynaPlanning, ATerminalPredictionHasNoBootstrapTerm) {
  // (2, 0) → R = 1 at a terminal state 3, α = 0.5: target = 1, Q(2,0) = 0.5. Q(3,·) holds 5 to
  // show whether it is read (bootstrapping on it would give 0.5·(1 + 0.95·5) = 2.875).
  Small m;
  m.model.record(
      {.state = 2, .action = 0, .reward = 1.0, .next = 3, .terminated = true, .truncated = false});
  m.q(3, 0) = 5.0;
  m.q(3, 1) = 5.0;
  Rng rng = make_rng(2);
  dyna_q_planning(m.q, m.model, m.legal, 1, 0.5, 0.95, rng);
  EXPECT_NEAR(m.q(2, 0), 0.5, 1e-12) << hint(
      "the model says S′ is terminal (prediction.terminal): the target is R alone, no γ max Q");
}

TEST(DynaPlanning, MakesNUpdates) {
  // n = 3 on that pair from Q = 0 with α = 0.5: 0.5, then 0.75, then 0.875 (each step halves
  // the distance to the target 1). n = 0 changes nothing.
  Small m;
  m.model.record(
      {.state = 2, .action = 0, .reward = 1.0, .next = 3, .terminated = true, .truncated = false});
  Rng rng = make_rng(3);
  dyna_q_planning(m.q, m.model, m.legal, 3, 0.5, 0.95, rng);
  EXPECT_NEAR(m.q(2, 0), 0.875, 1e-12) << hint("n planning updates, each on a freshly drawn pair");
  const double after = m.q(2, 0);
  dyna_q_planning(m.q, m.model, m.legal, 0, 0.5, 0.95, rng);
  EXPECT_EQ(m.q(2, 0), after) << hint("n = 0: no planning at all (Dyna-Q is Q-learning)");
}

TEST(DynaPlanning, DrawsAnObservedStateThenOneOfItsTriedActions) {
  // State 0 was tried with action 0 only; state 1 with actions 0, 1 and 2 (a model of 3
  // actions). Each pair leads to a terminal with R = 1, so one planning update from Q = 0 sets
  // exactly the pair drawn to α = 0.5. The book's step (f) draws the state first: state 0 half
  // the time, each pair of state 1 a sixth. With 30,000 draws the standard deviation of a
  // frequency is at most 0.003; the tolerance 0.015 is five of them.
  tabular::LegalActions legal(3, 3);
  tabular::DeterministicModel model(3, 3);
  model.record(
      {.state = 0, .action = 0, .reward = 1.0, .next = 2, .terminated = true, .truncated = false});
  for (Action a = 0; a < 3; ++a) {
    model.record({.state = 1,
                  .action = a,
                  .reward = 1.0,
                  .next = 2,
                  .terminated = true,
                  .truncated = false});
  }
  std::vector<double> freq(6, 0.0);  // (0,0), (0,1), (0,2), (1,0), (1,1), (1,2)
  Rng rng = make_rng(4);
  const int draws = 30'000;
  for (int i = 0; i < draws; ++i) {
    tabular::ActionValues q = tabular::ActionValues::Zero(3, 3);
    dyna_q_planning(q, model, legal, 1, 0.5, 0.95, rng);
    for (int k = 0; k < 6; ++k) {
      if (q(k / 3, k % 3) != 0.0) freq[static_cast<std::size_t>(k)] += 1.0 / draws;
    }
  }
  EXPECT_NEAR(freq[0], 0.5, 0.015) << hint(
      "first a uniformly random observed state (model.random_observed_state), then one of its "
      "tried actions: state 0, tried once, gets half of the draws");
  for (int k = 3; k < 6; ++k) {
    EXPECT_NEAR(freq[static_cast<std::size_t>(k)], 1.0 / 6.0, 0.015)
        << "pair (1, " << k - 3 << ")"
        << hint(
               "state 1's three tried actions share the other half "
               "(model.random_tried_action(S, rng))");
  }
  EXPECT_EQ(freq[1] + freq[2], 0.0) << hint("untried pairs are never planned on");
}

TEST(DynaQ, EqualsTheToolkitOnTheDynaMaze) {
  // Five episodes of Dyna-Q with n = 5 on the Dyna maze, yours and tabular::DynaQ from the same
  // random numbers: the same Q. This holds when the state and then the action are drawn with
  // the model's two functions, once each per planning update, as tabular::DynaQ::plan does.
  const mdp::FiniteMdp maze = mdp::dyna_maze();
  mdp::MdpEnvironment env_yours(maze), env_toolkit(maze);
  Rng rng_yours = make_rng(5), rng_toolkit = make_rng(5);
  const tabular::DynaQOptions options{
      .alpha = 0.1, .gamma = 0.95, .epsilon = 0.1, .planning_steps = 5};
  StudentDynaQ yours(env_yours, options);
  tabular::DynaQ toolkit(env_toolkit, options);
  for (int e = 0; e < 5; ++e) {
    const tabular::EpisodeStats a = tabular::run_episode(env_yours, yours, rng_yours);
    const tabular::EpisodeStats b = tabular::run_episode(env_toolkit, toolkit, rng_toolkit);
    ASSERT_EQ(a.steps, b.steps) << "episode " << e + 1
                                << hint("the same random numbers should give the same episodes");
  }
  EXPECT_LT((yours.q() - toolkit.q()).cwiseAbs().maxCoeff(), 1e-12)
      << hint("the same episodes and planning draws should give tabular::DynaQ's Q");
}

// Steps per episode of Dyna-Q with n planning steps on the Dyna maze, mean over 30 runs
// (α = 0.1, γ = 0.95, ε = 0.1, Q_0 = 0), 50 episodes.
std::vector<double> steps_per_episode(int n) {
  const mdp::FiniteMdp maze = mdp::dyna_maze();
  std::vector<double> mean(50, 0.0);
  for (int r = 0; r < 30; ++r) {
    mdp::MdpEnvironment env(maze);
    Rng rng = make_rng(82, static_cast<std::uint64_t>(30 * n + r));
    StudentDynaQ agent(env, {.alpha = 0.1, .gamma = 0.95, .epsilon = 0.1, .planning_steps = n});
    for (std::size_t e = 0; e < 50; ++e) {
      mean[e] += tabular::run_episode(env, agent, rng, {.max_steps = 100'000}).steps / 30.0;
    }
  }
  return mean;
}

TEST(Figure8_2, FiftyPlanningStepsFindTheShortPathWithinAFewEpisodes) {
  // S&B Figure 8.2: with n = 50 the agent is on a path of about 14 steps (the shortest; with
  // ε = 0.1 a little longer on average) by the third episode; with n = 0 the second episode
  // still takes hundreds of steps and the path is found only after tens of episodes. The
  // toolkit's DynaQ gives about 18 steps for n = 50 from episode 3 on, about 700 for n = 0 in
  // episode 2.
  const std::vector<double> n50 = steps_per_episode(50);
  const std::vector<double> n0 = steps_per_episode(0);
  const double n50_late = std::accumulate(n50.begin() + 2, n50.end(), 0.0) / 48.0;
  EXPECT_LT(n50_late, 20.0) << hint(
      "n = 50 should follow a path of about 14-18 steps from episode 3 on: is each planning "
      "update a Q-learning backup of the drawn pair?");
  EXPECT_LT(n50[2], 30.0) << hint("by episode 3 the planning agent knows the way");
  EXPECT_GT(n0[1], 200.0) << hint("n = 0 is plain Q-learning: its episode 2 is still long");
  EXPECT_GT(std::accumulate(n0.begin() + 1, n0.begin() + 10, 0.0),
            3.0 * std::accumulate(n50.begin() + 1, n50.begin() + 10, 0.0))
      << hint("over episodes 2-10, n = 0 takes far more steps than n = 50");
}

}  // namespace
}  // namespace rl::exercises
