// A game tree written out by hand, as a game of the toolkit (the rl::planning::Game concept), so
// that every search of rl::planning runs on the textbook's small trees, Russell & Norvig's
// Figure 5.2 among them. Nothing to edit here.
//
// Node 0 is the root, where MAX (player 0) moves; the players alternate level by level. A node
// without children is a leaf: the game ends there, worth its utility to MAX (and minus that to
// MIN). Action k at a node leads to its k-th child, so the moves are searched left to right.
//
// The tree remembers every node that apply() produced, in order (reached()): the positions a
// search has looked at, which shows what alpha-beta prunes.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "planning/game.hpp"

namespace rl::exercises {

class GameTree {
 public:
  struct State {
    int node = 0;
    friend bool operator==(const State&, const State&) = default;
  };

  // children[n]: the children of node n, left to right (empty for a leaf); utility[n]: the value
  // of leaf n for MAX; names[n]: its label. Every node but the root has exactly one parent.
  GameTree(std::vector<std::vector<int>> children, std::vector<double> utility,
           std::vector<std::string> names)
      : children_(std::move(children)),
        utility_(std::move(utility)),
        names_(std::move(names)),
        depth_(children_.size(), 0) {
    const std::size_t n = children_.size();
    if (n == 0 || utility_.size() != n || names_.size() != n) {
      throw InvalidModel("GameTree: children, utility and names need one entry per node");
    }
    for (std::size_t v = 0; v < n; ++v) {  // parents come before their children
      for (int c : children_[v]) {
        if (c <= static_cast<int>(v) || c >= static_cast<int>(n)) {
          throw InvalidModel(fmt::format("GameTree: node {} has child {}", v, c));
        }
        depth_[static_cast<std::size_t>(c)] = depth_[v] + 1;
        branching_ = std::max(branching_, static_cast<int>(children_[v].size()));
      }
      height_ = std::max(height_, depth_[v]);
    }
  }

  // Russell & Norvig, Figure 5.2: MAX at A chooses among the MIN nodes B, C and D (moves a1, a2,
  // a3), each of which has three leaves. Minimax values: B = 3, C = 2, D = 2, A = 3.
  static GameTree figure_5_2() {
    return GameTree(
        {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {}, {}, {}, {}, {}, {}, {}, {}, {}},
        {0, 0, 0, 0, 3, 12, 8, 2, 4, 6, 14, 5, 2},
        {"A", "B", "C", "D", "b1", "b2", "b3", "c1", "c2", "c3", "d1", "d2", "d3"});
  }

  std::string name() const { return "game tree"; }
  State initial_state() const { return {}; }
  int current_player(const State& s) const { return depth_[index(s)] % 2; }
  void legal_actions(const State& s, std::vector<Action>& actions) const {
    actions.clear();
    for (std::size_t k = 0; k < children_[index(s)].size(); ++k) {
      actions.push_back(static_cast<Action>(k));
    }
  }
  State apply(const State& s, Action action) const {
    const std::vector<int>& kids = children_[index(s)];
    if (action < 0 || action >= static_cast<Action>(kids.size())) {
      throw planning::IllegalMove(fmt::format("GameTree: action {} at node {} ({} children)",
                                              action, names_[index(s)], kids.size()));
    }
    const int child = kids[static_cast<std::size_t>(action)];
    reached_.push_back(child);
    return {child};
  }
  bool is_terminal(const State& s) const { return children_[index(s)].empty(); }
  double returns(const State& s, int player) const {
    if (!is_terminal(s)) return 0.0;
    return player == 0 ? utility_[index(s)] : -utility_[index(s)];
  }
  std::uint64_t hash(const State& s) const {
    return 0x9E37'79B9'7F4A'7C15ULL * static_cast<std::uint64_t>(s.node + 1);
  }
  std::string to_string(const State& s) const { return names_[index(s)]; }
  std::string action_name(const State& s, Action action) const {
    return names_[static_cast<std::size_t>(children_[index(s)][static_cast<std::size_t>(action)])];
  }
  int num_distinct_actions() const { return std::max(branching_, 1); }
  int max_game_length() const { return std::max(height_, 1); }

  // The state of node n, the utility of a leaf for MAX, a node's label and its children.
  State node(int n) const { return {n}; }
  double utility(int n) const { return utility_[static_cast<std::size_t>(n)]; }
  const std::string& label(int n) const { return names_[static_cast<std::size_t>(n)]; }
  const std::vector<int>& children(int n) const { return children_[static_cast<std::size_t>(n)]; }
  int size() const { return static_cast<int>(children_.size()); }

  // The nodes apply() has produced since the last forget(), in order.
  const std::vector<int>& reached() const { return reached_; }
  void forget() const { reached_.clear(); }

 private:
  std::size_t index(const State& s) const { return static_cast<std::size_t>(s.node); }

  std::vector<std::vector<int>> children_;
  std::vector<double> utility_;
  std::vector<std::string> names_;
  std::vector<int> depth_;
  int branching_ = 0;
  int height_ = 0;
  mutable std::vector<int> reached_;  // a record kept for the checks, not part of the rules
};

static_assert(planning::Game<GameTree>);

}  // namespace rl::exercises
