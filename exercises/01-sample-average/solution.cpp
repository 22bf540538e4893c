// Exercise 01, solved the way the toolkit does it: rl::bandits::EpsilonGreedy
// (bandits/epsilon_greedy.cpp) for the update and the selection, rl::bandits::ArgmaxTies
// (bandits/agent.hpp) for the ties.
#include "bandits/agent.hpp"
#include "exercises/01-sample-average/sample_average.hpp"

namespace rl::exercises {

double sample_average_update(double q, double reward, int n) {
  return q + (reward - q) / n;  // eq. 2.3
}

int epsilon_greedy(const std::vector<double>& q, double epsilon, Rng& rng) {
  if (uniform01(rng) < epsilon) return uniform_int(rng, static_cast<int>(q.size()));
  return bandits::argmax_random_tie(q, rng);
}

}  // namespace rl::exercises
