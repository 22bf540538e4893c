// The student's first-visit returns as first-visit MC prediction with sample averages
// (Sutton & Barto §5.1): V(s) is the mean of the returns that follow the first visit of s in
// each episode. Nothing to edit here.
#pragma once

#include <vector>

#include "exercises/08-first-visit-mc/first_visit_mc.hpp"
#include "mdp/trajectory.hpp"

namespace rl::exercises {

class StudentFirstVisitMc {
 public:
  explicit StudentFirstVisitMc(int num_states)
      : v_(static_cast<std::size_t>(num_states), 0.0),
        n_(static_cast<std::size_t>(num_states), 0) {}

  // One episode: V(s) ← V(s) + (1/N(s)) [ G − V(s) ] for each first-visit return. A truncated
  // episode has no complete returns and is dropped, as tabular::McPrediction does.
  void learn(const mdp::Episode& episode, double gamma) {
    if (!episode.terminated) return;
    for (const FirstVisitReturn& r : first_visit_returns(episode.states, episode.rewards, gamma)) {
      const std::size_t s = static_cast<std::size_t>(r.state);
      ++n_[s];
      v_[s] += (r.g - v_[s]) / n_[s];
    }
  }

  const std::vector<double>& v() const { return v_; }
  int count(State s) const { return n_[static_cast<std::size_t>(s)]; }

 private:
  std::vector<double> v_;
  std::vector<int> n_;
};

}  // namespace rl::exercises
