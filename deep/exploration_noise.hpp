// Exploration noise for deterministic continuous-action policies (DDPG, TD3): the behaviour
// action is μ(s) plus noise, scaled by the agent to the action range and clipped to the bounds.
//
//   - Gaussian: n ~ N(0, σ² I), independent at every step (TD3, Fujimoto et al. 2018 §6; Spinning
//     Up's DDPG and TD3);
//   - Ornstein–Uhlenbeck (Uhlenbeck & Ornstein 1930; Lillicrap et al. 2016 §7): temporally
//     correlated noise, the Euler–Maruyama step of dx = θ(μ − x)dt + σ dW,
//       x ← x + θ (μ − x) dt + σ √dt ε,     ε ~ N(0, I),
//     reset to x0 at the start of every episode. It reverts to μ at rate θ,
//       E[x_k] = μ + (1 − θ dt)^k (x_0 − μ),
//     and its stationary variance is σ²/(2θ) (continuous time; the discrete recursion gives
//     σ²/(θ (2 − θ dt)), within θ dt/2 of it, 0.08% with the defaults).
//
// The draws are standard_normal (deep/policy_heads.hpp), component by component: a seed gives the
// same noise everywhere. sample() writes into a member vector: no allocation per step.
#pragma once

#include <Eigen/Core>

#include "core/types.hpp"

namespace rl::deep {

using rl::Rng;

class GaussianNoise {
 public:
  // size ≥ 1, sigma ≥ 0 and finite (rl::InvalidOption otherwise).
  GaussianNoise(int size, double sigma);
  const Eigen::VectorXd& sample(Rng& rng);  // σ ε, a reference valid until the next sample()
  void reset() {}                           // nothing to forget: the draws are independent
  double sigma() const { return sigma_; }
  int size() const { return static_cast<int>(value_.size()); }

 private:
  double sigma_;
  Eigen::VectorXd value_;
};

// The defaults are those of Lillicrap et al. 2016 (θ = 0.15, σ = 0.2) with OpenAI Baselines'
// dt = 0.01.
struct OrnsteinUhlenbeckOptions {
  double theta = 0.15;  // θ, rate of mean reversion, > 0
  double sigma = 0.2;   // σ, ≥ 0
  double dt = 0.01;     // > 0, with θ dt ≤ 1 (else the step overshoots μ)
  double mu = 0.0;      // μ, the long-run mean (finite)
  double x0 = 0.0;      // the state after reset() (finite)
};

class OrnsteinUhlenbeckNoise {
 public:
  // size ≥ 1 and the options above (rl::InvalidOption naming the option otherwise). Starts at x0.
  OrnsteinUhlenbeckNoise(int size, const OrnsteinUhlenbeckOptions& options = {});
  // One step x ← x + θ(μ − x)dt + σ√dt ε; returns x (a reference to the state).
  const Eigen::VectorXd& sample(Rng& rng);
  void reset();  // x ← x0 (at the start of every episode)
  const Eigen::VectorXd& state() const { return x_; }
  const OrnsteinUhlenbeckOptions& options() const { return options_; }
  int size() const { return static_cast<int>(x_.size()); }
  // σ²/(2θ), the continuous-time stationary variance.
  double stationary_variance() const;

 private:
  OrnsteinUhlenbeckOptions options_;
  Eigen::VectorXd x_;
};

}  // namespace rl::deep
