// What lesson-control computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "tabular/learner_registry.hpp"

namespace rl::lessons {

// A greedy episode: the states visited (the start first) and the actions taken.
struct GreedyPath {
  std::vector<State> states;
  std::vector<Action> actions;
  double total_reward = 0.0;
  bool reached_terminal = false;
};

// One run of one learner on cliff walking.
struct CliffRun {
  std::vector<double> rewards;  // sum of rewards of each episode
  GreedyPath greedy;            // the greedy path of the final Q
  mdp::ActionValues q;          // the final Q
};

// One learner's curve of S&B Figure 6.4.
struct CliffMethod {
  std::string name;                  // the learner's title ("Q-learning")
  std::vector<CliffRun> runs;        // in run order
  std::vector<double> mean_rewards;  // sum of rewards per episode, mean over runs
  int reached = 0;                   // runs whose final greedy path reaches G
  // The most common final greedy path among the runs that reach G (or run 1's when none does).
  GreedyPath common_path;
  bool has_common_path = false;
};

struct CliffSettings {
  std::vector<std::string> learners = {"sarsa", "q-learning", "expected-sarsa"};
  tabular::LearnerSettings learning = {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1};
  int runs = 100;
  int episodes = 500;
  std::uint64_t seed = 1;  // learner i's run r draws from derive_seed(derive_seed(seed', i), r)
  int threads = 2;         // the result does not depend on it
};

// S&B Example 6.6 / Figure 6.4: each learner on cliff walking, `runs` runs of `episodes`
// episodes. Throws InvalidOption for an unknown learner name.
std::vector<CliffMethod> cliff_figure(const CliffSettings& settings);

}  // namespace rl::lessons
