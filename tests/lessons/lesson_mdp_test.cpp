// The reachable-state counts lesson-mdp prints beside each problem's state count, against counts
// made by hand; its transition tables against the book's examples; its trajectories' returns
// against eq. 3.9 worked backwards in the test.
#include "lessons/lesson_mdp.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/catalogue.hpp"
#include "mdp/finite_mdp.hpp"

namespace {

using rl::State;
using rl::lessons::count_reachable_states;
using rl::mdp::FiniteMdp;

TEST(ReachableStates, FollowsOnlyPositiveProbabilitiesFromTheStartSupport) {
  // 0 and 1 are the starts. 0 -> 2 (terminal). 1 stays, or goes to 3 with probability 0; 3 -> 4
  // (terminal); nothing leads to 5. Reachable: 0, 1, 2.
  rl::mdp::MdpBuilder b(6, 2);
  b.add_transition(0, 0, 1.0, 2, -1.0);
  b.add_transition(1, 0, 1.0, 1, -1.0);
  b.add_transition(1, 1, 1.0, 1, -1.0);
  b.add_transition(1, 1, 0.0, 3, -1.0);
  b.add_transition(3, 0, 1.0, 4, 0.0);
  b.add_transition(5, 0, 1.0, 0, 0.0);
  b.set_terminal(2).set_terminal(4).set_start_distribution({0.5, 0.5, 0, 0, 0, 0});
  const FiniteMdp mdp = b.build();
  const std::vector<bool> reached = rl::lessons::reachable_states(mdp);
  EXPECT_EQ(reached, (std::vector<bool>{true, true, true, false, false, false}));
  EXPECT_EQ(count_reachable_states(mdp), 3);
}

TEST(ReachableStates, CatalogueProblemsCountedByHand) {
  // Taxi-v3: 500 states, of which 300 are starts (passenger waiting at a depot other than the
  // destination), 100 have the passenger aboard (25 cells x 4 destinations) and 4 are the ends of
  // a successful drop-off (taxi and passenger at the destination): 404, as Gymnasium documents.
  const FiniteMdp taxi = rl::mdp::build_problem("taxi");
  EXPECT_EQ(taxi.num_states(), 500);
  EXPECT_EQ(count_reachable_states(taxi), 404);
  // Cliff walking: 4 x 12 = 48 states; the 10 cliff cells are never occupied (stepping in sends
  // the agent back to the start): 38.
  const FiniteMdp cliff = rl::mdp::build_problem("cliff");
  EXPECT_EQ(cliff.num_states(), 48);
  EXPECT_EQ(count_reachable_states(cliff), 38);
  // The 5 x 5 gridworld of Example 3.5: every cell can be walked to.
  EXPECT_EQ(count_reachable_states(rl::mdp::build_problem("gridworld-3.5")), 25);
}

TEST(ReachableStates, CatalogueRowsCarryTheCounts) {
  const std::vector<rl::lessons::CatalogueRow> rows = rl::lessons::catalogue_rows(false);
  ASSERT_EQ(rows.size(), rl::mdp::catalogue().size());
  bool saw_taxi = false;
  for (const rl::lessons::CatalogueRow& row : rows) {
    if (!row.built) continue;
    EXPECT_LE(row.reachable, row.states) << row.name;
    EXPECT_GE(row.reachable, 1) << row.name;
    if (row.name == "taxi") {
      saw_taxi = true;
      EXPECT_EQ(row.states, 500);
      EXPECT_EQ(row.reachable, 404);
    }
  }
  EXPECT_TRUE(saw_taxi);
}

State named(const FiniteMdp& mdp, const std::string& name) {
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.state_name(s) == name) return s;
  }
  ADD_FAILURE() << "no state " << name << " in " << mdp.name();
  return 0;
}

TEST(TransitionTable, EveryActionFromAJumpsToAPrimeWithTen) {
  // Example 3.5: "From state A, all four actions yield a reward of +10 and take the agent to A'."
  const FiniteMdp grid = rl::mdp::build_problem("gridworld-3.5");
  const rl::lessons::TransitionTable t = rl::lessons::transition_table(grid, named(grid, "(0,1)"));
  ASSERT_FALSE(t.terminal);
  ASSERT_EQ(t.rows.size(), 4U);
  for (const rl::lessons::TransitionRow& row : t.rows) {
    EXPECT_TRUE(row.first);
    EXPECT_DOUBLE_EQ(row.prob, 1.0);
    EXPECT_EQ(grid.state_name(row.next), "(4,1)");
    EXPECT_DOUBLE_EQ(row.reward, 10.0);
    EXPECT_DOUBLE_EQ(row.expected_reward, 10.0);
    EXPECT_FALSE(row.terminal);
  }
}

TEST(TransitionTable, TheCliffSendsBackToTheStartWithoutEnding) {
  // Example 6.6: "Stepping into this region incurs a reward of −100 and sends the agent instantly
  // back to the start." From (2,1), down is the cliff; the start is (3,0).
  const FiniteMdp cliff = rl::mdp::build_problem("cliff");
  const rl::lessons::TransitionTable t =
      rl::lessons::transition_table(cliff, named(cliff, "(2,1)"));
  int into_cliff = 0;
  for (const rl::lessons::TransitionRow& row : t.rows) {
    EXPECT_DOUBLE_EQ(row.prob, 1.0);  // deterministic
    EXPECT_FALSE(row.terminal);
    if (row.reward == -100.0) {
      ++into_cliff;
      EXPECT_EQ(cliff.state_name(row.next), "(3,0)");
      EXPECT_EQ(cliff.action_name(row.action), "down");
    } else {
      EXPECT_DOUBLE_EQ(row.reward, -1.0);
    }
  }
  EXPECT_EQ(into_cliff, 1);
}

TEST(TransitionTable, TheSlipperyLakeGoesThreeWays) {
  // Gymnasium's FrozenLake 4x4 (SFFF / FHFH / FFFH / HFFG), is_slippery: the intended direction
  // or either perpendicular one, 1/3 each. From (1,0): left, up and down reach (1,0) (the wall),
  // (0,0) and (2,0); right falls into the hole (1,1). Every action has three distinct outcomes,
  // and three of the 12 end in the hole (down, right and up can slip right): terminal, reward 0.
  const FiniteMdp lake = rl::mdp::build_problem("frozenlake-4x4");
  const rl::lessons::TransitionTable t = rl::lessons::transition_table(lake, named(lake, "(1,0)"));
  ASSERT_EQ(t.rows.size(), 12U);
  int holes = 0;
  std::vector<double> total(static_cast<std::size_t>(lake.num_actions()), 0.0);
  for (const rl::lessons::TransitionRow& row : t.rows) {
    EXPECT_NEAR(row.prob, 1.0 / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(row.reward, 0.0);
    EXPECT_DOUBLE_EQ(row.expected_reward, 0.0);  // only the goal pays
    total[static_cast<std::size_t>(row.action)] += row.prob;
    if (row.terminal) {
      ++holes;
      EXPECT_EQ(lake.state_name(row.next), "(1,1)");
    }
  }
  for (const double p : total) EXPECT_NEAR(p, 1.0, 1e-12);
  EXPECT_EQ(holes, 3);
}

TEST(TransitionTable, ATerminalStateHasNoRows) {
  const FiniteMdp grid = rl::mdp::build_problem("gridworld-4.1");
  const State corner = *grid.terminal_states().begin();
  const rl::lessons::TransitionTable t = rl::lessons::transition_table(grid, corner);
  EXPECT_TRUE(t.terminal);
  EXPECT_TRUE(t.rows.empty());
}

TEST(RandomTrajectories, ReturnsFollowEquation39AndTheRandomWalkEndsAtAnEdge) {
  const FiniteMdp walk = rl::mdp::build_problem("random-walk");
  const double gamma = 0.9;
  const std::vector<rl::lessons::Trajectory> all =
      rl::lessons::random_trajectories(walk, gamma, 20, 1000, 7);
  ASSERT_EQ(all.size(), 20U);
  for (const rl::lessons::Trajectory& t : all) {
    const rl::mdp::Episode& ep = t.episode;
    ASSERT_EQ(t.returns.size(), ep.rewards.size());
    ASSERT_TRUE(ep.terminated);  // 1000 steps: a walk over 5 states ends long before
    // Backwards from G_T = 0: G_t = R_{t+1} + γ G_{t+1}.
    double g = 0.0;
    for (std::size_t k = ep.rewards.size(); k-- > 0;) {
      g = ep.rewards[k] + gamma * g;
      EXPECT_NEAR(t.returns[k], g, 1e-12);
    }
    // Example 6.2: +1 only on the right end, so G_0 = γ^(T−1) there and 0 on the left.
    const double last = ep.rewards.back();
    EXPECT_NEAR(t.returns.front(), last == 1.0 ? std::pow(gamma, ep.length() - 1) : 0.0, 1e-12);
    // A first visit: no earlier step in the same state.
    for (std::size_t k = 0; k < ep.states.size(); ++k) {
      bool seen = false;
      for (std::size_t j = 0; j < k; ++j) seen = seen || ep.states[j] == ep.states[k];
      EXPECT_EQ(t.first_visit[k], !seen);
    }
  }
  // The same seed, the same episodes; a time limit of 2 truncates the ones that need more.
  EXPECT_EQ(rl::lessons::random_trajectories(walk, gamma, 20, 1000, 7)[3].episode.states,
            all[3].episode.states);
  for (const rl::lessons::Trajectory& t : rl::lessons::random_trajectories(walk, gamma, 20, 2, 7)) {
    EXPECT_LE(t.episode.length(), 2);
    EXPECT_EQ(t.episode.truncated, !t.episode.terminated);
  }
}

}  // namespace
