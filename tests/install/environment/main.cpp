// The catalogue now lists "corridor"; value iteration solves it like any built-in problem.
#include <cmath>

#include <fmt/core.h>

#include "mdp/catalogue.hpp"
#include "tabular/value_iteration.hpp"

int main() {
  bool listed = false;
  for (const rl::mdp::ProblemEntry& p : rl::mdp::catalogue()) listed |= p.name == "corridor";
  const rl::tabular::ValueIterationResult r =
      rl::tabular::value_iteration(rl::mdp::build_problem("corridor"), {.gamma = 1.0});
  fmt::print("corridor listed: {}; v* =", listed ? "yes" : "no");
  for (int s = 0; s < 4; ++s) fmt::print(" {:g}", r.values[s]);
  fmt::print("\n");
  const double expected[] = {-3.0, -2.0, -1.0, 0.0};  // −(steps to the goal), by hand
  for (int s = 0; s < 4; ++s) {
    if (std::abs(r.values[s] - expected[s]) > 1e-9) return 1;
  }
  return listed ? 0 : 1;
}
