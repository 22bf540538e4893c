#include "pomdp/memory_corridor.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

void validate(const MemoryCorridorOptions& o) {
  if (o.length < 0 || o.length > 100) {
    throw_invalid_option("MemoryCorridorOptions.length", std::to_string(o.length), "0 to 100");
  }
  if (!std::isfinite(o.wrong_reward)) {
    throw_invalid_option("MemoryCorridorOptions.wrong_reward", fmt::format("{}", o.wrong_reward),
                         "a finite number");
  }
  if (!std::isfinite(o.goal_reward) || !(o.goal_reward > o.wrong_reward)) {
    throw_invalid_option("MemoryCorridorOptions.goal_reward", fmt::format("{}", o.goal_reward),
                         fmt::format("a finite number > wrong_reward ({})", o.wrong_reward));
  }
  if (!std::isfinite(o.bump_reward) || !(o.bump_reward <= 0.0)) {
    throw_invalid_option("MemoryCorridorOptions.bump_reward", fmt::format("{}", o.bump_reward),
                         "a finite number <= 0");
  }
  if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
    throw_invalid_option("MemoryCorridorOptions.gamma", fmt::format("{}", o.gamma), "[0, 1]");
  }
}

FinitePomdp memory_corridor(const MemoryCorridorOptions& options) {
  validate(options);
  const int cells = options.length + 3;  // entrance, sign, L corridor cells, junction
  const int junction = cells - 1;
  const State end = 2 * cells;
  PomdpBuilder b(2 * cells + 1, 3, 5);
  b.set_name(fmt::format("memory corridor (Bakker 2002), L = {}", options.length))
      .set_gamma(options.gamma);
  b.set_action_name(kCorridorRight, "right")
      .set_action_name(kCorridorUp, "up")
      .set_action_name(kCorridorDown, "down");
  b.set_observation_name(kCorridorSeen, "corridor")
      .set_observation_name(kCorridorSignUp, "sign-up")
      .set_observation_name(kCorridorSignDown, "sign-down")
      .set_observation_name(kCorridorJunction, "junction")
      .set_observation_name(kCorridorEnd, "end");
  for (int side = 0; side < 2; ++side) {  // side 0: the goal is up
    for (int cell = 0; cell < cells; ++cell) {
      const State s = side * cells + cell;
      b.set_state_name(s, fmt::format("{} {}", cell, side == 0 ? "up" : "down"));
      if (cell < junction) {
        // One-way: every action moves one cell on.
        for (Action a = 0; a < 3; ++a) b.set_transition(s, a, s + 1, 1.0);
      } else {
        b.set_transition(s, kCorridorRight, s, 1.0)
            .set_reward(s, kCorridorRight, options.bump_reward);
        b.set_transition(s, kCorridorUp, end, 1.0)
            .set_reward(s, kCorridorUp, side == 0 ? options.goal_reward : options.wrong_reward);
        b.set_transition(s, kCorridorDown, end, 1.0)
            .set_reward(s, kCorridorDown, side == 1 ? options.goal_reward : options.wrong_reward);
      }
      Observation seen = kCorridorSeen;
      if (cell == 1) seen = side == 0 ? kCorridorSignUp : kCorridorSignDown;
      if (cell == junction) seen = kCorridorJunction;
      for (Action a = 0; a < 3; ++a) b.set_observation(a, s, seen, 1.0);
    }
  }
  b.set_state_name(end, "end");
  for (Action a = 0; a < 3; ++a) {
    b.set_transition(end, a, end, 1.0);
    b.set_observation(a, end, kCorridorEnd, 1.0);
  }
  std::vector<double> b0(static_cast<std::size_t>(2 * cells + 1), 0.0);
  b0[0] = 0.5;
  b0[static_cast<std::size_t>(cells)] = 0.5;
  b.set_initial_belief(std::move(b0));
  return b.build();
}

}  // namespace rl::pomdp
