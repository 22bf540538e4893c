// The setting of inverse reinforcement learning and imitation: an MDP without its reward, state
// features φ(s), a linear reward r(s) = θᵀφ(s), and an expert's demonstrations.
//
//   FeatureGridworld world = feature_gridworld();           // 10×10, features "step" and "mud"
//   FiniteMdp expert_mdp = state_reward_mdp(world.mdp, world.features * world.true_theta);
//   TabularPolicy expert = value_iteration(expert_mdp).policy;          // optimal, ties uniform
//   std::vector<Demonstration> demos =
//       sample_demonstrations(world.mdp, expert, world.demo_starts, 50, 30, rng);
//
// Used by tabular/maxent_irl.hpp, tabular/apprenticeship.hpp and tabular/behaviour_cloning.hpp.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::tabular {

// One demonstration: the states s_0, ..., s_{L−1} it visits and the actions a_0, ..., a_{L−2}
// taken between them (states.size() == actions.size() + 1). It ends in a terminal state or where
// the demonstrator stopped.
struct Demonstration {
  std::vector<State> states;
  std::vector<Action> actions;

  int length() const { return static_cast<int>(states.size()); }  // L, the states visited
};

// Throws InvalidModel unless `features` has one row per state of `mdp`, at least one column, and
// only finite entries. `where` starts the message ("maxent_irl: features ...").
void validate_features(const mdp::FiniteMdp& mdp, const Eigen::MatrixXd& features,
                       std::string_view where);

// Throws InvalidOption when `demos` is empty, and InvalidModel (naming the demonstration and the
// step) unless each demonstration has 1 to max_states states, one action fewer than states, every
// action legal in its state, every step a transition of positive probability, and a terminal
// state only as its last state. max_states ≤ 0: no limit on the length.
void validate_demonstrations(const mdp::FiniteMdp& mdp, std::span<const Demonstration> demos,
                             int max_states, std::string_view where);

// The same dynamics, names, start and grid as `mdp`, with the reward r(s, a) = reward(s): a state's
// reward is paid on leaving it, so a terminal state's reward is never paid. Throws InvalidModel
// unless reward has one finite entry per state.
mdp::FiniteMdp state_reward_mdp(const mdp::FiniteMdp& mdp, const Eigen::VectorXd& reward);

// One trajectory from `start` following `policy`: it stops on entering a terminal state or when it
// has visited max_states states. Throws InvalidOption unless max_states ≥ 1.
Demonstration sample_trajectory(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& policy,
                                State start, int max_states, Rng& rng);

// `count` trajectories; demonstration i starts in starts[i % starts.size()], so every start state
// gets its share. Throws InvalidOption when starts is empty, count < 1 or max_states < 1.
std::vector<Demonstration> sample_demonstrations(const mdp::FiniteMdp& mdp,
                                                 const mdp::TabularPolicy& policy,
                                                 std::span<const State> starts, int count,
                                                 int max_states, Rng& rng);

// The demonstrations' empirical start distribution: the fraction of them starting in each state.
Eigen::VectorXd empirical_start_distribution(int num_states, std::span<const Demonstration> demos);

// How often the demonstrations visit each state, in total.
Eigen::VectorXd state_visit_counts(int num_states, std::span<const Demonstration> demos);

// ---------------------------------------------------------------------------------------------
// A gridworld with state features for the tests and lesson-irl.

struct FeatureGridworldOptions {
  double slip = 0.0;  // each move goes sideways with probability slip/2 each way, [0, 0.5]
};

// A 10×10 grid, goal G at the top left (terminal), four moves (up down left right; a move off
// the grid stays). Two features: φ_step(s) = 1 on every non-terminal cell and φ_mud(s) = 1 on
// the mud cells (M below), both 0 at G. The hidden reward θ* = (−1, −3): a step costs 1, a step
// out of mud 4. Every cell is a state (numbered 10·row + col).
//
//   row 0   G.........      A band of mud across row 4 with a way round at (4,9). The expert
//   row 1   ......M...      wades through it where going round costs more than 3 extra steps
//   row 2   ..MM..M...      (from (5,7) and everything left of it) and goes round where it costs
//   row 3   ..........      2 (from (5,8)), so its demonstrations pin 2 < θ_mud/θ_step < 4.
//   row 4   MMMMMMMMM.      They start at the S cells (`demo_starts`: the lower left block and
//   row 5   SSSSS.SSS.      (5,6), (5,7), (5,8)) and move only up and left, except for the one
//   row 6   SSSSS.....      step right from (5,8); so none of them ever enters the lower right
//   row 7   SSSSS.MM..      block (rows 6-9, columns 5-9), where behaviour cloning has nothing
//   row 8   SSSSS.....      to copy.
//   row 9   SSSSS.....
struct FeatureGridworld {
  mdp::FiniteMdp mdp;                      // the dynamics; its own rewards are −1 a step (unused)
  Eigen::MatrixXd features;                // S × K
  std::vector<std::string> feature_names;  // K
  Eigen::VectorXd true_theta;              // θ*, K
  std::vector<State> demo_starts;          // where the expert's demonstrations start
  std::vector<std::string> rows;           // the picture above
};

FeatureGridworld feature_gridworld(const FeatureGridworldOptions& options = {});

}  // namespace rl::tabular
