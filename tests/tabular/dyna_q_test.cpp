// Dyna-Q (S&B §8.2): the deterministic model, hand-computed real and planning updates, the
// first episode as an exact random walk, planning shortening episode 2 (Example 8.1), options.
#include "tabular/dyna_q.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"

namespace rl::tabular {
namespace {

static_assert(Learner<DynaQ> && RandomizedLearner<DynaQ>);

TEST(DeterministicModel, RecordsAndReplacesTransitions) {
  DeterministicModel model(3, 2);
  EXPECT_TRUE(model.empty());
  model.record({0, 1, 2.0, 2, true, false});
  ASSERT_TRUE(model.tried(0, 1));
  EXPECT_FALSE(model.tried(0, 0));
  EXPECT_DOUBLE_EQ(model.predict(0, 1).reward, 2.0);
  EXPECT_EQ(model.predict(0, 1).next, 2);
  EXPECT_TRUE(model.predict(0, 1).terminal);
  // The world changed: the newer observation replaces the older one, the lists do not grow.
  model.record({0, 1, -1.0, 1, false, false});
  EXPECT_DOUBLE_EQ(model.predict(0, 1).reward, -1.0);
  EXPECT_EQ(model.predict(0, 1).next, 1);
  EXPECT_FALSE(model.predict(0, 1).terminal);
  model.record({1, 0, 0.0, 0, false, false});
  model.record({0, 0, 0.0, 0, false, false});
  EXPECT_EQ(model.num_tried_pairs(), 3);
  ASSERT_EQ(model.observed_states().size(), 2u);
  EXPECT_EQ(model.observed_states()[0], 0);
  EXPECT_EQ(model.observed_states()[1], 1);
  ASSERT_EQ(model.tried_actions(0).size(), 2u);
  EXPECT_EQ(model.tried_actions(0)[0], 1);
  EXPECT_EQ(model.tried_actions(0)[1], 0);
  EXPECT_EQ(model.tried_actions(2).size(), 0u);
}

TEST(DeterministicModel, SamplesAStateThenAnActionTakenInIt) {
  // Step (f) of the book's box: a random observed state, then a random action taken in it. With
  // two actions tried in state 0 and one in state 1, (1, 0) comes up half of the time (uniform
  // pairs would give 1/3). 20,000 draws: standard error 0.0035, so ±0.02 is over 5 of them.
  DeterministicModel model(2, 2);
  model.record({0, 0, 0.0, 1, false, false});
  model.record({0, 1, 0.0, 1, false, false});
  model.record({1, 0, 0.0, 0, false, false});
  Rng rng = make_rng(3);
  int state1 = 0;
  const int draws = 20000;
  for (int i = 0; i < draws; ++i) {
    const State s = model.random_observed_state(rng);
    const Action a = model.random_tried_action(s, rng);
    ASSERT_TRUE(model.tried(s, a));
    state1 += s == 1 ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(state1) / draws, 0.5, 0.02);
}

TEST(DynaQ, RealAndPlanningUpdatesByHand) {
  // α = 0.5, γ = 0.9, n = 2, Q(1,·) = (2, 4). The real step (s=0, a=1, r=1, s′=1):
  //   (d) target = 1 + 0.9·max(2, 4) = 4.6, Q(0,1) = 0 + 0.5·4.6 = 2.3
  //   (e) Model(0,1) = (1, s′=1), the only pair in the model, so both planning updates take it:
  //   (f) Q(0,1) = 2.3 + 0.5·(4.6 − 2.3) = 3.45, then 3.45 + 0.5·(4.6 − 3.45) = 4.025
  DynaQ agent(3, 2, {.alpha = 0.5, .gamma = 0.9, .planning_steps = 2});
  agent.set_q(1, 0, 2.0);
  agent.set_q(1, 1, 4.0);
  std::vector<Update> planned;
  agent.set_planning_observer([&](const Update& u) { planned.push_back(u); });
  Rng rng = make_rng(1);
  const Update real = agent.update({0, 1, 1.0, 1, false, false}, rng);
  EXPECT_EQ(real.kind, Target::Max);
  EXPECT_DOUBLE_EQ(real.bootstrap, 4.0);
  EXPECT_DOUBLE_EQ(real.target, 4.6);
  EXPECT_DOUBLE_EQ(real.new_value, 2.3);
  ASSERT_EQ(planned.size(), 2u);
  EXPECT_EQ(planned[0].state, 0);
  EXPECT_EQ(planned[0].action, 1);
  EXPECT_DOUBLE_EQ(planned[0].old_value, 2.3);
  EXPECT_DOUBLE_EQ(planned[0].target, 4.6);
  EXPECT_DOUBLE_EQ(planned[0].td_error, 2.3);
  EXPECT_DOUBLE_EQ(planned[0].new_value, 3.45);
  EXPECT_DOUBLE_EQ(planned[1].new_value, 4.025);
  EXPECT_DOUBLE_EQ(agent.q()(0, 1), 4.025);
  EXPECT_EQ(agent.updates(), 3);
  EXPECT_EQ(agent.real_steps(), 1);

  // A planning update sees the current Q: with Q(1,1) = 6 the model's (1, s′=1) gives
  // target = 1 + 0.9·6 = 6.4, δ = 6.4 − 4.025 = 2.375, Q(0,1) = 4.025 + 0.5·2.375 = 5.2125.
  agent.set_q(1, 1, 6.0);
  const Update p = agent.plan(rng);
  EXPECT_DOUBLE_EQ(p.target, 6.4);
  EXPECT_DOUBLE_EQ(p.td_error, 2.375);
  EXPECT_DOUBLE_EQ(p.new_value, 5.2125);
}

TEST(DynaQ, PlanningDoesNotBootstrapFromATerminalState) {
  // The learner is built without an environment, so the terminal state 2 has "legal" actions
  // with Q = initial_q = 5; the model remembers that s′ was terminal, so the target is R = 1.
  // Real: Q(0,0) = 5 + 0.5·(1 − 5) = 3; planning: 3 + 0.5·(1 − 3) = 2.
  DynaQ agent(3, 2, {.alpha = 0.5, .gamma = 0.9, .planning_steps = 1, .initial_q = 5.0});
  Rng rng = make_rng(2);
  const Update real = agent.update({0, 0, 1.0, 2, true, false}, rng);
  EXPECT_EQ(real.kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(real.new_value, 3.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 2.0);
  EXPECT_EQ(agent.episodes_done(), 1);
}

TEST(DynaQ, PlanWithAnEmptyModelDoesNothing) {
  DynaQ agent(2, 2);
  Rng rng = make_rng(1);
  EXPECT_FALSE(agent.plan(rng).updated());
  EXPECT_EQ(agent.updates(), 0);
}

// Expected steps of the equiprobable random walk from every state to a terminal state, by
// Gauss–Seidel sweeps of h(s) = 1 + mean_a Σ p h(s′) (the maze's walls make it a small system).
std::vector<double> random_walk_hitting_times(const mdp::FiniteMdp& mdp) {
  std::vector<double> h(static_cast<std::size_t>(mdp.num_states()), 0.0);
  for (int sweep = 0; sweep < 100000; ++sweep) {
    double change = 0.0;
    for (State s = 0; s < mdp.num_states(); ++s) {
      if (mdp.is_terminal(s)) continue;
      double sum = 0.0;
      for (const Action a : mdp.legal_actions(s)) {
        for (const mdp::Outcome& o : mdp.outcomes(s, a)) {
          sum += o.prob * (o.terminal ? 0.0 : h[static_cast<std::size_t>(o.next)]);
        }
      }
      const double v = 1.0 + sum / static_cast<double>(mdp.legal_actions(s).size());
      change = std::max(change, std::abs(v - h[static_cast<std::size_t>(s)]));
      h[static_cast<std::size_t>(s)] = v;
    }
    if (change < 1e-9) break;
  }
  return h;
}

TEST(DynaQ, FirstEpisodeIsARandomWalkWhateverThePlanning) {
  // Until the goal is reached every reward is 0, so planning leaves Q = 0 and ε-greedy with
  // random ties is the equiprobable random walk: the mean length of episode 1 must be its exact
  // expected hitting time (≈ 869 steps from (2,0)). Tolerance: 4 standard errors of the mean,
  // estimated from the 300 sampled lengths themselves.
  const mdp::FiniteMdp maze = mdp::dyna_maze();
  const std::vector<double> h = random_walk_hitting_times(maze);
  State start = 0;
  while (maze.start_distribution()(start) == 0.0) ++start;
  ASSERT_EQ(maze.state_name(start), "(2,0)");
  EXPECT_NEAR(h[start], 868.7, 0.1);
  mdp::MdpEnvironment env(maze);
  const int runs = 300;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int r = 0; r < runs; ++r) {
    Rng rng = make_rng(11, static_cast<std::uint64_t>(r));
    DynaQ agent(env, {.planning_steps = 2});
    const double steps = run_episode(env, agent, rng).steps;
    sum += steps;
    sum_sq += steps * steps;
  }
  const double mean = sum / runs;
  const double sd = std::sqrt((sum_sq - runs * mean * mean) / (runs - 1));
  EXPECT_NEAR(mean, h[start], 4.0 * sd / std::sqrt(runs));
}

TEST(DynaQ, FiftyPlanningStepsShortenTheSecondEpisode) {
  // S&B Example 8.1 (Fig 8.2), α = 0.1, ε = 0.1, γ = 0.95. After episode 1 the non-planning
  // agent (n = 0) knows the value of one pair next to the goal, so episode 2 is again mostly a
  // random walk (hundreds of steps); with n = 50 the reward has spread back through the model
  // and episode 2 is close to the 14-step shortest path. Averages over 20 runs: in 50 sets of 20
  // runs with other seeds, n = 0 averaged at least 436 steps, n = 50 at most 45, and their
  // ratio was at most 0.099; the bounds below leave a wide margin on each.
  const mdp::FiniteMdp maze = mdp::dyna_maze();
  mdp::MdpEnvironment env(maze);
  const int runs = 20;
  double second[2] = {0.0, 0.0};
  const int planning[2] = {0, 50};
  for (int k = 0; k < 2; ++k) {
    for (int r = 0; r < runs; ++r) {
      Rng rng = make_rng(8, static_cast<std::uint64_t>(r));
      DynaQ agent(env,
                  {.alpha = 0.1, .gamma = 0.95, .epsilon = 0.1, .planning_steps = planning[k]});
      run_episode(env, agent, rng);
      second[k] += run_episode(env, agent, rng).steps;
    }
    second[k] /= runs;
  }
  EXPECT_GT(second[0], 250.0);
  EXPECT_LT(second[1], 80.0);
  EXPECT_LT(second[1], second[0] / 4.0);
}

TEST(DynaQ, SameSeedSameValues) {
  const mdp::FiniteMdp maze = mdp::dyna_maze();
  mdp::MdpEnvironment env(maze);
  ActionValues q[2];
  for (int k = 0; k < 2; ++k) {
    Rng rng = make_rng(5);
    DynaQ agent(env, {.planning_steps = 5});
    run_episodes(env, agent, rng, 3);
    q[k] = agent.q();
  }
  EXPECT_EQ(q[0], q[1]);
  EXPECT_GT(q[0].maxCoeff(), 0.0);
}

TEST(DynaQ, RejectsBadOptions) {
  auto message = [](const DynaQOptions& o) {
    try {
      DynaQ agent(2, 2, o);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message({.alpha = 0.0}).find("alpha"), std::string::npos);
  EXPECT_NE(message({.alpha = 1.5}).find("alpha"), std::string::npos);
  EXPECT_NE(message({.gamma = -0.1}).find("gamma"), std::string::npos);
  EXPECT_NE(message({.epsilon = 2.0}).find("epsilon"), std::string::npos);
  EXPECT_NE(message({.planning_steps = -1}).find("planning_steps"), std::string::npos);
  EXPECT_NE(message({.initial_q = std::nan("")}).find("initial_q"), std::string::npos);
  EXPECT_THROW(DeterministicModel(0, 2), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
