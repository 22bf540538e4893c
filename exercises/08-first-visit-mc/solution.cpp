// Exercise 08, solved the way the toolkit does it: rl::mdp::discounted_returns and
// rl::mdp::first_visit_mask (mdp/trajectory.hpp), as rl::tabular::McPrediction
// (tabular/mc_prediction.cpp) uses them.
#include "exercises/08-first-visit-mc/first_visit_mc.hpp"
#include "mdp/trajectory.hpp"

namespace rl::exercises {

std::vector<FirstVisitReturn> first_visit_returns(const std::vector<State>& states,
                                                  const std::vector<double>& rewards,
                                                  double gamma) {
  const std::vector<double> g = mdp::discounted_returns(rewards, gamma);  // G_t, backwards
  const std::vector<bool> first = mdp::first_visit_mask(states);
  std::vector<FirstVisitReturn> out;
  for (std::size_t t = 0; t < states.size(); ++t) {
    if (first[t]) out.push_back({.state = states[t], .g = g[t]});
  }
  return out;
}

}  // namespace rl::exercises
