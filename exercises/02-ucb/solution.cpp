// Exercise 02, solved the way the toolkit does it: rl::bandits::Ucb (bandits/ucb.hpp, Ucb::bound
// and bandits/ucb.cpp, Ucb::select), with ties broken by rl::bandits::ArgmaxTies
// (bandits/agent.hpp).
#include <cmath>
#include <limits>

#include "bandits/agent.hpp"
#include "exercises/02-ucb/ucb.hpp"

namespace rl::exercises {

double ucb_bound(double q, int n, int t, double c) {
  if (n == 0) return std::numeric_limits<double>::infinity();      // untried: maximizing
  return q + c * std::sqrt(std::log(static_cast<double>(t)) / n);  // eq. 2.10
}

int ucb_select(const std::vector<double>& q, const std::vector<int>& n, int t, double c, Rng& rng) {
  bandits::ArgmaxTies best;
  for (int a = 0; a < static_cast<int>(q.size()); ++a) {
    const auto i = static_cast<std::size_t>(a);
    best.offer(a, ucb_bound(q[i], n[i], t, c), rng);
  }
  return best.arm();
}

}  // namespace rl::exercises
