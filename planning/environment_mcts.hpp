// MCTS for one agent in an mdp Environment: decision-time planning with a simulator (S&B §8.11).
//
// The simulator is a copy of the environment, taken in the state to plan from: copying a concrete
// environment (MdpEnvironment, a gridworld) gives a second one in the same state, and each
// iteration steps a fresh copy, so the copy should be cheap: FiniteMdpSimulator (a pointer to the
// model and a state, mdp_simulator.hpp) plans from any state of a FiniteMdp; an MdpEnvironment
// copies its sampling tables every iteration. The four steps are those of the two-player search,
// with returns instead of wins:
//   1. Selection   at a node whose actions have all been tried, take the action with the highest
//                  UCT = Q(s,a) + c·sqrt(ln N(s) / N(s,a)) and sample its outcome in the simulator;
//   2. Expansion   at a node with an untried action, try one (chosen at random);
//   3. Simulation  from the new state, random actions until the episode ends or max_depth;
//   4. Backup      every edge on the path gets the discounted return from it on,
//                  G = r + γ·G', and Q(s,a) = W(s,a) / N(s,a) is their mean.
// A simulator may choose the rollout's actions itself: if it has `Action rollout_action(State,
// Rng&)`, the simulation step takes those instead of uniformly random ones (a rollout policy
// with domain knowledge, as Silver & Veness's POMCP uses; see pomdp/belief_mcts.hpp).
// Transitions may be stochastic: each action keeps the next states it has led to, each a node.
// Q is in the units of the returns, so c should be of the order of their range.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "mdp/environment.hpp"
#include "planning/clock.hpp"
#include "planning/mcts_tree.hpp"

namespace rl::planning {

// An environment usable as a simulator: copyable (a copy continues from the same state) and
// stepping like rl::mdp::Environment.
template <class Env>
concept SimulatorEnvironment = std::copy_constructible<Env> &&
    requires(Env& env, const Env& cenv, Action a, Rng& rng, State s) {
  { env.step(a, rng) } -> std::same_as<mdp::StepResult>;
  { cenv.legal_actions(s) } -> std::convertible_to<std::span<const Action>>;
};

struct EnvironmentMctsOptions {
  double gamma = 1.0;                  // discount of the returns
  double uct_c = std::numbers::sqrt2;  // exploration constant, in units of the returns
  int iterations = 1000;               // the budget, unless time_budget_seconds > 0
  double time_budget_seconds = 0.0;    // > 0: iterate until this much wall time has passed
  int max_depth = 100;                 // steps below the root (tree and rollout together)
  int max_nodes = 1 << 22;             // the search stops early once the tree is this large
};

struct EnvironmentMctsAction {
  Action action = -1;
  int visits = 0;
  double q = 0.0;  // mean discounted return after taking the action at the root
};

struct EnvironmentMctsResult {
  Action best_action = -1;  // most visits (ties: higher Q)
  int iterations = 0;
  int tree_nodes = 0;
  std::vector<EnvironmentMctsAction> actions;  // the root's actions
};

template <SimulatorEnvironment Env>
class EnvironmentMcts {
 public:
  explicit EnvironmentMcts(EnvironmentMctsOptions options = {}) : options_(options) {
    auto fail = [](const char* name, double value, const char* allowed) {
      throw InvalidOption(
          fmt::format("EnvironmentMctsOptions::{} = {}: allowed {}", name, value, allowed));
    };
    if (!(options.gamma >= 0.0 && options.gamma <= 1.0)) fail("gamma", options.gamma, "0 .. 1");
    if (!(options.uct_c >= 0.0) || !std::isfinite(options.uct_c))
      fail("uct_c", options.uct_c, ">= 0");
    if (options.iterations < 1) fail("iterations", options.iterations, ">= 1");
    if (!(options.time_budget_seconds >= 0.0)) {
      fail("time_budget_seconds", options.time_budget_seconds, ">= 0 (0: use iterations)");
    }
    if (options.max_depth < 1) fail("max_depth", options.max_depth, ">= 1");
    if (options.max_nodes < 2) fail("max_nodes", options.max_nodes, ">= 2");
  }

  // Plans from `state`, the current state of `env` (which is copied, never stepped).
  EnvironmentMctsResult search(const Env& env, State state, Rng& rng) {
    nodes_.clear();
    edges_.clear();
    StateNode start;
    start.state = state;
    nodes_.push_back(start);
    int done = 0;
    auto room = [&] {
      return static_cast<int>(nodes_.size() + edges_.size()) < options_.max_nodes;
    };
    if (options_.time_budget_seconds > 0.0) {
      const Deadline deadline(options_.time_budget_seconds);  // the only clock read here
      while (room() && !deadline.expired()) {
        for (int k = 0; k < 16 && room(); ++k, ++done) iterate(env, rng);
      }
    } else {
      for (; done < options_.iterations && room(); ++done) iterate(env, rng);
    }
    EnvironmentMctsResult result;
    result.iterations = done;
    result.tree_nodes = static_cast<int>(nodes_.size());
    const StateNode& root = nodes_[0];
    for (int e = root.first_edge; e >= 0 && e < root.first_edge + root.num_edges; ++e) {
      const Edge& edge = edges_[static_cast<std::size_t>(e)];
      result.actions.push_back(
          {edge.action, edge.visits, edge.visits ? edge.value_sum / edge.visits : 0.0});
    }
    int best = -1;
    for (std::size_t i = 0; i < result.actions.size(); ++i) {
      const auto& a = result.actions[i];
      if (a.visits == 0) continue;
      if (best < 0 || a.visits > result.actions[static_cast<std::size_t>(best)].visits ||
          (a.visits == result.actions[static_cast<std::size_t>(best)].visits &&
           a.q > result.actions[static_cast<std::size_t>(best)].q)) {
        best = static_cast<int>(i);
      }
    }
    if (best >= 0) result.best_action = result.actions[static_cast<std::size_t>(best)].action;
    return result;
  }

 private:
  struct Outcome {
    State next;
    int node;  // the tree node of `next` under this edge
  };
  struct Edge {
    Action action = -1;
    int visits = 0;
    double value_sum = 0.0;
    std::vector<Outcome> outcomes;  // the next states sampled so far
  };
  struct StateNode {
    State state = -1;
    bool terminal = false;  // the episode ended on reaching it (terminated or truncated)
    int visits = 0;
    int first_edge = -1;
    int num_edges = 0;
    int num_tried = 0;  // edges [first_edge, first_edge + num_tried) have been tried
  };
  struct Step {
    int node;  // where the action was taken
    int edge;
    double reward;
  };

  void iterate(const Env& root_env, Rng& rng) {
    Env sim = root_env;
    int node = 0;
    int depth = 0;
    path_.clear();
    double tail = 0.0;  // the return after the last step of the path
    while (true) {
      if (nodes_[static_cast<std::size_t>(node)].terminal) break;
      if (depth >= options_.max_depth) break;
      if (nodes_[static_cast<std::size_t>(node)].first_edge < 0) create_edges(sim, node);
      StateNode& n = nodes_[static_cast<std::size_t>(node)];
      if (n.num_edges == 0) break;
      int e = -1;
      bool expanding = false;
      if (n.num_tried < n.num_edges) {
        // 2. Expansion: an untried action, chosen at random.
        const int slot = n.first_edge + n.num_tried;
        const int pick = slot + rl::uniform_int(rng, n.num_edges - n.num_tried);
        std::swap(edges_[static_cast<std::size_t>(slot)], edges_[static_cast<std::size_t>(pick)]);
        n.num_tried += 1;
        e = slot;
        expanding = true;
      } else {
        // 1. Selection by UCT.
        e = select(node);
      }
      const mdp::StepResult r = sim.step(edges_[static_cast<std::size_t>(e)].action, rng);
      path_.push_back({node, e, r.reward});
      ++depth;
      const auto [child, is_new] = outcome_node(e, r);
      node = child;
      if (is_new || expanding) {
        // 3. Simulation from the new state.
        if (!nodes_[static_cast<std::size_t>(node)].terminal)
          tail = rollout(sim, r.next, depth, rng);
        break;
      }
    }
    // 4. Backup of the discounted returns, from the leaf up: G = r + γ G on every edge.
    double g = tail;
    nodes_[static_cast<std::size_t>(node)].visits += 1;
    for (std::size_t k = path_.size(); k-- > 0;) {
      g = path_[k].reward + options_.gamma * g;
      Edge& edge = edges_[static_cast<std::size_t>(path_[k].edge)];
      edge.visits += 1;
      edge.value_sum += g;
      nodes_[static_cast<std::size_t>(path_[k].node)].visits += 1;
    }
  }

  int select(int node) const {
    const StateNode& n = nodes_[static_cast<std::size_t>(node)];
    int best = -1;
    double best_score = -std::numeric_limits<double>::infinity();
    for (int e = n.first_edge; e < n.first_edge + n.num_edges; ++e) {
      const Edge& edge = edges_[static_cast<std::size_t>(e)];
      const double score = uct_score(edge.value_sum, edge.visits, n.visits, options_.uct_c);
      if (score > best_score) {
        best_score = score;
        best = e;
      }
    }
    return best;
  }

  void create_edges(const Env& env, int node) {
    const std::span<const Action> legal =
        env.legal_actions(nodes_[static_cast<std::size_t>(node)].state);
    StateNode& n = nodes_[static_cast<std::size_t>(node)];
    n.first_edge = static_cast<int>(edges_.size());
    n.num_edges = static_cast<int>(legal.size());
    for (Action a : legal) {
      Edge edge;
      edge.action = a;
      edges_.push_back(std::move(edge));
    }
  }

  // The node of the outcome `r` of edge e, created when this next state is new.
  std::pair<int, bool> outcome_node(int e, const mdp::StepResult& r) {
    for (const Outcome& o : edges_[static_cast<std::size_t>(e)].outcomes) {
      if (o.next == r.next) return {o.node, false};
    }
    const int child = static_cast<int>(nodes_.size());
    StateNode next;
    next.state = r.next;
    next.terminal = r.terminated || r.truncated;
    nodes_.push_back(next);
    edges_[static_cast<std::size_t>(e)].outcomes.push_back({r.next, child});
    return {child, true};
  }

  double rollout(Env& sim, State s, int depth, Rng& rng) const {
    double g = 0.0;
    double discount = 1.0;
    for (; depth < options_.max_depth; ++depth) {
      const std::span<const Action> legal = sim.legal_actions(s);
      if (legal.empty()) break;
      Action a = -1;
      if constexpr (requires { sim.rollout_action(s, rng); }) {
        a = sim.rollout_action(s, rng);  // the simulator's own rollout policy
      } else {
        a = legal[static_cast<std::size_t>(rl::uniform_int(rng, static_cast<int>(legal.size())))];
      }
      const mdp::StepResult r = sim.step(a, rng);
      g += discount * r.reward;
      discount *= options_.gamma;
      if (r.terminated || r.truncated) break;
      s = r.next;
    }
    return g;
  }

  EnvironmentMctsOptions options_;
  std::vector<StateNode> nodes_;
  std::vector<Edge> edges_;
  std::vector<Step> path_;
};

}  // namespace rl::planning
