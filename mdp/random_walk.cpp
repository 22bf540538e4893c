// The random walk (Sutton & Barto Example 6.2, Figure 7.2).
#include "mdp/random_walk.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mdp/catalogue.hpp"

namespace rl::mdp {

FiniteMdp random_walk(RandomWalkOptions options) {
  const int n = options.states;
  if (n < 1 || n > 100000) {
    throw InvalidOption(fmt::format("random_walk: states {} is out of range [1, 100000]", n));
  }
  if (!std::isfinite(options.left_reward)) {
    throw InvalidOption(
        fmt::format("random_walk: left_reward {} is not finite", options.left_reward));
  }
  if (!std::isfinite(options.right_reward)) {
    throw InvalidOption(
        fmt::format("random_walk: right_reward {} is not finite", options.right_reward));
  }

  const State left_end = 0;
  const State right_end = n + 1;
  MdpBuilder b(n + 2, options.left_right_actions ? 2 : 1);
  b.set_name(fmt::format("random walk ({} states)", n));
  b.set_state_name(left_end, "left end").set_state_name(right_end, "right end");
  for (State s = 1; s <= n; ++s) {
    b.set_state_name(s,
                     n <= 7 ? std::string(1, static_cast<char>('A' + s - 1)) : std::to_string(s));
  }
  b.set_terminal(left_end).set_terminal(right_end);

  // Moving from s to s ± 1; the reward is earned on entering a terminal.
  auto reward_of = [&](State next) {
    if (next == left_end) return options.left_reward;
    if (next == right_end) return options.right_reward;
    return 0.0;
  };
  if (options.left_right_actions) {
    b.set_action_name(0, "left").set_action_name(1, "right");
    for (State s = 1; s <= n; ++s) {
      b.add_transition(s, 0, 1.0, s - 1, reward_of(s - 1));
      b.add_transition(s, 1, 1.0, s + 1, reward_of(s + 1));
    }
  } else {
    b.set_action_name(0, "walk");
    for (State s = 1; s <= n; ++s) {
      b.add_transition(s, 0, 0.5, s - 1, reward_of(s - 1));
      b.add_transition(s, 0, 0.5, s + 1, reward_of(s + 1));
    }
  }

  const State start = (n + 1) / 2;
  b.set_start(start);
  GridLayout grid(1, n + 2);
  for (State s = 0; s <= n + 1; ++s) grid.cell_state[static_cast<std::size_t>(s)] = s;
  grid.cell_label[static_cast<std::size_t>(left_end)] = "T";
  grid.cell_label[static_cast<std::size_t>(right_end)] = "T";
  grid.cell_label[static_cast<std::size_t>(start)] = "S";
  b.set_grid(std::move(grid));
  b.set_gamma(1.0);
  return b.build();
}

FiniteMdp random_walk_19() {
  return random_walk({.states = 19, .left_reward = -1.0, .right_reward = 1.0});
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar_random_walk{
    {.name = "random-walk",
     .description = "S&B Ex. 6.2: 5 states, +1 on the right",
     .build = [] { return random_walk(); },
     .large = false,
     .order = 50}};
const ProblemRegistrar registrar_random_walk_19{{.name = "random-walk-19",
                                                 .description = "S&B Fig. 7.2: 19 states, -1 / +1",
                                                 .build = [] { return random_walk_19(); },
                                                 .large = false,
                                                 .order = 60}};
}  // namespace

}  // namespace rl::mdp
