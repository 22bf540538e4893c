// The changing-world loop of S&B Examples 8.2 and 8.3: cumulative reward by hand on two small
// corridors, where the switch happens, the cut at the last step, and option checks.
#include "tabular/changing_environment.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "mdp/finite_mdp.hpp"
#include "mdp/mdp_environment.hpp"

namespace rl::tabular {
namespace {

// A corridor of `length` steps to a terminal goal with reward 1 (one action).
mdp::FiniteMdp corridor(int length) {
  mdp::MdpBuilder b(length + 1, 1);
  for (State s = 0; s < length; ++s)
    b.add_transition(s, 0, 1.0, s + 1, s + 1 == length ? 1.0 : 0.0);
  b.set_terminal(length).set_start(0);
  return b.build();
}

// Always action 0; remembers the transitions it was given.
struct Recorder {
  std::vector<Transition> seen;
  Action act(State, Rng&) const { return 0; }
  Update update(const Transition& t) {
    seen.push_back(t);
    return {};
  }
};

TEST(ChangingEnvironment, CumulativeRewardAndTheSwitchByHand) {
  // Before: the goal is 2 steps away; after: 1 step. switch_step = 3, total_steps = 7:
  //   episode 1 starts at t = 0 (before): steps 1, 2 → rewards 0, 1
  //   episode 2 starts at t = 2 < 3 (before): steps 3, 4 → rewards 0, 1
  //   episodes 3, 4, 5 start at t = 4, 5, 6 ≥ 3 (after): one step each, reward 1
  //   cumulative: 0 1 1 2 3 4 5
  const mdp::FiniteMdp long_way = corridor(2);
  const mdp::FiniteMdp short_way = corridor(1);
  mdp::MdpEnvironment before(long_way);
  mdp::MdpEnvironment after(short_way);
  Recorder learner;
  Rng rng = make_rng(1);
  const std::vector<double> c = cumulative_reward_with_change(before, after, learner, rng,
                                                              {.total_steps = 7, .switch_step = 3});
  EXPECT_EQ(c, (std::vector<double>{0, 1, 1, 2, 3, 4, 5}));
  ASSERT_EQ(learner.seen.size(), 7u);
  EXPECT_FALSE(learner.seen[2].terminated);  // step 3 is still in the long corridor
  EXPECT_TRUE(learner.seen[3].terminated);
  EXPECT_TRUE(learner.seen[6].terminated);
}

TEST(ChangingEnvironment, TheLastEpisodeIsCutAtTheTotal) {
  // A 3-step corridor and 4 steps in all: the second episode is cut after one step, marked
  // truncated (not terminal), and its reward is not counted.
  const mdp::FiniteMdp way = corridor(3);
  mdp::MdpEnvironment env(way);
  Recorder learner;
  Rng rng = make_rng(1);
  int observed = 0;
  const std::vector<double> c =
      cumulative_reward_with_change(env, env, learner, rng, {.total_steps = 4, .switch_step = 4},
                                    [&](const StepInfo&) { ++observed; });
  EXPECT_EQ(c, (std::vector<double>{0, 0, 1, 1}));
  EXPECT_EQ(observed, 4);
  ASSERT_EQ(learner.seen.size(), 4u);
  EXPECT_TRUE(learner.seen[3].truncated);
  EXPECT_FALSE(learner.seen[3].terminated);
}

TEST(ChangingEnvironment, RejectsBadOptions) {
  const mdp::FiniteMdp way = corridor(1);
  mdp::MdpEnvironment env(way);
  Recorder learner;
  Rng rng = make_rng(1);
  EXPECT_THROW(cumulative_reward_with_change(env, env, learner, rng, {.total_steps = 0}),
               InvalidOption);
  EXPECT_THROW(
      cumulative_reward_with_change(env, env, learner, rng, {.total_steps = 10, .switch_step = 11}),
      InvalidOption);
  EXPECT_THROW(
      cumulative_reward_with_change(env, env, learner, rng, {.total_steps = 10, .switch_step = -1}),
      InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
