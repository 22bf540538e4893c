// The --trace line of an Update: the example of DESIGN.md, in Unicode and in ASCII.
#include "tabular/update_trace.hpp"

#include <gtest/gtest.h>

#include "tabular/q_learning.hpp"
#include "tabular/sarsa.hpp"

namespace rl::tabular {
namespace {

std::string arrow(Action a) {
  static const char* const arrows[] = {"\u2191", "\u2193", "\u2190", "\u2192"};
  return arrows[a];
}

TEST(UpdateTrace, QLearningLineAsInTheDesign) {
  // Q(36,→) = −1, max Q(37,·) = −1, r = −1, α = 0.5, γ = 1: target −2, new value −1.5.
  QLearning agent(48, 4, {.alpha = 0.5, .gamma = 1.0});
  agent.set_q(36, 3, -1.0);
  for (Action a = 0; a < 4; ++a) agent.set_q(37, a, -1.0);
  const Update u = agent.update({36, 3, -1.0, 37, false, false});
  EXPECT_EQ(format_update(u, {.action = arrow}),
            "Q(s=36,\u2192) \u22121.00 \u2192 \u22121.50  target = \u22121 + 1.0\u00b7max "
            "Q(s\u2032=37,\u00b7) = \u22122.00");
  EXPECT_EQ(format_update(u, {.action = [](Action) { return std::string(">"); }, .unicode = false}),
            "Q(s=36,>) -1.00 -> -1.50  target = -1 + 1.0*max Q(s'=37,.) = -2.00");
}

TEST(UpdateTrace, SarsaAndTerminalLines) {
  Sarsa agent(3, 2, {.alpha = 0.5, .gamma = 0.9});
  agent.set_q(1, 0, 2.0);
  const TraceLabels ascii{.state = {}, .action = {}, .unicode = false, .precision = 2};
  EXPECT_EQ(format_update(agent.update({0, 1, 1.0, 1, false, false}, 0), ascii),
            "Q(s=0,a1) 0.00 -> 1.40  target = 1 + 0.9*Q(s'=1,a0) = 2.80");
  EXPECT_EQ(format_update(agent.update({1, 0, -1.0, 2, true, false}, kNoAction), ascii),
            "Q(s=1,a0) 2.00 -> 0.50  target = -1 (terminal) = -1.00");
  EXPECT_EQ(format_update(Update{}, ascii), "(no update yet)");
}

}  // namespace
}  // namespace rl::tabular
