// Finite Markov decision processes (Sutton & Barto §3.1): states, legal actions per state, and the
// dynamics p(s', r | s, a) as a list of outcomes per state-action pair.
//
// Storage is compressed sparse rows: the legal (s, a) pairs of state s are pairs
// [pair_begin(s), pair_end(s)), and the outcomes of pair k are a contiguous span. A value-iteration
// sweep is therefore three nested flat loops over contiguous arrays.
//
// A FiniteMdp is immutable and is made only by MdpBuilder::build(), which validates it.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/errors.hpp"
#include "core/types.hpp"

namespace rl::mdp {

// One branch of p(·|s,a): with probability `prob` the next state is `next` and the reward
// `reward`. `terminal` is true when `next` is a terminal state (the episode ends, v(next) = 0).
struct Outcome {
  double prob;
  State next;
  double reward;
  bool terminal;
};

// How the states of an MDP sit on a rows × cols grid, so any tool can draw values and policies.
struct GridLayout {
  int rows = 0;
  int cols = 0;
  std::vector<State> cell_state;        // rows*cols, row-major; -1 where no state (a wall)
  std::vector<int> state_cell;          // per state: its cell, or -1 when it is not drawn
  std::vector<bool> wall;               // rows*cols
  std::vector<std::string> cell_label;  // rows*cols: "" or a marker such as "S", "G", "A", "A'"

  GridLayout() = default;
  GridLayout(int rows_, int cols_);  // all cells free, no states assigned yet
  int cell(int row, int col) const { return row * cols + col; }
  int row_of(int cell_index) const { return cell_index / cols; }
  int col_of(int cell_index) const { return cell_index % cols; }
};

class FiniteMdp {
 public:
  int num_states() const { return static_cast<int>(state_pair_begin_.size()) - 1; }
  int num_actions() const { return static_cast<int>(action_names_.size()); }
  int num_pairs() const { return static_cast<int>(pair_action_.size()); }
  int num_outcomes() const { return static_cast<int>(outcomes_.size()); }

  // The legal actions of s, in increasing order. Empty exactly for terminal states.
  std::span<const Action> legal_actions(State s) const {
    return {pair_action_.data() + state_pair_begin_[s],
            pair_action_.data() + state_pair_begin_[s + 1]};
  }
  bool is_terminal(State s) const { return terminal_[s]; }
  bool is_legal(State s, Action a) const;

  // The outcomes of (s, a). Throws InvalidModel when a is not legal in s.
  std::span<const Outcome> outcomes(State s, Action a) const;
  // r(s, a) = Σ p(s', r | s, a) r   (S&B eq. 3.5). Throws InvalidModel when a is not legal in s.
  double expected_reward(State s, Action a) const;

  // Flat CSR access for fast sweeps: pairs of s are [pair_begin(s), pair_end(s)).
  int pair_begin(State s) const { return state_pair_begin_[s]; }
  int pair_end(State s) const { return state_pair_begin_[s + 1]; }
  Action pair_action(int pair) const { return pair_action_[pair]; }
  double pair_reward(int pair) const { return pair_reward_[pair]; }
  std::span<const Outcome> pair_outcomes(int pair) const {
    return {outcomes_.data() + pair_outcome_begin_[pair],
            outcomes_.data() + pair_outcome_begin_[pair + 1]};
  }
  // Index of pair (s, a), or -1 when a is not legal in s.
  int pair_index(State s, Action a) const;

  // Start distribution d0(s), summing to 1, zero on terminal states.
  const Eigen::VectorXd& start_distribution() const { return start_; }
  std::span<const State> terminal_states() const { return terminal_list_; }

  const std::string& name() const { return name_; }
  const std::string& state_name(State s) const { return state_names_[s]; }
  const std::string& action_name(Action a) const { return action_names_[a]; }
  // The problem's textbook discount (metadata for lessons; algorithms take γ as an option).
  double gamma() const { return gamma_; }
  const std::optional<GridLayout>& grid() const { return grid_; }

 private:
  friend class MdpBuilder;
  FiniteMdp() = default;

  std::string name_;
  std::vector<int> state_pair_begin_;    // S+1
  std::vector<Action> pair_action_;      // per pair
  std::vector<double> pair_reward_;      // per pair: r(s,a)
  std::vector<int> pair_outcome_begin_;  // pairs+1
  std::vector<Outcome> outcomes_;
  std::vector<bool> terminal_;
  std::vector<State> terminal_list_;
  Eigen::VectorXd start_;
  std::vector<std::string> state_names_;
  std::vector<std::string> action_names_;
  double gamma_ = 1.0;
  std::optional<GridLayout> grid_;
};

// Collects states, actions and transitions in any order, then validates and packs them.
//
//   MdpBuilder b(3, 2);                       // 3 states, 2 actions
//   b.add_transition(0, 1, 0.5, 1, -1.0);     // p(s'=1, r=-1 | s=0, a=1) = 0.5
//   ...
//   b.set_terminal(2).set_start(0);
//   FiniteMdp mdp = b.build();                // throws rl::InvalidModel on any error
//   FiniteMdp mdp = std::move(b).build();     // the same, moving the data out of b (large models)
//
// An action is legal in s exactly when some transition is added for (s, a). Several entries for
// the same (s, a, s', r) are kept as separate outcomes (their probabilities add).
class MdpBuilder {
 public:
  MdpBuilder(int num_states, int num_actions);

  MdpBuilder& set_name(std::string name);
  MdpBuilder& set_state_name(State s, std::string name);
  MdpBuilder& set_action_name(Action a, std::string name);
  MdpBuilder& set_terminal(State s, bool terminal = true);
  MdpBuilder& add_transition(State s, Action a, double prob, State next, double reward);
  MdpBuilder& set_start(State s);  // deterministic start
  MdpBuilder& set_start_distribution(std::vector<double> d0);
  MdpBuilder& set_gamma(double gamma);
  MdpBuilder& set_grid(GridLayout grid);  // sizes checked in build(); an empty state_cell is
                                          // filled from cell_state

  int num_states() const { return num_states_; }
  int num_actions() const { return num_actions_; }

  // Validates and packs. Throws InvalidModel whose message names the state, the action and the
  // offending value: a negative, NaN or infinite probability; probabilities of (s, a) not summing
  // to 1 within 1e-9; a next state out of range; a NaN or infinite reward; a non-terminal state
  // without actions; an empty model; a start distribution that is negative, does not sum to 1, or
  // puts mass on a terminal state. Without set_start*, the start is uniform over non-terminal
  // states.
  //
  // build() const& copies what it needs and leaves the builder as it was. build() && (called as
  // std::move(builder).build(), or on a temporary) moves the names and the grid into the model
  // and frees the collected transitions before it returns, so a large model is not held twice.
  // Afterwards (or when it throws) the builder is valid but unspecified: do not build it again.
  FiniteMdp build() const&;
  FiniteMdp build() &&;

 private:
  struct Entry {
    State s;
    Action a;
    double prob;
    State next;
    double reward;
  };
  int num_states_;
  int num_actions_;
  std::string name_;
  std::vector<std::string> state_names_;
  std::vector<std::string> action_names_;
  std::vector<bool> terminal_;
  std::vector<Entry> entries_;
  std::optional<std::vector<double>> start_;
  double gamma_ = 1.0;
  std::optional<GridLayout> grid_;

  // The one body of both build()s: Self is const MdpBuilder& (copy) or MdpBuilder (move).
  template <typename Self>
  static FiniteMdp build_from(Self&& self);
};

}  // namespace rl::mdp
