// Planning in belief space with Monte Carlo tree search: POMCP in its simplest form (Silver &
// Veness 2010, "Monte-Carlo Planning in Large POMDPs", §3), on the toolkit's Environment MCTS
// (planning/environment_mcts.hpp).
//
// The tree is a tree of histories: a node is the action–observation history h = a₁o₁…a_d o_d
// since the root, and the "state" the Environment MCTS sees at a node is the last observation
// o_d (each action keeps the observations it led to as its children, so a child is h·a·o).
// Each iteration simulates one world:
//   root sampling   on the first step of the iteration, the hidden state s ~ b (the root's
//                   belief), exact here, where POMCP keeps a particle filter;
//   every step      r = R(s,a), s′ ~ T(·|s,a), o ~ Z(·|s′,a), and the simulator moves to s′;
// and the Environment MCTS does the rest (UCT selection, one new node per iteration, a random
// rollout to the depth limit, discounted backup). Root sampling is enough: the worlds that pass
// through the node of history h have their hidden state distributed as the belief after h
// (Silver & Veness's root-sampling lemma), so Q(h,a) estimates the value of a at that belief
// without ever computing it.
//
// The controller acts in the real POMDP: at each step it plans from the current exact belief,
// takes the most visited root action, and updates the belief with update_belief (pomdp/belief.hpp)
// on the real observation. Everything is deterministic under the rng passed in.
//
// The rollouts are uniformly random, so the depth matters: on tiger a random step costs about
// −30 whatever the belief, and below a deep tree the rollouts' noise hides the few points
// between opening after one listen and after two. Depth 3 (listen, listen, open) plays tiger
// well, depth 10 opens too early (measured in tests/pomdp/belief_mcts_test.cpp). Silver & Veness
// use rollouts with domain knowledge for the same reason; BeliefRollout::qmdp is such a rollout
// (the QMDP action on the simulated history's belief, BeliefTracker below), with which the search
// plays tiger well at any depth and asks the priest in heaven and hell.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "mdp/environment.hpp"
#include "planning/environment_mcts.hpp"
#include "pomdp/evaluation.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

// The POMDP's T and Z as sparse cumulative rows, built once, shared by every simulator copy
// (a copy is then three words: no allocation in the search's many copies and steps).
class BeliefSimulatorModel {
 public:
  explicit BeliefSimulatorModel(const FinitePomdp& pomdp);  // copies what it needs

  int num_states() const { return num_states_; }
  int num_actions() const { return num_actions_; }
  int num_observations() const { return num_observations_; }
  double reward(State s, Action a) const {
    return rewards_[static_cast<std::size_t>(s * num_actions_ + a)];
  }
  State sample_next_state(State s, Action a, Rng& rng) const;
  Observation sample_observation(Action a, State next, Rng& rng) const;
  // True when o is seen only in absorbing zero-reward states: the history ends there.
  bool ends_history(Observation o) const { return ends_history_[static_cast<std::size_t>(o)]; }
  std::span<const Action> actions() const { return actions_; }

 private:
  int num_states_;
  int num_actions_;
  int num_observations_;
  std::vector<double> rewards_;  // s·A + a
  // T: the row of (s, a) is [t_begin_[s·A + a], t_begin_[s·A + a + 1]) in t_next_ / t_cdf_.
  std::vector<int> t_begin_;
  std::vector<State> t_next_;
  std::vector<double> t_cdf_;
  // Z: the row of (a, s′) is [z_begin_[a·S + s′], …) in z_obs_ / z_cdf_.
  std::vector<int> z_begin_;
  std::vector<Observation> z_obs_;
  std::vector<double> z_cdf_;
  std::vector<bool> ends_history_;
  std::vector<Action> actions_;  // 0, 1, …, A−1: every action is legal in a POMDP
};

// The states of a belief's support and their cumulative probabilities, for root sampling.
struct BeliefSampler {
  std::vector<State> states;  // b(s) > 0, in increasing order
  std::vector<double> cdf;    // Σ of b over states[0..i]
  Belief belief;              // the belief itself (for a rollout policy that tracks it)
  State sample(Rng& rng) const;
};

// A rollout policy that acts on the belief of the simulated history: the QMDP action
// argmax_a Σ_s b(s) Q_MDP(s,a), with b updated exactly (b′ ∝ Z(o|·,a) ∘ Tᵀb) at every simulated
// step, in the tree and below it. Random rollouts see no value in a question whose answer pays
// only several steps later (heaven and hell: the priest is 2 steps away, heaven 5 more); QMDP
// rollouts walk to the goal once the belief knows it, so the tree sees what the answer is worth.
// The search owns one tracker; every simulator copy of that search shares it (a search is
// single-threaded), so copies stay small and steps allocate nothing.
class BeliefTracker {
 public:
  BeliefTracker(const FinitePomdp& pomdp, Eigen::MatrixXd q_mdp);  // borrows pomdp
  void reset(const Belief& root) { belief_ = root; }
  void update(Action a, Observation o);  // b ← SE(b, a, o), left unchanged if P(o|b,a) = 0
  Action qmdp_action() const;            // argmax_a b·Q(·,a), the first of equals
  const Belief& belief() const { return belief_; }

 private:
  const FinitePomdp* pomdp_;
  Eigen::MatrixXd q_;
  Belief belief_;
  Belief predicted_;
};
BeliefSampler make_belief_sampler(const Belief& b);

// The simulator the Environment MCTS copies and steps: satisfies planning::SimulatorEnvironment.
// Its "state" is the last observation; the hidden state is drawn from the root belief on the
// first step and then follows T. Borrows the model and the root's sampler (both must outlive it).
class BeliefSimulator {
 public:
  BeliefSimulator(const BeliefSimulatorModel& model, const BeliefSampler& root,
                  BeliefTracker* tracker = nullptr);

  // Draws s from the root belief if this is the first step, then r = R(s,a), s′ ~ T, o ~ Z;
  // returns {o, r, terminated = o ends the history, false}.
  mdp::StepResult step(Action a, Rng& rng);
  std::span<const Action> legal_actions(State /*observation*/) const { return model_->actions(); }
  State hidden_state() const { return state_; }  // −1 before the first step
  // With a tracker: the rollout's action is its QMDP action on the simulated history's belief
  // (the Environment MCTS calls this instead of drawing a random action).
  Action rollout_action(State observation, Rng& rng);

 private:
  const BeliefSimulatorModel* model_;
  const BeliefSampler* root_;
  BeliefTracker* tracker_ = nullptr;
  State state_ = -1;
};

static_assert(planning::SimulatorEnvironment<BeliefSimulator>);

// How the simulation step below the tree picks its actions.
enum class BeliefRollout {
  random,  // uniformly random actions (plain POMCP)
  qmdp,    // the QMDP action on the simulated history's belief (BeliefTracker)
};

struct BeliefMctsOptions {
  int iterations = 1000;    // simulations per real step, ≥ 1
  double uct_c = -1.0;      // ≥ 0; negative: max R(s,a) − min R(s,a) (Silver & Veness use the
                            // range of returns)
  int depth = 50;           // steps below the root, tree and rollout together, ≥ 1
  double gamma = -1.0;      // [0, 1]; negative: the POMDP's γ
  int max_nodes = 1 << 20;  // the search stops early once its tree is this large, ≥ 2
  BeliefRollout rollout = BeliefRollout::random;
};

// Throws InvalidOption naming the option and its allowed range.
void validate(const BeliefMctsOptions& options);

class BeliefMctsController {
 public:
  // Borrows `pomdp` (it must outlive the controller). The belief starts at b₀.
  BeliefMctsController(const FinitePomdp& pomdp, BeliefMctsOptions options = {});

  // Searches from belief b; the root's actions with their visits and Q.
  planning::EnvironmentMctsResult plan(const Belief& b, Rng& rng);
  // Plans from the current belief and returns the most visited action.
  Action act(Rng& rng);
  // After acting a and seeing o: b ← SE(b, a, o) (throws ImpossibleObservation if P(o|b,a) = 0).
  void observe(Action a, Observation o);
  void reset() { belief_ = pomdp_->initial_belief(); }
  const Belief& belief() const { return belief_; }
  const BeliefMctsOptions& options() const { return options_; }  // uct_c and γ resolved

 private:
  const FinitePomdp* pomdp_;
  BeliefMctsOptions options_;
  std::shared_ptr<const BeliefSimulatorModel> model_;
  planning::EnvironmentMcts<BeliefSimulator> mcts_;
  BeliefSampler root_;
  std::unique_ptr<BeliefTracker> tracker_;  // with BeliefRollout::qmdp
  Belief belief_;
};

// A BeliefPolicy for evaluate_policy: each call searches from the belief it is given with a
// search of its own, so it may be called from several threads at once. Borrows `pomdp`.
BeliefPolicy belief_mcts_policy(const FinitePomdp& pomdp, BeliefMctsOptions options = {});

}  // namespace rl::pomdp
