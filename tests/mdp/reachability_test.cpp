#include "mdp/reachability.hpp"

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"

namespace rl::mdp {
namespace {

TEST(StepsToTerminal, TheBooksShortestPaths) {
  // S&B Example 6.6: the optimal path along the cliff takes 13 steps from S = (3,0).
  const FiniteMdp cliff = cliff_walking();
  EXPECT_EQ(steps_to_terminal(cliff)[3 * 12 + 0], 13);
  // S&B Example 8.1 (Figure 8.2): the shortest path from S to G in the Dyna maze takes 14 steps.
  const FiniteMdp maze = dyna_maze();
  State start = 0;
  for (State s = 0; s < maze.num_states(); ++s) {
    if (maze.start_distribution()(s) > 0.0) start = s;
  }
  EXPECT_EQ(steps_to_terminal(maze)[static_cast<std::size_t>(start)], 14);
}

TEST(StepsToTerminal, ZeroAtTerminalsAndMinusOneWhereNoneIsReachable) {
  // 0 → 1 (terminal); 2 loops on itself and never ends.
  MdpBuilder b(3, 1);
  b.set_terminal(1).set_start(0);
  b.add_transition(0, 0, 1.0, 1, 0.0).add_transition(2, 0, 1.0, 2, 0.0);
  const std::vector<int> d = steps_to_terminal(std::move(b).build());
  EXPECT_EQ(d, (std::vector<int>{1, 0, -1}));
}

TEST(StepsToTerminal, OutcomesOfProbabilityZeroAreNoPath) {
  MdpBuilder b(2, 1);
  b.set_terminal(1).set_start(0);
  b.add_transition(0, 0, 1.0, 0, 0.0).add_transition(0, 0, 0.0, 1, 0.0);
  EXPECT_EQ(steps_to_terminal(std::move(b).build()), (std::vector<int>{-1, 0}));
}

}  // namespace
}  // namespace rl::mdp
