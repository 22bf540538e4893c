// Monte Carlo tree search, in the lectures' four steps (Coulom 2006; Kocsis & Szepesvári 2006):
//
//   1. Selection   from the root, while the node is fully expanded (every child visited), go to
//                  the child with the highest UCT = Q(s,a) + c·sqrt(ln N(s) / N(s,a));
//   2. Expansion   add one unvisited child of that node to the tree;
//   3. Simulation  play a rollout from it to the end of the game (random moves by default);
//   4. Backup      on every edge of the path: N ← N + 1, W ← W ± value (+ for the player who
//                  made the move, − for the other: the sign flips at each level), Q = W / N.
//
// After the budget (iterations or seconds) the move is the root child with the most visits (or
// the highest Q). The tree is kept between moves: set_root() with the position after the
// opponent's reply reuses the subtree that was already searched.
//
// With MctsSelection::Puct it is AlphaZero's search instead (Silver et al. 2018): every leaf is
// scored by the evaluator, which also gives priors P(s,a); all children are created at once, and
//   PUCT = Q(s,a) + C(s)·P(s,a)·sqrt(N(s)) / (1 + N(s,a)),  C(s) = log((1+N(s)+c_base)/c_base) +
//   c_init
// selects among them; optional Dirichlet noise on the root priors encourages exploration.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "planning/clock.hpp"
#include "planning/dirichlet.hpp"
#include "planning/game.hpp"
#include "planning/mcts_evaluator.hpp"
#include "planning/mcts_tree.hpp"

namespace rl::planning {

enum class MctsSelection { Uct, Puct };
enum class FinalMove { MostVisits, HighestValue };

struct MctsOptions {
  MctsSelection selection = MctsSelection::Uct;
  double uct_c = std::numbers::sqrt2;  // UCT's exploration constant c
  double c_base = 19652.0;             // PUCT: AlphaZero's C(s) constants
  double c_init = 1.25;
  int iterations = 1000;             // the budget, unless time_budget_seconds > 0
  double time_budget_seconds = 0.0;  // > 0: iterate until this much wall time has passed
  FinalMove final_move = FinalMove::MostVisits;
  bool random_expansion = true;    // UCT: expand a random unvisited child (false: the first)
  double dirichlet_alpha = 0.3;    // PUCT root noise η ~ Dir(α) ...
  double dirichlet_epsilon = 0.0;  // ... mixed in with weight ε (0: no noise; AlphaZero 0.25)
  bool reuse_tree = true;          // set_root() keeps the subtree of a known position
  int max_nodes = 1 << 21;         // the search stops early at this size (a 7x6 node is 88 bytes)
};

// One root child as tables show it.
struct MctsChildStats {
  Action action = -1;
  int visits = 0;
  double value_sum = 0.0;
  double q = 0.0;
  double prior = 0.0;
  double score = 0.0;  // its UCT or PUCT score at the parent now (+inf when unvisited in UCT)
};

struct MctsResult {
  Action best_action = -1;
  int iterations = 0;   // done by this search
  int root_visits = 0;  // including earlier searches of a reused tree
  int tree_nodes = 0;
  int max_depth = 0;  // deepest leaf reached below the root
  bool stopped_by_node_limit = false;
  double value = 0.0;  // Q of the chosen move, for the player to move at the root
  std::vector<MctsChildStats> children;
};

// What one iteration did, step by step (for lessons; recording it costs allocations).
struct MctsTrace {
  struct Selection {
    int node = -1;                         // where the choice was made
    std::vector<MctsChildStats> children;  // their scores
    int chosen = -1;                       // the node chosen
  };
  struct Backup {
    int node = -1;
    Action action = -1;
    int player = 0;  // the player the edge's W counts for
    double delta = 0.0;
    int visits_before = 0;
    double value_sum_before = 0.0;
  };
  std::vector<Selection> selection;
  int expanded = -1;  // the node added to the tree (-1: the path ended at a terminal)
  int leaf = -1;      // the node whose value was backed up
  bool terminal_leaf = false;
  std::vector<Action> rollout;  // the rollout's moves, when the evaluator records them
  double leaf_value = 0.0;      // value for the player who moved into the leaf
  std::vector<Backup> backup;
};

template <Game G, class Evaluator = RolloutEvaluator<>>
requires MctsEvaluator<Evaluator, G>
class Mcts {
 public:
  using State = typename G::State;
  using Node = MctsNode<State>;

  // Validates the options; InvalidOption names the one at fault.
  Mcts(const G& game, MctsOptions options = {}, Evaluator evaluator = {})
      : game_(game), options_(options), evaluator_(std::move(evaluator)) {
    validate(options_);
  }

  // Searches from `state` next: keeps the tree when `state` is the root or a visited child or
  // grandchild of it (and reuse_tree is on), otherwise starts a new tree.
  void set_root(const State& state) {
    if (options_.reuse_tree && tree_.size() > 0) {
      if (tree_[0].state == state) return;
      for (int c = tree_[0].first_child; c >= 0 && c < tree_[0].first_child + tree_[0].num_children;
           ++c) {
        if (tree_[c].visits == 0) continue;
        if (tree_[c].state == state) return reroot(c);
        for (int g = tree_[c].first_child;
             g >= 0 && g < tree_[c].first_child + tree_[c].num_children; ++g) {
          if (tree_[g].visits > 0 && tree_[g].state == state) return reroot(g);
        }
      }
    }
    reset(state);
  }

  // After `action` is played at the root: its subtree becomes the tree (or a new tree starts).
  void advance(Action action) {
    if (tree_.size() == 0) throw std::logic_error("Mcts::advance: no root (call set_root first)");
    const Node& root = tree_[0];
    for (int c = root.first_child; c >= 0 && c < root.first_child + root.num_children; ++c) {
      if (tree_[c].action == action && tree_[c].visits > 0 && options_.reuse_tree) return reroot(c);
    }
    reset(game_.apply(root.state, action));
  }

  // Forgets the tree (a new game).
  void clear() { tree_.nodes.clear(); }

  // Runs the budget from the root.
  MctsResult search(Rng& rng) {
    if (tree_.size() == 0) throw std::logic_error("Mcts::search: no root (call set_root first)");
    int done = 0;
    bool node_limit = false;
    auto room = [&] {
      node_limit = tree_.size() + game_.num_distinct_actions() > options_.max_nodes;
      return !node_limit;
    };
    max_depth_ = 0;
    if (options_.selection == MctsSelection::Puct && tree_[0].visits == 0 && room()) {
      iterate(rng);  // evaluates and expands the root
      ++done;
    }
    if (options_.selection == MctsSelection::Puct && options_.dirichlet_epsilon > 0.0) {
      add_root_noise(rng);
    }
    if (options_.time_budget_seconds > 0.0) {
      const Deadline deadline(options_.time_budget_seconds);  // the only clock read of MCTS
      while (room() && !deadline.expired()) {
        for (int k = 0; k < 16 && room(); ++k, ++done) iterate(rng);
      }
    } else {
      tree_.nodes.reserve(static_cast<std::size_t>(
          std::min<long long>(options_.max_nodes, tree_.size() + 8LL * options_.iterations)));
      for (; done < options_.iterations && room(); ++done) iterate(rng);
    }
    MctsResult result;
    result.best_action = best_action();
    result.iterations = done;
    result.root_visits = tree_[0].visits;
    result.tree_nodes = tree_.size();
    result.max_depth = max_depth_;
    result.stopped_by_node_limit = node_limit;
    result.children = root_children();
    for (const MctsChildStats& c : result.children) {
      if (c.action == result.best_action) result.value = c.q;
    }
    return result;
  }

  // One iteration: selection, expansion, simulation, backup. With `trace`, records each step.
  void iterate(Rng& rng, MctsTrace* trace = nullptr) {
    if (trace) *trace = MctsTrace{};
    const bool puct = options_.selection == MctsSelection::Puct;
    int node = 0;
    int depth = 0;

    // 1. Selection: descend while the node is fully expanded (UCT) / already visited (PUCT).
    while (!tree_[node].terminal &&
           (puct ? tree_[node].visits > 0 : tree_[node].fully_expanded())) {
      const int child = puct ? select_puct(tree_, node, options_.c_base, options_.c_init)
                             : select_uct(tree_, node, options_.uct_c);
      if (trace) trace->selection.push_back({node, children_stats(node), child});
      node = child;
      ++depth;
      if (tree_[node].visits == 0) break;  // PUCT reached a new node
    }

    // 2. Expansion.
    if (!puct && !tree_[node].terminal) {
      if (tree_[node].first_child < 0) create_children(node, {});
      node = expand_one(node, rng);
      ++depth;
      if (trace) trace->expanded = node;
    } else if (tree_[node].visits == 0 && node != 0) {
      reach(node);  // PUCT: the node's state, now that it is visited
      if (trace) trace->expanded = node;
    }
    max_depth_ = std::max(max_depth_, depth);

    // 3. Simulation: the leaf's value, for player 0.
    const Node& leaf = tree_[node];
    double value0 = 0.0;
    if (leaf.terminal) {
      value0 = game_.returns(leaf.state, 0);
    } else {
      const State state = leaf.state;
      const int to_move = game_.current_player(state);
      double v = 0.0;
      if (puct) {
        game_.legal_actions(state, legal_);
        priors_.assign(legal_.size(), 0.0);
        v = evaluator_.evaluate(game_, state, std::span<const Action>(legal_),
                                std::span<double>(priors_), rng);
        create_children(node, priors_);
      } else {
        v = evaluator_.evaluate(game_, state, {}, {}, rng);
      }
      value0 = to_move == 0 ? v : -v;
      if constexpr (requires { evaluator_.last_rollout(); }) {
        if (trace) trace->rollout = evaluator_.last_rollout();
      }
    }
    if (trace) {
      trace->leaf = node;
      trace->terminal_leaf = tree_[node].terminal;
      trace->leaf_value = tree_[node].player == 0 ? value0 : -value0;
    }

    // 4. Backup: N += 1 and W += value, seen from the player who made each move.
    for (int n = node; n >= 0; n = tree_[n].parent) {
      Node& edge = tree_[n];
      const double delta = edge.player == 0 ? value0 : -value0;
      if (trace)
        trace->backup.push_back({n, edge.action, edge.player, delta, edge.visits, edge.value_sum});
      edge.visits += 1;
      edge.value_sum += delta;
    }
  }

  // The move to play: the root child with the most visits (ties: higher Q) or the highest Q
  // (ties: more visits). -1 when the root has no visited child.
  Action best_action() const {
    const Node& root = tree_[0];
    int best = -1;
    for (int c = root.first_child; c >= 0 && c < root.first_child + root.num_children; ++c) {
      if (tree_[c].visits == 0) continue;
      if (best < 0) {
        best = c;
        continue;
      }
      const Node& a = tree_[c];
      const Node& b = tree_[best];
      const bool better = options_.final_move == FinalMove::MostVisits
                              ? (a.visits > b.visits || (a.visits == b.visits && a.q() > b.q()))
                              : (a.q() > b.q() || (a.q() == b.q() && a.visits > b.visits));
      if (better) best = c;
    }
    return best < 0 ? -1 : tree_[best].action;
  }

  // π(a|s0) ∝ N(s0, a)^(1/τ) over the root children (τ = 0: all mass on the most visited).
  std::vector<double> visit_policy(double temperature) const {
    const Node& root = tree_[0];
    std::vector<double> pi(static_cast<std::size_t>(root.num_children), 0.0);
    if (root.num_children == 0) return pi;
    if (temperature <= 0.0) {
      const Action a = best_action();
      for (int k = 0; k < root.num_children; ++k) {
        if (tree_[root.first_child + k].action == a) pi[static_cast<std::size_t>(k)] = 1.0;
      }
      return pi;
    }
    double total = 0.0;
    for (int k = 0; k < root.num_children; ++k) {
      pi[static_cast<std::size_t>(k)] =
          std::pow(tree_[root.first_child + k].visits, 1.0 / temperature);
      total += pi[static_cast<std::size_t>(k)];
    }
    for (double& p : pi) p = total > 0.0 ? p / total : 1.0 / static_cast<double>(pi.size());
    return pi;
  }

  // The children of `node` with their statistics and current selection scores.
  std::vector<MctsChildStats> children_stats(int node) const {
    const Node& parent = tree_[node];
    std::vector<MctsChildStats> out;
    const double rate = puct_exploration_rate(parent.visits, options_.c_base, options_.c_init);
    for (int c = parent.first_child; c >= 0 && c < parent.first_child + parent.num_children; ++c) {
      const Node& n = tree_[c];
      const double score = options_.selection == MctsSelection::Puct
                               ? puct_score(n.q(), n.prior, n.visits, parent.visits, rate)
                               : uct_score(n.value_sum, n.visits, parent.visits, options_.uct_c);
      out.push_back({n.action, n.visits, n.value_sum, n.q(), n.prior, score});
    }
    return out;
  }
  std::vector<MctsChildStats> root_children() const { return children_stats(0); }

  const MctsTree<State>& tree() const { return tree_; }
  const G& game() const { return game_; }
  const MctsOptions& options() const { return options_; }
  Evaluator& evaluator() { return evaluator_; }
  // Changes the budget (or any option) between searches; validated like the constructor's.
  void set_options(const MctsOptions& options) {
    validate(options);
    options_ = options;
  }

  static void validate(const MctsOptions& o) {
    auto fail = [](const char* name, double value, const char* allowed) {
      throw InvalidOption(fmt::format("MctsOptions::{} = {}: allowed {}", name, value, allowed));
    };
    if (!(o.uct_c >= 0.0) || !std::isfinite(o.uct_c)) fail("uct_c", o.uct_c, ">= 0 (finite)");
    if (!(o.c_base > 0.0) || !std::isfinite(o.c_base)) fail("c_base", o.c_base, "> 0 (finite)");
    if (!(o.c_init >= 0.0) || !std::isfinite(o.c_init)) fail("c_init", o.c_init, ">= 0 (finite)");
    if (o.iterations < 1) fail("iterations", o.iterations, ">= 1");
    if (!(o.time_budget_seconds >= 0.0) || !std::isfinite(o.time_budget_seconds)) {
      fail("time_budget_seconds", o.time_budget_seconds, ">= 0 (0: use iterations)");
    }
    if (!(o.dirichlet_alpha > 0.0)) fail("dirichlet_alpha", o.dirichlet_alpha, "> 0");
    if (!(o.dirichlet_epsilon >= 0.0 && o.dirichlet_epsilon <= 1.0)) {
      fail("dirichlet_epsilon", o.dirichlet_epsilon, "0 .. 1");
    }
    if (o.max_nodes < 2) fail("max_nodes", o.max_nodes, ">= 2");
  }

 private:
  void reset(const State& state) {
    tree_.nodes.clear();
    Node root;
    root.state = state;
    root.terminal = game_.is_terminal(state);
    root.player = opponent(game_.current_player(state));
    tree_.nodes.push_back(root);
  }

  // Appends the children of `node` (one per legal move, unvisited, states not computed yet).
  void create_children(int node, const std::vector<double>& priors) {
    const State state = tree_[node].state;
    game_.legal_actions(state, legal_);
    const int player = game_.current_player(state);
    const int first = tree_.size();
    const double uniform = legal_.empty() ? 0.0 : 1.0 / static_cast<double>(legal_.size());
    for (std::size_t k = 0; k < legal_.size(); ++k) {
      Node child;
      child.parent = node;
      child.action = legal_[k];
      child.player = player;
      child.prior = priors.empty() ? uniform : priors[k];
      tree_.nodes.push_back(child);
    }
    tree_[node].first_child = first;
    tree_[node].num_children = static_cast<int>(legal_.size());
  }

  // UCT expansion: moves one unvisited child (random or first) to the front of the unvisited
  // part of the block, computes its state and returns it.
  int expand_one(int node, Rng& rng) {
    Node& parent = tree_[node];
    const int unvisited = parent.num_children - parent.num_expanded;
    const int slot = parent.first_child + parent.num_expanded;
    const int pick = options_.random_expansion ? slot + rl::uniform_int(rng, unvisited) : slot;
    std::swap(tree_[slot], tree_[pick]);  // unvisited slots have no subtree: swapping is safe
    parent.num_expanded += 1;
    reach(slot);
    return slot;
  }

  void reach(int node) {
    Node& n = tree_[node];
    n.state = game_.apply(tree_[n.parent].state, n.action);
    n.terminal = game_.is_terminal(n.state);
  }

  void add_root_noise(Rng& rng) {
    Node& root = tree_[0];
    if (root.num_children == 0) return;
    std::vector<double> p;
    for (int c = root.first_child; c < root.first_child + root.num_children; ++c)
      p.push_back(tree_[c].prior);
    add_dirichlet_noise(p, options_.dirichlet_alpha, options_.dirichlet_epsilon, rng);
    for (int k = 0; k < root.num_children; ++k)
      tree_[root.first_child + k].prior = p[static_cast<std::size_t>(k)];
  }

  // Keeps only the subtree of `node`, renumbered breadth first (children blocks stay contiguous).
  void reroot(int node) {
    std::vector<Node> kept;
    kept.push_back(tree_[node]);
    kept[0].parent = -1;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const int old_first = kept[i].first_child;
      if (old_first < 0) continue;
      kept[i].first_child = static_cast<int>(kept.size());
      for (int k = 0; k < kept[i].num_children; ++k) {
        Node child = tree_[old_first + k];
        child.parent = static_cast<int>(i);
        kept.push_back(child);
      }
    }
    tree_.nodes.swap(kept);
  }

  const G& game_;
  MctsOptions options_;
  Evaluator evaluator_;
  MctsTree<State> tree_;
  std::vector<Action> legal_;
  std::vector<double> priors_;
  int max_depth_ = 0;
};

}  // namespace rl::planning
