// MCTS over an mdp Environment: deterministic and stochastic problems with known values.
#include "planning/environment_mcts.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/road_map.hpp"
#include "planning/mdp_simulator.hpp"

namespace rl::planning {
namespace {

using mdp::MdpEnvironment;

TEST(EnvironmentMcts, RoadMapMatchesBackwardInduction) {
  // The lecture's road map: Q(L, east) = −3 + V(M) = −9 and Q(L, south) = −13 (backward
  // induction); deterministic, so every return sampled is exactly one of these.
  const mdp::FiniteMdp model = mdp::road_map_problem();
  MdpEnvironment env(model);
  Rng rng(1);
  const State s = env.reset(rng);
  ASSERT_EQ(s, mdp::road_map::kL);
  EnvironmentMcts<MdpEnvironment> mcts({.uct_c = 10.0, .iterations = 200});
  const EnvironmentMctsResult r = mcts.search(env, s, rng);
  EXPECT_EQ(r.best_action, mdp::road_map::kEast);
  ASSERT_EQ(r.actions.size(), 2u);
  for (const EnvironmentMctsAction& a : r.actions) {
    EXPECT_DOUBLE_EQ(a.q, a.action == mdp::road_map::kEast ? -9.0 : -13.0);
  }
  EXPECT_EQ(r.iterations, 200);
  EXPECT_EQ(env.state(), s);  // the environment itself was not stepped
}

// One state, two actions into a terminal state: "gamble" pays 1 or 0 with probability 1/2 each,
// "safe" pays 0.6.
mdp::FiniteMdp gamble_or_safe() {
  mdp::MdpBuilder b(3, 2);
  b.set_action_name(0, "gamble").set_action_name(1, "safe");
  b.add_transition(0, 0, 0.5, 1, 1.0).add_transition(0, 0, 0.5, 2, 0.0);
  b.add_transition(0, 1, 1.0, 1, 0.6);
  b.set_terminal(1).set_terminal(2).set_start(0);
  return b.build();
}

TEST(EnvironmentMcts, StochasticOutcomesAverageToTheExpectedReturn) {
  const mdp::FiniteMdp model = gamble_or_safe();
  MdpEnvironment env(model);
  Rng rng(2);
  const State s = env.reset(rng);
  EnvironmentMcts<MdpEnvironment> mcts({.uct_c = 1.0, .iterations = 4000});
  const EnvironmentMctsResult r = mcts.search(env, s, rng);
  EXPECT_EQ(r.best_action, 1);
  for (const EnvironmentMctsAction& a : r.actions) {
    if (a.action == 1) {
      EXPECT_NEAR(a.q, 0.6, 1e-9);  // a sum of thousands of 0.6s, divided
    } else {
      // A mean of n Bernoulli(1/2) rewards: standard error 0.5/sqrt(n); allow 4 of them.
      ASSERT_GE(a.visits, 100);
      EXPECT_NEAR(a.q, 0.5, 4 * 0.5 / std::sqrt(a.visits));
    }
  }
}

// A corridor 0 … 5: left / right, reward +1 on reaching 5 (terminal), γ = 0.9; left from 0
// falls into a pit (state 6, terminal, reward 0).
mdp::FiniteMdp corridor() {
  mdp::MdpBuilder b(7, 2);
  for (State s = 0; s < 5; ++s) {
    b.add_transition(s, 0, 1.0, s > 0 ? s - 1 : 6, 0.0);
    b.add_transition(s, 1, 1.0, s + 1, s + 1 == 5 ? 1.0 : 0.0);
  }
  b.set_terminal(5).set_terminal(6).set_start(0);
  return b.build();
}

TEST(EnvironmentMcts, PlansTowardsTheGoalWithDiscounting) {
  const mdp::FiniteMdp model = corridor();
  for (State start = 0; start < 5; ++start) {
    Rng rng(static_cast<std::uint64_t>(start) + 10);
    MdpEnvironment env(model);
    State s = env.reset(rng);
    while (s != start) s = env.step(1, rng).next;
    EnvironmentMcts<MdpEnvironment> mcts(
        {.gamma = 0.9, .uct_c = 0.5, .iterations = 3000, .max_depth = 30});
    const EnvironmentMctsResult r = mcts.search(env, s, rng);
    EXPECT_EQ(r.best_action, 1) << "from " << start;
    // Q(s, right) can be at most the optimal γ^(4 − s), reached when the tree plays optimally.
    for (const EnvironmentMctsAction& a : r.actions) {
      if (a.action == 1) {
        EXPECT_LE(a.q, std::pow(0.9, 4 - start) + 1e-12);
        EXPECT_GT(a.q, 0.5 * std::pow(0.9, 4 - start));
      }
    }
  }
}

TEST(EnvironmentMcts, SameSeedSameResultAndBadOptions) {
  const mdp::FiniteMdp model = gamble_or_safe();
  MdpEnvironment env(model);
  Rng reset_rng(0);
  const State s = env.reset(reset_rng);
  auto run = [&](std::uint64_t seed) {
    Rng rng(seed);
    EnvironmentMcts<MdpEnvironment> mcts({.iterations = 300});
    return mcts.search(env, s, rng);
  };
  const auto a = run(5);
  const auto b = run(5);
  ASSERT_EQ(a.actions.size(), b.actions.size());
  for (std::size_t k = 0; k < a.actions.size(); ++k) {
    EXPECT_EQ(a.actions[k].visits, b.actions[k].visits);
    EXPECT_EQ(a.actions[k].q, b.actions[k].q);
  }
  EXPECT_THROW(EnvironmentMcts<MdpEnvironment>({.gamma = 1.5}), InvalidOption);
  EXPECT_THROW(EnvironmentMcts<MdpEnvironment>({.iterations = 0}), InvalidOption);
  EXPECT_THROW(EnvironmentMcts<MdpEnvironment>({.max_depth = 0}), InvalidOption);
}

}  // namespace
}  // namespace rl::planning

namespace rl::planning {
namespace {

TEST(FiniteMdpSimulator, SamplesTheModelFromAnyState) {
  const mdp::FiniteMdp model = gamble_or_safe();
  Rng rng(4);
  int wins = 0;
  for (int i = 0; i < 4000; ++i) {
    FiniteMdpSimulator sim(model, 0);
    const mdp::StepResult r = sim.step(0, rng);
    EXPECT_TRUE(r.terminated);
    wins += r.reward > 0.5 ? 1 : 0;
    EXPECT_EQ(sim.state(), r.next);
  }
  // Bernoulli(1/2) over 4000 draws: standard deviation 31.6; allow 4 of them.
  EXPECT_NEAR(wins, 2000, 127);
  EXPECT_THROW(FiniteMdpSimulator(model, 3), InvalidModel);
  FiniteMdpSimulator terminal(model, 1);
  EXPECT_THROW(terminal.step(0, rng), InvalidModel);  // no actions in a terminal state
}

TEST(EnvironmentMcts, PlansFromAnyStateOfTheCorridorWithTheSimulator) {
  const mdp::FiniteMdp model = corridor();
  Rng rng(21);
  EnvironmentMcts<FiniteMdpSimulator> mcts(
      {.gamma = 0.9, .uct_c = 0.5, .iterations = 3000, .max_depth = 30});
  for (State s = 0; s < 5; ++s) {
    EXPECT_EQ(mcts.search(FiniteMdpSimulator(model, s), s, rng).best_action, 1) << "from " << s;
  }
}

}  // namespace
}  // namespace rl::planning
