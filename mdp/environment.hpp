// Environments: the agent-environment interface (Sutton & Barto §3.1).
//
// Algorithms that only sample (Monte Carlo, TD, bandits, MCTS) talk to an Environment. Concrete
// environments are `final`, so a loop templated on the concrete type makes no virtual call per
// step; the abstract interface is for code that must hold any environment.
#pragma once

#include <span>
#include <string>

#include "core/types.hpp"

namespace rl::mdp {

struct StepResult {
  State next;
  double reward;
  bool terminated;  // reached a terminal state: v(next) = 0
  bool truncated;   // stopped by a time limit: next is not terminal, bootstrapping is still right
};

// One step of experience (s, a, r, s'), as learners receive it.
struct Transition {
  State state;
  Action action;
  double reward;
  State next;
  bool terminated;
  bool truncated;
};

class Environment {
 public:
  virtual ~Environment() = default;
  virtual State reset(Rng& rng) = 0;
  virtual StepResult step(Action action, Rng& rng) = 0;
  virtual std::span<const Action> legal_actions(State s) const = 0;
  virtual int num_states() const = 0;
  virtual int num_actions() const = 0;
  virtual std::string name() const = 0;
  virtual std::string state_name(State s) const;    // default: "s<index>"
  virtual std::string action_name(Action a) const;  // default: "a<index>"
};

}  // namespace rl::mdp
