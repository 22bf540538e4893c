// Vocabulary shared by the dynamic-programming algorithms (Sutton & Barto chapter 4): how a sweep
// runs, what an observer sees after each sweep, and sets of greedy actions per state.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::tabular {

using mdp::ActionValues;
using mdp::FiniteMdp;
using mdp::TabularPolicy;
using mdp::Values;

// Synchronous: v_{k+1} is computed from v_k alone (two arrays, S&B §4.1).
// InPlace: each new value overwrites the old one at once and later backups of the same sweep
// already use it (Gauss-Seidel; S&B §4.1 "in place", usually fewer sweeps).
enum class SweepMode { Synchronous, InPlace };

// The order in which an in-place sweep visits the states (a synchronous sweep gives the same
// result in any order).
//   Index: 0, 1, ..., S−1.
//   BackwardFromTerminals: breadth-first backwards from the terminal states, so a state comes
//     after its successors on the shortest path to termination; on a deterministic shortest-path
//     problem one in-place sweep then propagates the exact values from the goal outwards. States
//     that cannot reach a terminal follow in index order.
enum class StateOrder { Index, BackwardFromTerminals };

// V₀ for value iteration:
//   Zero:       all zero (S&B §4.4);
//   MaxReward:  V₀(s) = max_a r(s,a), the best one-step value, as in the course notes
//               (notes-mdp-bandits-planning-robotics, "Value Iteration");
//   LowerBound: V₀(s) = min(0, min_{s,a} r(s,a)) / (1 − γ), below v* everywhere (needs γ < 1).
//               From below, value iteration rises monotonically to v*, and in-place sweeps in
//               StateOrder::BackwardFromTerminals solve a deterministic shortest-path problem
//               in one sweep (each state sees its successor on the shortest path already
//               solved, and every unsolved neighbour is still pessimistic).
enum class InitialValues { Zero, MaxReward, LowerBound };

// What an observer sees after each sweep.
struct SweepInfo {
  int iteration = 0;     // policy-iteration round (0-based); 0 outside policy iteration
  int sweep = 0;         // 1, 2, ... within the current evaluation / value-iteration run
  double delta = 0.0;    // max_s |v_new(s) − v_old(s)| of this sweep
  const Values& values;  // the values after this sweep
};
using SweepObserver = std::function<void(const SweepInfo&)>;

// A set of actions per state, stored flat (compressed rows): the greedy actions of every state.
// Empty for terminal states.
class ActionSets {
 public:
  ActionSets() = default;
  int num_states() const { return static_cast<int>(begin_.size()) - 1; }
  std::span<const Action> operator[](State s) const {
    return {actions_.data() + begin_[static_cast<std::size_t>(s)],
            actions_.data() + begin_[static_cast<std::size_t>(s) + 1]};
  }
  bool contains(State s, Action a) const {
    for (Action b : (*this)[s]) {
      if (b == a) return true;
    }
    return false;
  }
  friend bool operator==(const ActionSets&, const ActionSets&) = default;

  // Building: clear(), then for each state in index order push() its actions and close_state().
  void clear() {
    begin_.assign(1, 0);
    actions_.clear();
  }
  void push(Action a) { actions_.push_back(a); }
  void close_state() { begin_.push_back(static_cast<int>(actions_.size())); }

 private:
  std::vector<int> begin_ = {0};
  std::vector<Action> actions_;
};

}  // namespace rl::tabular
