// Monte Carlo rollouts: play a game to its end with a (by default uniformly random) policy.
#pragma once

#include <span>
#include <vector>

#include "core/rng.hpp"
#include "planning/game.hpp"

namespace rl::planning {

// The default rollout policy: every legal action with the same probability.
struct UniformRolloutPolicy {
  template <Game G>
  Action operator()(const G&, const typename G::State&, std::span<const Action> legal,
                    Rng& rng) const {
    return legal[static_cast<std::size_t>(rl::uniform_int(rng, static_cast<int>(legal.size())))];
  }
};

// A rollout policy is called as policy(game, state, legal actions, rng) and returns one of them.
template <class P, class G>
concept RolloutPolicy = Game<G> && requires(P& p, const G& game, const typename G::State& s,
                                            std::span<const Action> legal, Rng& rng) {
  { p(game, s, legal, rng) } -> std::convertible_to<Action>;
};

// Plays from `state` to the end and returns the terminal state. `buffer` holds the legal actions
// (pass the same vector every time: no allocation); `record`, when given, receives the moves.
template <Game G, class Policy = UniformRolloutPolicy>
requires RolloutPolicy<Policy, G>
typename G::State rollout(const G& game, typename G::State state, Rng& rng,
                          std::vector<Action>& buffer, Policy&& policy = {},
                          std::vector<Action>* record = nullptr) {
  while (!game.is_terminal(state)) {
    game.legal_actions(state, buffer);
    const Action a = policy(game, state, std::span<const Action>(buffer), rng);
    if (record) record->push_back(a);
    state = game.apply(state, a);
  }
  return state;
}

}  // namespace rl::planning
