// The Bayes filter over the hidden state (Kaelbling, Littman & Cassandra 1998, eq. for SE(b,a,o)):
//
//   b′(s′) = Z(o|s′,a) Σ_s T(s′|s,a) b(s) / P(o|b,a),
//   P(o|b,a) = Σ_s′ Z(o|s′,a) Σ_s T(s′|s,a) b(s).
//
// After tiger's two consistent listens from b = (½, ½): b′(left) = 0.85² / (0.85² + 0.15²).
#pragma once

#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "core/rng.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

// An observation that the belief gives probability 0 after the action: P(o|b,a) = 0. The message
// names the action and the observation.
class ImpossibleObservation : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct BeliefUpdate {
  Belief belief;             // b′ = SE(b, a, o)
  double probability = 0.0;  // the normaliser P(o|b,a)
};

// b′ and P(o|b,a). Throws ImpossibleObservation when P(o|b,a) = 0 (never returns NaNs), and
// rl::InvalidModel for a belief of the wrong size, with a negative entry or not summing to 1.
BeliefUpdate update_belief(const FinitePomdp& pomdp, const Belief& b, Action a, Observation o);

// The predicted state distribution Σ_s T(s′|s,a) b(s) (before the observation).
Eigen::VectorXd predict_belief(const FinitePomdp& pomdp, const Belief& b, Action a);
// P(o|b,a) for every o: a vector of O entries summing to 1.
Eigen::VectorXd observation_probabilities(const FinitePomdp& pomdp, const Belief& b, Action a);

// Throws rl::InvalidModel unless b has num_states() entries, each finite and ≥ 0, summing to 1
// within 1e-9. `what` names it in the message ("the initial belief").
void check_belief(const FinitePomdp& pomdp, const Belief& b, const std::string& what = "belief");

// A state drawn from b, an observation from Z(·|s′,a): the pieces of simulating the POMDP.
State sample_state(const Belief& b, Rng& rng);
State sample_next_state(const FinitePomdp& pomdp, State s, Action a, Rng& rng);
Observation sample_observation(const FinitePomdp& pomdp, Action a, State next, Rng& rng);

}  // namespace rl::pomdp
