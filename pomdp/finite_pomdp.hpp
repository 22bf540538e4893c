// A finite partially observable MDP (Kaelbling, Littman & Cassandra 1998, "Planning and acting in
// partially observable stochastic domains"): the agent does not see the state s, only an
// observation o drawn after each step.
//
//   T(s′|s,a)   transition(a)(s, s′)     the state moves as in an MDP
//   Z(o|s′,a)   observation(a)(s′, o)    then an observation of the state it moved to
//   R(s,a)      reward(s, a)             the expected reward of doing a in s
//   γ, b₀       gamma(), initial_belief()
//
// Every action is legal in every state (the POMDP convention; a problem that must forbid one
// gives it a large cost). The matrices are dense: the toolkit's POMDPs have at most a few hundred
// states, and the belief update b′ ∝ Z ∘ (Tᵀ b) is then two dense products.
//
// Built only through PomdpBuilder::build(), which validates the model and throws rl::InvalidModel
// whose message names the state, action and observation and the offending number.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"

namespace rl::pomdp {

using Observation = int;
using Belief = Eigen::VectorXd;  // b(s) ≥ 0, summing to 1

class FinitePomdp {
 public:
  const std::string& name() const { return name_; }
  int num_states() const { return static_cast<int>(rewards_.rows()); }
  int num_actions() const { return static_cast<int>(rewards_.cols()); }
  int num_observations() const { return num_observations_; }
  double gamma() const { return gamma_; }

  // T(·|·,a) as an S×S matrix: row s, column s′; each row sums to 1.
  const Eigen::MatrixXd& transition(Action a) const { return transitions_[check_action(a)]; }
  double transition(State s, Action a, State next) const { return transition(a)(s, next); }
  // Z(·|·,a) as an S×O matrix: row s′ (the state moved to), column o; each row sums to 1.
  const Eigen::MatrixXd& observation(Action a) const { return observations_[check_action(a)]; }
  double observation(Action a, State next, Observation o) const { return observation(a)(next, o); }
  // R(s,a) as an S×A matrix.
  const Eigen::MatrixXd& rewards() const { return rewards_; }
  double reward(State s, Action a) const { return rewards_(s, a); }
  const Belief& initial_belief() const { return initial_belief_; }

  const std::string& state_name(State s) const;
  const std::string& action_name(Action a) const;
  const std::string& observation_name(Observation o) const;
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& action_names() const { return action_names_; }
  const std::vector<std::string>& observation_names() const { return observation_names_; }
  // The action named `name`, if any.
  std::optional<Action> find_action(const std::string& name) const;
  std::optional<Observation> find_observation(const std::string& name) const;

  // The fully observable MDP underneath: the same states, actions, T, R(s,a) and γ, start
  // distribution b₀, no terminal states. QMDP and the most-likely-state heuristic plan on it.
  mdp::FiniteMdp underlying_mdp() const;

 private:
  friend class PomdpBuilder;
  FinitePomdp() = default;
  int check_action(Action a) const;  // throws std::out_of_range

  std::string name_;
  int num_observations_ = 0;
  double gamma_ = 0.95;
  std::vector<Eigen::MatrixXd> transitions_;   // A matrices S×S
  std::vector<Eigen::MatrixXd> observations_;  // A matrices S×O
  Eigen::MatrixXd rewards_;                    // S×A
  Belief initial_belief_;
  std::vector<std::string> state_names_;
  std::vector<std::string> action_names_;
  std::vector<std::string> observation_names_;
};

// Collects the model entry by entry, then validates it.
//
//   PomdpBuilder b(2, 3, 2);                    // 2 states, 3 actions, 2 observations
//   b.set_transition(s, a, next, 0.5);          // T(next|s,a) = 0.5
//   b.set_observation(a, next, o, 0.85);        // Z(o|next,a) = 0.85
//   b.set_reward(s, a, -1.0);                   // R(s,a) = −1
//   b.set_gamma(0.95).set_initial_belief({0.5, 0.5});
//   FinitePomdp pomdp = b.build();              // throws rl::InvalidModel on any error
//
// Unset entries are 0; the initial belief defaults to uniform. Names default to "s0", "a0", "o0".
class PomdpBuilder {
 public:
  PomdpBuilder(int num_states, int num_actions, int num_observations);  // each ≥ 1

  PomdpBuilder& set_name(std::string name);
  PomdpBuilder& set_gamma(double gamma);  // in [0, 1]
  PomdpBuilder& set_transition(State s, Action a, State next, double probability);
  PomdpBuilder& add_transition(State s, Action a, State next, double probability);  // adds to it
  PomdpBuilder& set_observation(Action a, State next, Observation o, double probability);
  PomdpBuilder& set_reward(State s, Action a, double reward);
  PomdpBuilder& add_reward(State s, Action a, double reward);
  PomdpBuilder& set_initial_belief(std::vector<double> belief);
  PomdpBuilder& set_state_name(State s, std::string name);
  PomdpBuilder& set_action_name(Action a, std::string name);
  PomdpBuilder& set_observation_name(Observation o, std::string name);

  int num_states() const { return static_cast<int>(rewards_.rows()); }
  int num_actions() const { return static_cast<int>(rewards_.cols()); }
  int num_observations() const { return num_observations_; }

  // Validates: probabilities finite and ≥ 0, each T(·|s,a) and Z(·|s′,a) summing to 1 within
  // 1e-9, finite rewards, γ in [0, 1], an initial belief of S entries ≥ 0 summing to 1. The
  // message names the offending entry, e.g.
  //   "tiger: T(·|s=tiger-left, a=listen) sums to 0.9, not 1".
  FinitePomdp build() const;

 private:
  void check_state(State s, const char* what) const;
  void check_action(Action a) const;
  void check_observation(Observation o) const;

  std::string name_ = "pomdp";
  int num_observations_;
  double gamma_ = 0.95;
  std::vector<Eigen::MatrixXd> transitions_;
  std::vector<Eigen::MatrixXd> observations_;
  Eigen::MatrixXd rewards_;
  std::vector<double> initial_belief_;
  std::vector<std::string> state_names_;
  std::vector<std::string> action_names_;
  std::vector<std::string> observation_names_;
};

}  // namespace rl::pomdp
