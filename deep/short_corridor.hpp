// The short corridor with switched actions (Sutton & Barto, 2nd ed., Example 13.1, p. 323).
//
//     start                          goal
//   [  0  ] ⇄ [  1  ] ⇄ [  2  ] → [  G  ]
//             switched
//
// Three non-terminal states and the goal G (state 3, terminal). Every step gives reward −1. In
// states 0 and 2 `right` moves right and `left` moves left (left in state 0 bumps into the wall
// and stays); in state 1 the two actions are reversed (right goes to 0, left goes to 2).
//
// All states look alike to the agent: the features are x(s, right) = [1, 0]ᵀ and
// x(s, left) = [0, 1]ᵀ in every state, so a policy can only choose one probability p = π(right)
// for all states. A deterministic policy never reaches the goal (always right loops 0 ⇄ 1, always
// left stays in 0), so the best policy is stochastic, which is the point of the example.
//
// The value of the start state for a given p, from the three Bellman equations (γ = 1):
//   v0 = −1 + p v1 + (1 − p) v0
//   v1 = −1 + p v0 + (1 − p) v2          (state 1: right goes to 0, left to 2)
//   v2 = −1 + p·0  + (1 − p) v1
// Solved by hand: v2 = −3/p, v1 = −(3 − p)/(p(1 − p)), and
//   v0(p) = (2p − 4) / (p (1 − p)),       0 < p < 1
// whose maximum, from dv0/dp ∝ 2p² − 8p + 4 = 0, is at p* = 2 − √2 ≈ 0.5858 with
// v0(p*) = −(6 + 4√2) ≈ −11.657 (the book: "about −11.6").
//
// ShortCorridor is an rl::mdp::Environment (reset/step with a State index), so the tabular code
// can run on it too. It is `final`: a loop on the concrete type makes no virtual call per step.
#pragma once

#include <array>
#include <span>
#include <string>

#include "mdp/environment.hpp"

namespace rl::deep {

class ShortCorridor final : public rl::mdp::Environment {
 public:
  // Actions, numbered so that x(s, a) is the unit vector e_a: θ = [θ_right, θ_left].
  static constexpr Action kRight = 0;
  static constexpr Action kLeft = 1;
  static constexpr State kStart = 0;
  static constexpr State kGoal = 3;  // terminal
  static constexpr int kNumStates = 4;
  static constexpr int kNumActions = 2;

  State reset(Rng& rng) override;  // always state 0; draws nothing from rng
  // Moves as described above; reward −1; terminated on reaching the goal. Throws
  // std::out_of_range for an action other than 0 or 1 and std::logic_error if the episode is over
  // (or reset() was never called).
  rl::mdp::StepResult step(Action action, Rng& rng) override;
  std::span<const Action> legal_actions(State s) const override;  // {right, left} everywhere
  int num_states() const override { return kNumStates; }
  int num_actions() const override { return kNumActions; }
  std::string name() const override { return "ShortCorridor"; }
  std::string state_name(State s) const override;    // "0", "1 (switched)", "2", "G"
  std::string action_name(Action a) const override;  // "right", "left"

  State state() const { return state_; }
  // The next state for (s, a) without stepping (the deterministic dynamics above).
  static State next_state(State s, Action a);

 private:
  State state_ = kGoal;  // no episode before reset()
  static constexpr std::array<Action, 2> kActions = {kRight, kLeft};
};

// v0(p) = (2p − 4) / (p(1 − p)), the exact value of the start state under π(right) = p.
// Throws rl::InvalidOption unless 0 < p < 1 (at p = 0 or 1 the goal is never reached: v = −∞).
double short_corridor_start_value(double p);

// The three values (v0, v1, v2) under π(right) = p, from the hand solution above.
std::array<double, 3> short_corridor_values(double p);

// argmax_p v0(p), found numerically: bisection on the sign of dv0/dp (the quotient rule on the
// closed form) over (0, 1) to machine precision. Equals 2 − √2 (the tests check it).
double short_corridor_optimal_probability();

}  // namespace rl::deep
