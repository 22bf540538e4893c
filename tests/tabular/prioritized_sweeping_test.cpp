// Prioritized sweeping (S&B §8.4): the pair queue, a hand-computed sweep back along a chain, the
// predecessor lists when the world changes, and Example 8.4: the optimal path of the Dyna maze
// (checked by breadth-first search) with fewer updates than Dyna-Q.
#include "tabular/prioritized_sweeping.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/dyna_q.hpp"
#include "tabular/episode_loop.hpp"

namespace rl::tabular {
namespace {

static_assert(Learner<PrioritizedSweeping> && PlainLearner<PrioritizedSweeping>);

TEST(PairQueue, PopsTheHighestPriorityFirstAndKeepsEachPairOnce) {
  PairQueue queue(10);
  queue.push(3, 0.5);
  queue.push(7, 2.0);
  queue.push(1, 0.5);
  queue.push(3, 0.2);  // lower than its queued 0.5: ignored
  queue.push(4, 1.0);
  queue.push(4, 3.0);  // higher: raised
  EXPECT_EQ(queue.size(), 4);
  EXPECT_TRUE(queue.contains(3));
  EXPECT_DOUBLE_EQ(queue.priority(3), 0.5);
  EXPECT_DOUBLE_EQ(queue.top_priority(), 3.0);
  std::vector<int> order;
  while (!queue.empty()) order.push_back(queue.pop());
  EXPECT_EQ(order, (std::vector<int>{4, 7, 1, 3}));  // 3, 2, then the 0.5 tie: lower index first
  EXPECT_FALSE(queue.contains(3));
  queue.push(2, 1.0);
  queue.clear();
  EXPECT_TRUE(queue.empty());
  EXPECT_FALSE(queue.contains(2));
  EXPECT_THROW(queue.push(10, 1.0), InvalidOption);
}

TEST(PairQueue, AgreesWithSortingOnManyPushes) {
  // 2000 random pushes of 50 pairs: the pops must come out as the per-pair maxima, sorted.
  PairQueue queue(50);
  std::vector<double> best(50, -1.0);
  Rng rng = make_rng(9);
  for (int i = 0; i < 2000; ++i) {
    const int pair = uniform_int(rng, 50);
    const double p = uniform01(rng);
    queue.push(pair, p);
    best[static_cast<std::size_t>(pair)] = std::max(best[static_cast<std::size_t>(pair)], p);
  }
  double previous = 2.0;
  int popped = 0;
  while (!queue.empty()) {
    const double p = queue.top_priority();
    const int pair = queue.pop();
    EXPECT_DOUBLE_EQ(p, best[static_cast<std::size_t>(pair)]);
    EXPECT_LE(p, previous);
    previous = p;
    ++popped;
  }
  EXPECT_EQ(popped, 50);
}

TEST(PrioritizedSweeping, SweepsBackAlongAChainByHand) {
  // A chain 0 → 1 → 2 → 3 (terminal), one action, reward 1 on the last step; α = 0.5, γ = 0.9,
  // θ = 0.01. The first two real steps predict nothing new (P = |0 + 0.9·0 − 0| = 0 ≤ θ). The
  // third has P = |1 − 0| = 1, so (2,0) is queued and the sweep goes back:
  //   Q(2,0) = 0 + 0.5·(1 − 0) = 0.5;        predecessor (1,0): P = |0.9·0.5 − 0| = 0.45
  //   Q(1,0) = 0 + 0.5·0.45 = 0.225;         predecessor (0,0): P = |0.9·0.225| = 0.2025
  //   Q(0,0) = 0 + 0.5·0.2025 = 0.10125;     state 0 has no predecessor: the queue is empty.
  PrioritizedSweeping agent(4, 1, {.alpha = 0.5, .gamma = 0.9, .planning_steps = 5, .theta = 0.01});
  std::vector<Update> planned;
  agent.set_planning_observer([&](const Update& u) { planned.push_back(u); });
  const Update first = agent.update({0, 0, 0.0, 1, false, false});
  EXPECT_FALSE(first.updated());
  EXPECT_EQ(first.kind, Target::Max);
  EXPECT_DOUBLE_EQ(first.td_error, 0.0);
  agent.update({1, 0, 0.0, 2, false, false});
  EXPECT_TRUE(planned.empty());
  const Update last = agent.update({2, 0, 1.0, 3, true, false});
  EXPECT_FALSE(last.updated());  // Q changes only in planning
  EXPECT_EQ(last.kind, Target::Terminal);
  EXPECT_DOUBLE_EQ(last.td_error, 1.0);
  EXPECT_DOUBLE_EQ(last.new_value, 0.0);
  ASSERT_EQ(planned.size(), 3u);
  EXPECT_EQ(planned[0].state, 2);
  EXPECT_DOUBLE_EQ(planned[0].new_value, 0.5);
  EXPECT_EQ(planned[1].state, 1);
  EXPECT_DOUBLE_EQ(planned[1].target, 0.45);
  EXPECT_DOUBLE_EQ(planned[1].new_value, 0.225);
  EXPECT_EQ(planned[2].state, 0);
  EXPECT_DOUBLE_EQ(planned[2].new_value, 0.10125);
  EXPECT_TRUE(agent.queue().empty());
  EXPECT_EQ(agent.updates(), 3);
  EXPECT_EQ(agent.episodes_done(), 1);
}

TEST(PrioritizedSweeping, AtMostNUpdatesPerStepTheRestWaitsInTheQueue) {
  // The same chain with n = 2: (2,0) and (1,0) are backed up, (0,0) waits with P = 0.2025, and
  // the next real step (which adds nothing above θ) backs it up first.
  PrioritizedSweeping agent(5, 1, {.alpha = 0.5, .gamma = 0.9, .planning_steps = 2, .theta = 0.01});
  agent.update({0, 0, 0.0, 1, false, false});
  agent.update({1, 0, 0.0, 2, false, false});
  agent.update({2, 0, 1.0, 3, true, false});
  EXPECT_EQ(agent.updates(), 2);
  ASSERT_EQ(agent.queue().size(), 1);
  EXPECT_EQ(agent.queue().top(), 0);  // the pair (0,0)
  EXPECT_DOUBLE_EQ(agent.queue().top_priority(), 0.2025);
  agent.update({4, 0, 0.0, 4, false, false});
  EXPECT_EQ(agent.updates(), 3);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 0.10125);
}

TEST(PrioritizedSweeping, PredecessorsFollowTheModelWhenTheWorldChanges) {
  PrioritizedSweeping agent(3, 2);
  auto predecessors = [&](State s) {
    std::vector<std::pair<State, Action>> found;
    agent.for_each_predecessor(s, [&](State p, Action a) { found.emplace_back(p, a); });
    return found;
  };
  agent.update({0, 0, 0.0, 1, false, false});
  agent.update({0, 1, 0.0, 1, false, false});
  agent.update({2, 0, 0.0, 1, false, false});
  EXPECT_EQ(predecessors(1).size(), 3u);
  // (0,1) now leads to 2: it leaves the list of 1 and joins that of 2.
  agent.update({0, 1, 0.0, 2, false, false});
  using Pairs = std::vector<std::pair<State, Action>>;
  EXPECT_EQ(predecessors(2), (Pairs{{0, 1}}));
  const Pairs of1 = predecessors(1);
  EXPECT_EQ(of1.size(), 2u);
  for (const auto& [s, a] : of1) EXPECT_FALSE(s == 0 && a == 1);
  EXPECT_TRUE(predecessors(0).empty());
}

// Length of the shortest path from the start to a terminal state (breadth-first search).
int shortest_path(const mdp::FiniteMdp& mdp, State start) {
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

// Steps of the greedy path from `start` (first maximum on ties) to a terminal; −1 if it loops.
int greedy_path_length(const mdp::FiniteMdp& mdp, const ActionValues& q, State start) {
  State s = start;
  for (int t = 0; t <= mdp.num_states(); ++t) {
    if (mdp.is_terminal(s)) return t;
    Action best = mdp.legal_actions(s).front();
    for (const Action a : mdp.legal_actions(s)) {
      if (q(s, a) > q(s, best)) best = a;
    }
    s = mdp.outcomes(s, best).front().next;  // the maze is deterministic
  }
  return -1;
}

// Runs episodes until the greedy path is `optimal` steps long; returns the learner's updates.
template <class Learner>
long long updates_until_optimal(const mdp::FiniteMdp& maze, Learner& agent, Rng& rng, State start,
                                int optimal) {
  mdp::MdpEnvironment env(maze);
  for (int episode = 0; episode < 200000; ++episode) {
    if (greedy_path_length(maze, agent.q(), start) == optimal) return agent.updates();
    run_episode(env, agent, rng);
  }
  return -1;
}

TEST(PrioritizedSweeping, FindsTheOptimalPathWithFewerUpdatesThanDynaQ) {
  // S&B Example 8.4 on the Dyna maze: both agents make at most n = 5 updates per step, α = 1
  // (the maze is deterministic, so a full backup is exact), ε = 0.1, γ = 0.95, θ = 1e-4; count
  // the Q backups until the greedy path from the start is as short as breadth-first search says
  // (14 steps). Over 30 other seeds prioritized sweeping needed 110–399 backups and Dyna-Q
  // 2,082–133,452, so a factor of 5 between the means leaves a wide margin.
  const mdp::FiniteMdp maze = mdp::dyna_maze();
  State start = 0;
  while (maze.start_distribution()(start) == 0.0) ++start;
  const int optimal = shortest_path(maze, start);
  ASSERT_EQ(optimal, 14);
  const int runs = 5;
  double sweeping = 0.0;
  double dyna = 0.0;
  for (int r = 0; r < runs; ++r) {
    Rng rng = make_rng(31, static_cast<std::uint64_t>(r));
    mdp::MdpEnvironment env(maze);
    PrioritizedSweeping ps(
        env, {.alpha = 1.0, .gamma = 0.95, .epsilon = 0.1, .planning_steps = 5, .theta = 1e-4});
    const long long ps_updates = updates_until_optimal(maze, ps, rng, start, optimal);
    ASSERT_GT(ps_updates, 0) << "run " << r;
    sweeping += static_cast<double>(ps_updates) / runs;
    DynaQ dq(env, {.alpha = 1.0, .gamma = 0.95, .epsilon = 0.1, .planning_steps = 5});
    const long long dq_updates = updates_until_optimal(maze, dq, rng, start, optimal);
    ASSERT_GT(dq_updates, 0) << "run " << r;
    dyna += static_cast<double>(dq_updates) / runs;
  }
  EXPECT_LT(5.0 * sweeping, dyna);
}

TEST(PrioritizedSweeping, RejectsBadOptions) {
  try {
    PrioritizedSweeping agent(2, 2, {.planning_steps = 0});
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("planning_steps"), std::string::npos);
  }
  EXPECT_THROW(PrioritizedSweeping(2, 2, {.theta = -1.0}), InvalidOption);
  EXPECT_THROW(PrioritizedSweeping(2, 2, {.gamma = 2.0}), InvalidOption);
  EXPECT_THROW(PairQueue(0), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
