// Playing games between bots: one game, or a match of many with the first move alternating.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "planning/bots.hpp"
#include "planning/game.hpp"

namespace rl::planning {

struct GameRecord {
  std::vector<Action> moves;
  int winner = -1;       // 0 or 1; -1 for a draw (or an aborted game)
  bool aborted = false;  // a player quit
};

// Plays one game, `first` moving first. Both bots are reset() before it; on_move, when given, is
// called after every move with the new state and the move.
template <Game G>
GameRecord play_game(const G& game, Bot<G>& first, Bot<G>& second, Rng& rng,
                     const std::function<void(const typename G::State&, Action)>& on_move = {}) {
  first.reset();
  second.reset();
  GameRecord record;
  typename G::State s = game.initial_state();
  while (!game.is_terminal(s)) {
    Bot<G>& bot = game.current_player(s) == 0 ? first : second;
    const std::optional<Action> a = bot.act(s, rng);
    if (!a) {
      record.aborted = true;
      return record;
    }
    s = game.apply(s, *a);  // throws IllegalMove for a bot's illegal move
    record.moves.push_back(*a);
    if (on_move) on_move(s, *a);
  }
  if (game.returns(s, 0) > 0) record.winner = 0;
  if (game.returns(s, 1) > 0) record.winner = 1;
  return record;
}

// Results from a's side, split by who moved first.
struct MatchResult {
  std::string a_name;
  std::string b_name;
  int games = 0;
  int wins = 0;
  int draws = 0;
  int losses = 0;
  int wins_first = 0;  // ... of a's games as the first player
  int draws_first = 0;
  int losses_first = 0;
  int aborted = 0;
  double score() const { return games ? (wins + 0.5 * draws) / games : 0.0; }  // a's points
};

// `games` games between a and b, a moving first in the even-numbered ones. Game i uses the
// generator make_rng(seed, i), so a match gives the same results every time.
template <Game G>
MatchResult play_match(const G& game, Bot<G>& a, Bot<G>& b, int games, std::uint64_t seed) {
  MatchResult m;
  m.a_name = a.name();
  m.b_name = b.name();
  for (int i = 0; i < games; ++i) {
    Rng rng = rl::make_rng(seed, static_cast<std::uint64_t>(i));
    const bool a_first = i % 2 == 0;
    const GameRecord r = a_first ? play_game(game, a, b, rng) : play_game(game, b, a, rng);
    ++m.games;
    if (r.aborted) {
      ++m.aborted;
      continue;
    }
    const int a_player = a_first ? 0 : 1;
    const int outcome = r.winner < 0 ? 0 : (r.winner == a_player ? 1 : -1);
    (outcome > 0 ? m.wins : outcome < 0 ? m.losses : m.draws) += 1;
    if (a_first) (outcome > 0 ? m.wins_first : outcome < 0 ? m.losses_first : m.draws_first) += 1;
  }
  return m;
}

}  // namespace rl::planning
