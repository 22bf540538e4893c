// A world that changes mid-run: the blocking and shortcut mazes (Sutton & Barto Examples 8.2 and
// 8.3, Figures 8.4 and 8.5). The learner runs for a fixed number of time steps, episode after
// episode, first in `before` and then in `after`, and the result is its cumulative reward
// against time steps.
//
//   MdpEnvironment before(dyna_maze(DynaMazeVariant::blocking_before));
//   MdpEnvironment after(dyna_maze(DynaMazeVariant::blocking_after));
//   DynaQPlus agent(before.num_states(), before.num_actions(),   // every action legal everywhere
//                   {.planning_steps = 10, .kappa = 1e-4});
//   std::vector<double> reward = cumulative_reward_with_change(before, after, agent, rng,
//                                                              {.total_steps = 3000,
//                                                               .switch_step = 1000});
//
// The two environments must number their states alike (the mazes use `wall_states` for this),
// and the learner must allow the actions of both: a wall of one maze (a state without actions)
// is a free cell of the other, so build it from the sizes, not from one environment.
// The switch happens at the first episode that starts at or after `switch_step` (at most one
// episode late: an agent standing on a cell that becomes a wall would have nowhere to be). The
// last episode is cut at total_steps (marked truncated, so the learner still bootstraps).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "tabular/episode_loop.hpp"

namespace rl::tabular {

struct ChangingEnvironmentOptions {
  int total_steps = 3000;  // ≥ 1: time steps in the whole run
  int switch_step = 1000;  // in [0, total_steps]: when `after` replaces `before`
};

// Throws rl::InvalidOption naming the option unless total_steps >= 1 and switch_step is in range.
inline void validate_changing_environment_options(const ChangingEnvironmentOptions& options) {
  if (options.total_steps < 1) {
    throw InvalidOption("ChangingEnvironmentOptions::total_steps = " +
                        std::to_string(options.total_steps) + "; allowed: >= 1");
  }
  if (options.switch_step < 0 || options.switch_step > options.total_steps) {
    throw InvalidOption(
        "ChangingEnvironmentOptions::switch_step = " + std::to_string(options.switch_step) +
        "; allowed: [0, total_steps = " + std::to_string(options.total_steps) + "]");
  }
}

// result[t] = R_1 + … + R_{t+1}, the reward gathered in the first t + 1 time steps.
// on_step(const StepInfo&) sees every step (NoStepObserver: none).
template <EpisodicEnvironment Env, Learner L, class OnStep = NoStepObserver>
std::vector<double> cumulative_reward_with_change(Env& before, Env& after, L& learner, Rng& rng,
                                                  const ChangingEnvironmentOptions& options,
                                                  OnStep&& on_step = {}) {
  validate_changing_environment_options(options);
  std::vector<double> cumulative(static_cast<std::size_t>(options.total_steps), 0.0);
  int t = 0;
  double total = 0.0;
  for (int episode = 0; t < options.total_steps; ++episode) {
    Env& env = t < options.switch_step ? before : after;
    run_episode_with(
        env, learner, rng,
        [&](const StepInfo& info) {
          total += info.transition.reward;
          cumulative[static_cast<std::size_t>(t++)] = total;
          on_step(info);
        },
        EpisodeOptions{.max_steps = options.total_steps - t}, episode);
  }
  return cumulative;
}

}  // namespace rl::tabular
