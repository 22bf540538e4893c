// The reachable-state counts lesson-mdp prints beside each problem's state count, against counts
// made by hand.
#include "lessons/lesson_mdp.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/catalogue.hpp"
#include "mdp/finite_mdp.hpp"

namespace {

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

}  // namespace
