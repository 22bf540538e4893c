// UCT with your selection and backup, on the toolkit's search tree (planning/mcts_tree.hpp) and
// its rollout evaluator (planning/mcts_evaluator.hpp), so that it runs where the toolkit's MCTS
// runs. Nothing to edit here.
//
// Mcts (planning/mcts.hpp) has no hook for its selection rule or its backup, so the four steps
// of Mcts::iterate are spelled out below with your two functions in their place: selection by
// uct_select while the node is fully expanded, expansion of one random unvisited child, a random
// rollout, and uct_backup along the path. Everything else is done as Mcts does it, drawing the
// same random numbers in the same order: with the same seed both grow the same tree.
#pragma once

#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "exercises/17-uct/uct.hpp"
#include "planning/game.hpp"
#include "planning/mcts.hpp"
#include "planning/mcts_evaluator.hpp"
#include "planning/mcts_tree.hpp"

namespace rl::exercises {

template <planning::Game G>
class StudentUct {
 public:
  using State = typename G::State;
  using Node = planning::MctsNode<State>;

  StudentUct(const G& game, double c) : game_(game), c_(c) {}

  // A new tree with `state` at the root.
  void set_root(const State& state) {
    tree_.nodes.clear();
    Node root;
    root.state = state;
    root.terminal = game_.is_terminal(state);
    root.player = planning::opponent(game_.current_player(state));
    tree_.nodes.push_back(root);
  }

  // One iteration: selection, expansion, simulation, backup.
  void iterate(Rng& rng) {
    int node = 0;
    // 1. Selection (your uct_select).
    while (!tree_[node].terminal && tree_[node].fully_expanded()) node = select(node);
    // 2. Expansion: one unvisited child, drawn at random.
    if (!tree_[node].terminal) {
      if (tree_[node].first_child < 0) create_children(node);
      node = expand_one(node, rng);
    }
    // 3. Simulation: the result for the player who moved into the leaf.
    const Node& leaf = tree_[node];
    double value = 0.0;
    if (leaf.terminal) {
      value = game_.returns(leaf.state, leaf.player);
    } else {  // the evaluator scores the leaf for the player to move there, the other player
      value = -evaluator_.evaluate(game_, leaf.state, std::span<const Action>{},
                                   std::span<double>{}, rng);
    }
    // 4. Backup (your uct_backup), from the leaf to the root.
    std::vector<UctEdge> path;
    for (int n = node; n >= 0; n = tree_[n].parent) {
      path.push_back({tree_[n].action, tree_[n].player, tree_[n].visits, tree_[n].value_sum});
    }
    uct_backup(path, value);
    int k = 0;
    for (int n = node; n >= 0; n = tree_[n].parent, ++k) {
      tree_[n].visits = path[static_cast<std::size_t>(k)].visits;
      tree_[n].value_sum = path[static_cast<std::size_t>(k)].value_sum;
    }
  }

  // The root child with the most visits (ties: the higher Q), as Mcts::best_action; -1 if none.
  Action best_action() const {
    const Node& root = tree_[0];
    int best = -1;
    for (int c = root.first_child; c >= 0 && c < root.first_child + root.num_children; ++c) {
      if (tree_[c].visits == 0) continue;
      if (best < 0 || tree_[c].visits > tree_[best].visits ||
          (tree_[c].visits == tree_[best].visits && tree_[c].q() > tree_[best].q())) {
        best = c;
      }
    }
    return best < 0 ? -1 : tree_[best].action;
  }

  // The root's children with their statistics and your UCT scores, as the lesson's tables show.
  std::vector<planning::MctsChildStats> root_children() const {
    const Node& root = tree_[0];
    std::vector<planning::MctsChildStats> out;
    for (int c = root.first_child; c >= 0 && c < root.first_child + root.num_children; ++c) {
      const Node& n = tree_[c];
      out.push_back({n.action, n.visits, n.value_sum, n.q(), n.prior,
                     ucb1_score(n.value_sum, n.visits, root.visits, c_)});
    }
    return out;
  }

  const planning::MctsTree<State>& tree() const { return tree_; }

 private:
  int select(int node) const {
    const Node& parent = tree_[node];
    std::vector<UctEdge> children;
    for (int i = parent.first_child; i < parent.first_child + parent.num_children; ++i) {
      children.push_back({tree_[i].action, tree_[i].player, tree_[i].visits, tree_[i].value_sum});
    }
    const int k = uct_select(children, parent.visits, c_);
    if (k < 0 || k >= parent.num_children) {
      throw std::out_of_range("uct_select returned a child index out of range");
    }
    return parent.first_child + k;
  }

  // One unvisited child per legal move, with the uniform prior Mcts gives them under UCT.
  void create_children(int node) {
    const State state = tree_[node].state;
    const std::vector<Action> legal = planning::legal_actions(game_, state);
    const int player = game_.current_player(state);
    const int first = tree_.size();
    for (Action a : legal) {
      Node child;
      child.parent = node;
      child.action = a;
      child.player = player;
      child.prior = 1.0 / static_cast<double>(legal.size());
      tree_.nodes.push_back(child);
    }
    tree_[node].first_child = first;
    tree_[node].num_children = static_cast<int>(legal.size());
  }

  // Moves a random unvisited child to the front of the unvisited part and reaches it.
  int expand_one(int node, Rng& rng) {
    Node& parent = tree_[node];
    const int unvisited = parent.num_children - parent.num_expanded;
    const int slot = parent.first_child + parent.num_expanded;
    const int pick = slot + rl::uniform_int(rng, unvisited);
    std::swap(tree_[slot], tree_[pick]);
    parent.num_expanded += 1;
    Node& child = tree_[slot];
    child.state = game_.apply(tree_[child.parent].state, child.action);
    child.terminal = game_.is_terminal(child.state);
    return slot;
  }

  const G& game_;
  double c_;
  planning::RolloutEvaluator<> evaluator_;
  planning::MctsTree<State> tree_;
};

}  // namespace rl::exercises
