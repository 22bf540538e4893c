// Control environments: continuous observations, discrete (and optionally continuous) actions.
//
// The classic control problems of Gymnasium (CartPole-v1, MountainCar-v0, Acrobot-v1,
// Pendulum-v1) with their exact dynamics and constants (Gymnasium's classic_control sources). They
// are the continuous-state counterpart of rl::mdp::Environment: the agent sees an observation
// vector instead of a state index, so it needs a function approximator (tile coding, an MLP).
//
// Use:
//
//   rl::deep::CartPole env;                        // options validated in the constructor
//   rl::Rng rng = rl::make_rng(seed);
//   std::span<const double> obs = env.reset(rng);  // a view of the environment's buffer
//   for (;;) {
//     int a = agent.act(obs, rng);                 // a in [0, env.num_actions())
//     rl::deep::ControlStep s = env.step(a, rng);
//     agent.update(obs_copy, a, s.reward, s.observation, s.terminated);
//     if (s.terminated || s.truncated) break;      // bootstrap through truncation, not termination
//     obs = s.observation;
//   }
//
// No allocation per step: the observation is a std::span into a buffer inside the environment,
// overwritten by the next reset() or step(). Copy it (e.g. into a row of an Eigen matrix with
// as_vector()) if you need it after the next call.
//
// Time limits are part of the environment (Gymnasium puts them in a TimeLimit wrapper): step()
// sets `truncated` on the step that reaches time_limit() steps since reset(). A step can be both
// terminated and truncated; `terminated` is what decides whether to bootstrap.
//
// Concrete environments are `final`, so a loop templated on the concrete type makes no virtual
// call per step; this abstract interface is for code that must hold any environment.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "core/types.hpp"

namespace rl::deep {

using rl::Rng;

// The result of one step.
struct ControlStep {
  std::span<const double> observation;  // s′, valid until the next reset() or step()
  double reward = 0.0;
  bool terminated = false;  // reached a terminal state: v(s′) = 0
  bool truncated = false;   // stopped by the time limit: s′ is not terminal, bootstrap from it
};

// A read-only Eigen view of an observation (no copy): `as_vector(obs).dot(w)`.
inline Eigen::Map<const Eigen::VectorXd> as_vector(std::span<const double> observation) {
  return {observation.data(), static_cast<Eigen::Index>(observation.size())};
}

class ControlEnvironment {
 public:
  virtual ~ControlEnvironment() = default;

  // Starts an episode: draws the start state from rng and returns its observation.
  virtual std::span<const double> reset(Rng& rng) = 0;
  // One step with discrete action `action` in [0, num_actions()). Throws std::out_of_range for a
  // bad action and std::logic_error if called before reset() or after the episode ended.
  virtual ControlStep step(int action, Rng& rng) = 0;
  // One step with a continuous action of action_size() numbers (Pendulum's torque), each clipped
  // to [action_low(i), action_high(i)] as Gymnasium does. Environments without continuous actions
  // (action_size() == 0) throw std::logic_error.
  virtual ControlStep step_continuous(std::span<const double> action, Rng& rng);

  // The current observation (that of the last reset() or step()).
  virtual std::span<const double> observation() const = 0;
  virtual int observation_size() const = 0;
  // Bounds of each observation component (Gymnasium's observation_space); ±infinity when
  // unbounded. Tile coders use them to scale the observation.
  virtual double observation_low(int i) const = 0;
  virtual double observation_high(int i) const = 0;

  virtual int num_actions() const = 0;           // number of discrete actions (≥ 1)
  virtual std::string action_name(int a) const;  // default: "a<index>"
  virtual int action_size() const { return 0; }  // dimension of continuous actions; 0 if none
  virtual double action_low(int i) const;        // bounds of continuous action component i
  virtual double action_high(int i) const;

  virtual int time_limit() const = 0;     // steps after which step() sets truncated
  virtual int elapsed_steps() const = 0;  // steps since the last reset()
  virtual bool episode_over() const = 0;  // true before the first reset() and after an end
  virtual std::string name() const = 0;   // Gymnasium's id, e.g. "CartPole-v1"

  // A picture of the current state, at most 100 columns wide, ending in '\n'. With ascii = true
  // only 7-bit ASCII is used; otherwise Unicode box-drawing and block characters.
  virtual std::string render(bool ascii) const = 0;
};

}  // namespace rl::deep
