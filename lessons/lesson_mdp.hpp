// What lesson-mdp computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdp/finite_mdp.hpp"
#include "mdp/trajectory.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

// The states reachable from the start distribution: breadth first from every state with start
// probability > 0, over every legal action's outcomes with probability > 0. Terminal states are
// reached but not left. reachable[s] is true for each.
std::vector<bool> reachable_states(const rl::mdp::FiniteMdp& mdp);
int count_reachable_states(const rl::mdp::FiniteMdp& mdp);

// One line of the catalogue table.
struct CatalogueRow {
  std::string name;
  std::string description;
  bool built = false;  // false: a large model skipped with --quick
  int states = 0;
  int reachable = 0;
  int actions = 0;
  int pairs = 0;
  int outcomes = 0;
  double gamma = 0.0;
};

// Every catalogue problem; large ones are built only when `build_large`.
std::vector<CatalogueRow> catalogue_rows(bool build_large);

// p(s′, r | s, a) of one state as the model stores it: one row per outcome of each legal action.
struct TransitionRow {
  Action action = 0;
  bool first = false;  // the action's first outcome (where the table names the action)
  double prob = 0.0;
  State next = 0;
  double reward = 0.0;
  bool terminal = false;         // the outcome ends the episode
  double expected_reward = 0.0;  // r(s, a) = Σ p r over the action's outcomes (eq. 3.5)
};
struct TransitionTable {
  State state = 0;
  bool terminal = false;  // a terminal state has no actions
  std::vector<TransitionRow> rows;
};
TransitionTable transition_table(const mdp::FiniteMdp& mdp, State s);

// Episodes of the equiprobable random policy, episode e from make_rng(seed, e), with their
// returns G_t = R_{t+1} + γ G_{t+1} (eq. 3.9) and which steps first visit their state.
struct Trajectory {
  mdp::Episode episode;
  std::vector<double> returns;
  std::vector<bool> first_visit;
};
std::vector<Trajectory> random_trajectories(const mdp::FiniteMdp& mdp, double gamma, int episodes,
                                            int max_steps, std::uint64_t seed);

// What lesson-mdp prints of one problem: the layouts of grid MDPs side by side (labels, walls,
// terminals, no values; under the heading "Grid problems"), and the transition table
// p(s', r | s, a) of state s.
void print_layouts(cli::Output& out, const std::vector<const mdp::FiniteMdp*>& mdps);
void print_transitions(cli::Output& out, const mdp::FiniteMdp& mdp, State s);

}  // namespace rl::lessons
