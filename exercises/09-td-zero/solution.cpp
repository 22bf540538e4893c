// Exercise 09, solved the way the toolkit does it: rl::tabular::TdZero::update
// (tabular/td_zero.cpp).
#include "exercises/09-td-zero/td_zero.hpp"

namespace rl::exercises {

double td_zero_update(std::vector<double>& v, State s, double reward, State next, bool terminal,
                      double alpha, double gamma) {
  const std::size_t i = static_cast<std::size_t>(s);
  // V(terminal) = 0: the target is the reward alone.
  const double bootstrap = terminal ? 0.0 : v[static_cast<std::size_t>(next)];
  const double target = reward + gamma * bootstrap;
  const double td_error = target - v[i];
  v[i] += alpha * td_error;  // V(S) ← V(S) + α [ R + γ V(S′) − V(S) ]   (eq. 6.2)
  return td_error;
}

}  // namespace rl::exercises
