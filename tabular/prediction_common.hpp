// What the prediction learners (MC, TD(0), n-step TD, TD(λ), batch) share: the one-action policy
// of a Markov reward process, option checks and state checks.
//
// A prediction learner estimates v_π of the policy it is given; act() samples that policy, so the
// episode loop of tabular/episode_loop.hpp drives it like any control learner:
//
//   TdZero td(mdp::TabularPolicy::uniform(mdp), {.alpha = 0.1});
//   run_episodes(env, td, rng, 100);
#pragma once

#include <string_view>

#include "mdp/policy.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

// The policy of a Markov reward process such as the random walk: π(0|s) = 1 in every state
// (S × 1), so act() always returns action 0.
mdp::TabularPolicy single_action_policy(int num_states);

// Throws std::invalid_argument naming `learner` unless 0 ≤ s < num_states.
void require_state(std::string_view learner, std::string_view field, State s, int num_states);

// Throws InvalidOption naming `learner` unless the policy has at least one state and action and
// every row is either a distribution (entries ≥ 0 summing to 1 within 1e-9) or all zero (a
// terminal state, where nothing is chosen).
void require_policy(std::string_view learner, const mdp::TabularPolicy& policy);

// alpha (constant in (0, 1] or 1/N), gamma in [0, 1], initial_value finite; `prefix` is the
// options struct ("TdZeroOptions"). Throws InvalidOption naming the option, value and range.
void validate_prediction_options(std::string_view prefix, const StepSize& alpha, double gamma,
                                 double initial_value);

}  // namespace rl::tabular
