// Episodic semi-gradient SARSA with linear tile-coding features (Sutton & Barto §10.1, eq. 10.1):
//
//   w ← w + α [ R + γ q̂(S′,A′,w) − q̂(S,A,w) ] ∇q̂(S,A,w)        (R alone if S′ is terminal)
//
// with q̂(s,a,w) = wᵀx(s,a) = Σ_{i active in s} w[i, a]: x(s,a) has a 1 for each of the n active
// tiles of s (one per tiling) in the block of action a, so ∇q̂ = x(s,a) and the update adds the
// same step to the n active weights. As in the book (and Sutton's tiles3 examples) the step size
// is given for the whole feature vector and divided among the tilings: each active weight moves
// by (α/n)·δ, so one update moves q̂(S,A) by α·δ (Fig 10.2 uses α ∈ {0.1, 0.2, 0.5} with 8
// tilings, i.e. 0.1/8 … per weight).
//
// Behaviour: ε-greedy on q̂ with ties broken at random. The book's Mountain Car runs use ε = 0:
// the zero initial values are optimistic (every true value is negative), which explores.
// Truncation (the time limit) is not termination: the target bootstraps from q̂(S′,A′).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <span>
#include <vector>

#include "deep/control_environment.hpp"
#include "deep/tile_coding.hpp"

namespace rl::deep {

struct SemiGradientSarsaOptions {
  double alpha = 0.5;          // step size of q̂ per update, in (0, 1]; α/num_tilings per weight
  double gamma = 1.0;          // discount, in [0, 1]
  double epsilon = 0.0;        // exploration of act(), in [0, 1]
  double initial_value = 0.0;  // q̂(s,a) before learning (finite): weights = initial/num_tilings
};

// What one update did (for tests, --trace and debuggers).
struct SemiGradientUpdate {
  int action = -1;         // A
  int next_action = -1;    // A′ (−1 if S′ is terminal)
  double old_value = 0.0;  // q̂(S,A,w) before the update
  double reward = 0.0;     // R
  double discount = 0.0;   // γ, or 0 if S′ is terminal
  double bootstrap = 0.0;  // q̂(S′,A′,w), or 0 if S′ is terminal
  double target = 0.0;     // R + γ q̂(S′,A′,w)
  double td_error = 0.0;   // δ = target − old_value
  double step = 0.0;       // α/n, added times δ to each active weight
  double new_value = 0.0;  // q̂(S,A,w) after the update (= old_value + α δ when tiles are distinct)
  bool terminal = false;
};

class SemiGradientSarsa {
 public:
  SemiGradientSarsa(TileCoder coder, int num_actions, SemiGradientSarsaOptions options = {});

  // q̂(s,a,w) and max_a q̂(s,a,w) for an observation s (no allocation).
  double value(std::span<const double> s, int a) const;
  double max_value(std::span<const double> s) const;
  // ε-greedy with respect to q̂, ties broken at random.
  int act(std::span<const double> s, Rng& rng) const;
  int greedy_action(std::span<const double> s, Rng& rng) const;  // ε = 0, ties at random

  // One update of w by eq. 10.1 for (S, A, R, S′, A′); if terminated, S′ and A′ are ignored.
  SemiGradientUpdate update(std::span<const double> s, int a, double reward,
                            std::span<const double> next, int next_action, bool terminated);

  // The weights: one row per tile feature, one column per action.
  const Eigen::MatrixXd& weights() const { return w_; }
  Eigen::MatrixXd& mutable_weights() { return w_; }
  const TileCoder& coder() const { return coder_; }
  int num_actions() const { return static_cast<int>(w_.cols()); }
  const SemiGradientSarsaOptions& options() const { return options_; }
  void set_epsilon(double epsilon);  // in [0, 1]

 private:
  using Tiles = std::array<int, TileCoder::kMaxTilings>;
  double value_of(const Tiles& tiles, int a) const;
  void tiles_of(std::span<const double> s, Tiles& tiles) const;

  TileCoder coder_;
  SemiGradientSarsaOptions options_;
  Eigen::MatrixXd w_;
};

// The result of one episode.
struct SarsaEpisode {
  int steps = 0;
  double total_reward = 0.0;
  bool terminated = false;  // reached the goal (false: truncated by the time limit)
};

// Runs one episode of semi-gradient SARSA (S&B's box on p. 244): reset, A from ε-greedy, then
// step, choose A′ at S′, update, until terminated or truncated. `observer`, if given, sees every
// update. Allocates only the copy of S (once per episode).
SarsaEpisode run_sarsa_episode(ControlEnvironment& env, SemiGradientSarsa& agent, Rng& rng,
                               const std::function<void(const SemiGradientUpdate&)>& observer = {});

}  // namespace rl::deep
