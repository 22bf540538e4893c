// The student's update as a REINFORCE agent on the short corridor (S&B Example 13.1): it acts
// from π = softmax(θ) (one rl::uniform01 draw a step, by inversion of the CDF, as the toolkit's
// LinearSoftmaxReinforce), records the episode and hands it to reinforce_corridor_update.
// Nothing to edit here.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "deep/reinforce.hpp"
#include "deep/short_corridor.hpp"
#include "exercises/19-reinforce/reinforce.hpp"

namespace rl::exercises {

struct CorridorEpisode {
  double total_reward = 0.0;  // undiscounted, −(its length)
  int length = 0;
  bool truncated = false;  // cut at max_steps (a near-deterministic policy)
};

class StudentCorridorReinforce {
 public:
  // θ from the toolkit's short_corridor_initial_theta(p_right): π(right) = p_right.
  StudentCorridorReinforce(double alpha, double p_right, int max_steps = 1000)
      : alpha_(alpha), max_steps_(max_steps), theta_(deep::short_corridor_initial_theta(p_right)) {}

  // π(right) = softmax(θ)_right.
  double p_right() const {
    const double m = std::max(theta_[0], theta_[1]);
    const double right = std::exp(theta_[0] - m), left = std::exp(theta_[1] - m);
    return right / (right + left);
  }

  CorridorEpisode run_episode(deep::ShortCorridor& env, Rng& rng) {
    actions_.clear();
    rewards_.clear();
    CorridorEpisode e;
    env.reset(rng);
    for (;;) {
      const Action a =
          uniform01(rng) < p_right() ? deep::ShortCorridor::kRight : deep::ShortCorridor::kLeft;
      const mdp::StepResult r = env.step(a, rng);
      actions_.push_back(a);
      rewards_.push_back(r.reward);
      e.total_reward += r.reward;
      if (r.terminated) break;
      if (static_cast<int>(actions_.size()) == max_steps_) {
        e.truncated = true;
        break;
      }
    }
    e.length = static_cast<int>(actions_.size());
    reinforce_corridor_update(theta_, actions_, rewards_, alpha_, 1.0);  // γ = 1, as the book
    if (theta_.size() != 2) {
      throw std::length_error(
          fmt::format("reinforce_corridor_update left θ with {} entries, not 2", theta_.size()));
    }
    return e;
  }

  const std::vector<double>& theta() const { return theta_; }

 private:
  double alpha_;
  int max_steps_;
  std::vector<double> theta_;
  std::vector<int> actions_;
  std::vector<double> rewards_;
};

}  // namespace rl::exercises
