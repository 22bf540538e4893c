// The gambler's problem (Sutton & Barto Example 4.3).
#include "mdp/gambler.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mdp/catalogue.hpp"

namespace rl::mdp {

FiniteMdp gamblers_problem(GamblerOptions options) {
  const double p = options.p_heads;
  const int goal = options.goal;
  if (!(p >= 0.0 && p <= 1.0)) {
    throw InvalidOption(
        fmt::format("gamblers_problem: p_heads {} is out of range [0, 1]", options.p_heads));
  }
  if (goal < 2 || goal > 100000) {
    throw InvalidOption(fmt::format("gamblers_problem: goal {} is out of range [2, 100000]", goal));
  }

  MdpBuilder b(goal + 1, goal / 2 + 1);
  b.set_name(fmt::format("gambler's problem (p_h = {}, goal = {})", p, goal));
  for (State s = 0; s <= goal; ++s) b.set_state_name(s, "$" + std::to_string(s));
  for (Action a = 0; a <= goal / 2; ++a) b.set_action_name(a, std::to_string(a));
  b.set_terminal(0).set_terminal(goal);

  for (State s = 1; s < goal; ++s) {
    for (int stake = 1; stake <= std::min(s, goal - s); ++stake) {
      const State win = s + stake;
      const State lose = s - stake;
      // Outcomes of probability 0 (p_heads = 0 or 1) are left out.
      if (p > 0.0) b.add_transition(s, stake, p, win, win == goal ? 1.0 : 0.0);
      if (p < 1.0) b.add_transition(s, stake, 1.0 - p, lose, 0.0);
    }
  }
  b.set_gamma(1.0);
  return b.build();
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar{{.name = "gambler",
                                  .description = "S&B Ex. 4.3: p_h = 0.4, goal 100",
                                  .build = [] { return gamblers_problem(); },
                                  .large = false,
                                  .order = 30}};
}  // namespace

}  // namespace rl::mdp
