// Dyna-Q+ (S&B §8.3): τ and the bonus κ√τ, hand-computed planning updates for a tried and an
// untried action (the footnote's model), and the shortcut maze of Example 8.3 (Fig 8.5).
#include "tabular/dyna_q_plus.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/changing_environment.hpp"
#include "tabular/dyna_q.hpp"

namespace rl::tabular {
namespace {

static_assert(Learner<DynaQPlus> && RandomizedLearner<DynaQPlus>);

TEST(DynaQPlus, TauCountsRealStepsSinceTheLastTry) {
  DynaQPlus agent(2, 2, {.planning_steps = 0, .kappa = 0.5});
  Rng rng = make_rng(1);
  agent.update({0, 0, 0.0, 1, false, false}, rng);  // step 1
  agent.update({1, 0, 0.0, 0, false, false}, rng);  // step 2
  agent.update({0, 0, 0.0, 1, false, false}, rng);  // step 3
  EXPECT_EQ(agent.tau(0, 0), 0);
  EXPECT_EQ(agent.tau(1, 0), 1);
  EXPECT_EQ(agent.tau(0, 1), 3);  // never tried: every step so far
  EXPECT_DOUBLE_EQ(agent.bonus(0, 1), 0.5 * std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(agent.bonus(0, 0), 0.0);
}

TEST(DynaQPlus, PlanningUpdatesByHand) {
  // α = 0.5, γ = 0.9, κ = 0.1, Q(1,·) = (2, 0). Real steps: (s=2, a=0, r=0, s′=2) at step 1,
  // then (s=0, a=0, r=1, s′=1) at step 2: Q(0,0) = 0.5·(1 + 0.9·2) = 1.4 (no bonus in (d)).
  // Then, with the model {(2,0), (0,0)} and both actions legal everywhere, a planning update is
  //   (0,0): tried at step 2, τ = 0:  target = 1 + 0 + 0.9·max Q(1,·) = 2.8
  //   (0,1): never tried, τ = 2: the footnote's model, back to 0 with reward 0:
  //          target = 0 + 0.1·√2 + 0.9·max Q(0,·)
  //   (2,0): tried at step 1, τ = 1:  target = 0 + 0.1·1 + 0.9·max Q(2,·)
  //   (2,1): never tried, τ = 2:  target = 0.1·√2 + 0.9·max Q(2,·)
  // State 1 was never a real S, so it is never planned from. Each case is checked with the Q of
  // the moment until every case has come up.
  DynaQPlus agent(3, 2, {.alpha = 0.5, .gamma = 0.9, .planning_steps = 0, .kappa = 0.1});
  agent.set_q(1, 0, 2.0);
  Rng rng = make_rng(4);
  agent.update({2, 0, 0.0, 2, false, false}, rng);
  const Update real = agent.update({0, 0, 1.0, 1, false, false}, rng);
  EXPECT_DOUBLE_EQ(real.target, 2.8);
  EXPECT_DOUBLE_EQ(real.new_value, 1.4);
  bool seen[3][2] = {};
  for (int i = 0; i < 200; ++i) {
    const double q00 = agent.q()(0, 0), q01 = agent.q()(0, 1);
    const double max0 = std::max(q00, q01);
    const double q20 = agent.q()(2, 0), q21 = agent.q()(2, 1);
    const double max2 = std::max(q20, q21);
    const Update u = agent.plan(rng);
    ASSERT_NE(u.state, 1);
    double expected_target = 0.0;
    if (u.state == 0 && u.action == 0) {
      expected_target = 1.0 + 0.9 * 2.0;
      EXPECT_EQ(u.next, 1);
    } else if (u.state == 0) {
      expected_target = 0.1 * std::sqrt(2.0) + 0.9 * max0;
      EXPECT_EQ(u.next, 0);
    } else if (u.action == 0) {
      expected_target = 0.1 + 0.9 * max2;
    } else {
      expected_target = 0.1 * std::sqrt(2.0) + 0.9 * max2;
      EXPECT_EQ(u.next, 2);
    }
    const double old = u.state == 0 ? (u.action == 0 ? q00 : q01) : (u.action == 0 ? q20 : q21);
    EXPECT_DOUBLE_EQ(u.old_value, old);
    EXPECT_NEAR(u.target, expected_target, 1e-12);
    EXPECT_NEAR(u.new_value, old + 0.5 * (expected_target - old), 1e-12);
    seen[u.state][u.action] = true;
  }
  EXPECT_TRUE(seen[0][0] && seen[0][1] && seen[2][0] && seen[2][1]);
}

// Length of the shortest path from the start to a terminal state (breadth-first search).
int shortest_path(const mdp::FiniteMdp& mdp) {
  State start = 0;
  while (mdp.start_distribution()(start) == 0.0) ++start;
  std::vector<int> dist(static_cast<std::size_t>(mdp.num_states()), -1);
  std::deque<State> frontier = {start};
  dist[static_cast<std::size_t>(start)] = 0;
  while (!frontier.empty()) {
    const State s = frontier.front();
    frontier.pop_front();
    if (mdp.is_terminal(s)) return dist[static_cast<std::size_t>(s)];
    for (const Action a : mdp.legal_actions(s)) {
      for (const mdp::Outcome& o : mdp.outcomes(s, a)) {
        if (dist[static_cast<std::size_t>(o.next)] >= 0) continue;
        dist[static_cast<std::size_t>(o.next)] = dist[static_cast<std::size_t>(s)] + 1;
        frontier.push_back(o.next);
      }
    }
  }
  return -1;
}

TEST(DynaQPlus, FindsTheShortcutThatDynaQMisses) {
  // S&B Example 8.3 (Fig 8.5): 6000 steps, the shortcut opens at step 3000. n = 10, α = 1 (the
  // maze is deterministic), ε = 0.1, γ = 0.95, κ = 1e-3, 10 runs each. By breadth-first search
  // the way round is 16 steps and the shortcut 10, so in any 1000 steps an agent that never
  // takes the shortcut reaches the goal at most 1000/16 + 1 = 63.5 times.
  const mdp::FiniteMdp before = mdp::dyna_maze(mdp::DynaMazeVariant::shortcut_before);
  const mdp::FiniteMdp after = mdp::dyna_maze(mdp::DynaMazeVariant::shortcut_after);
  const int long_way = shortest_path(before);
  ASSERT_EQ(long_way, 16);
  ASSERT_EQ(shortest_path(after), 10);
  const double no_shortcut_bound = 1000.0 / long_way + 1.0;
  mdp::MdpEnvironment env_before(before);
  mdp::MdpEnvironment env_after(after);
  const int runs = 10;
  const ChangingEnvironmentOptions change{.total_steps = 6000, .switch_step = 3000};
  double total[2] = {0.0, 0.0};  // Dyna-Q, Dyna-Q+: cumulative reward at step 6000
  double last[2] = {0.0, 0.0};   // reward in the last 1000 steps
  for (int r = 0; r < runs; ++r) {
    // Every action is legal in every state for the learners: a wall of one maze is a cell of
    // the other (the mazes share state numbers), and the learners keep their tables across.
    Rng rng = make_rng(21, static_cast<std::uint64_t>(r));
    DynaQ dyna(before.num_states(), before.num_actions(),
               {.alpha = 1.0, .gamma = 0.95, .epsilon = 0.1, .planning_steps = 10});
    const std::vector<double> q =
        cumulative_reward_with_change(env_before, env_after, dyna, rng, change);
    Rng rng_plus = make_rng(22, static_cast<std::uint64_t>(r));
    DynaQPlus plus(
        before.num_states(), before.num_actions(),
        {.alpha = 1.0, .gamma = 0.95, .epsilon = 0.1, .planning_steps = 10, .kappa = 1e-3});
    const std::vector<double> p =
        cumulative_reward_with_change(env_before, env_after, plus, rng_plus, change);
    total[0] += q.back() / runs;
    total[1] += p.back() / runs;
    last[0] += (q.back() - q[4999]) / runs;
    last[1] += (p.back() - p[4999]) / runs;
  }
  // In 30 sets of 10 runs with other seeds: Dyna-Q+ led by at least 39 in total; in the last 1000
  // steps Dyna-Q+ averaged at least 78.3 (so it takes the shortcut) and Dyna-Q at most 58.8.
  EXPECT_GT(total[1], total[0] + 20.0);
  EXPECT_GT(last[1], no_shortcut_bound + 5.0);
  EXPECT_LT(last[0], no_shortcut_bound);
}

TEST(DynaQPlus, RejectsBadOptions) {
  EXPECT_THROW(DynaQPlus(2, 2, {.kappa = -1.0}), InvalidOption);
  EXPECT_THROW(DynaQPlus(2, 2, {.planning_steps = -3}), InvalidOption);
  EXPECT_THROW(DynaQPlus(2, 2, {.alpha = 0.0}), InvalidOption);
  try {
    DynaQPlus agent(2, 2, {.kappa = std::nan("")});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("kappa"), std::string::npos);
  }
}

}  // namespace
}  // namespace rl::tabular
