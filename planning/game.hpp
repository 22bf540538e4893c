// Two-player, zero-sum, perfect-information games: the interface every search in rl::planning uses.
//
// A game is a small object holding the rules (board size, initial heaps); a position is a plain
// value type (`G::State`), copied freely: apply() returns a new state and leaves the old one alone,
// so a search keeps its path on the C++ stack and needs no undo. Search algorithms are templates
// on the game type, so the compiler sees every call: there is no virtual call per node.
//
//   rl::planning::TicTacToe game;
//   auto s = game.initial_state();
//   std::vector<rl::Action> moves;
//   game.legal_actions(s, moves);          // {0, 1, ..., 8}
//   s = game.apply(s, 4);                  // X takes the centre
//   game.current_player(s);                // 1: O to move
//
// Players are 0 (the first player: X, MAX in minimax) and 1 (O, MIN). Returns are +1 for a win,
// -1 for a loss and 0 for a draw, from the point of view of the player asked about.
#pragma once

#include <concepts>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace rl::planning {

using rl::Action;
using rl::Rng;

inline constexpr int kNumPlayers = 2;

// The other player of a two-player game.
constexpr int opponent(int player) {
  return 1 - player;
}

// An action that is not legal in the state it is applied to. The message names the action, the
// state and the legal actions.
class IllegalMove : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

template <class G>
concept Game = requires(const G& game, const typename G::State& state, Action action,
                        std::vector<Action>& actions, int player) {
  requires std::regular<typename G::State>;  // a value: copyable, default-constructible, ==
  { game.name() } -> std::convertible_to<std::string>;
  { game.initial_state() } -> std::same_as<typename G::State>;
  // 0 or 1. Players alternate, and at a terminal state this is the player who would move next.
  { game.current_player(state) } -> std::same_as<int>;
  // Clears `actions`, then appends the legal actions of `state` (none when terminal). Passing the
  // same vector every time makes this allocation-free once the vector has grown.
  { game.legal_actions(state, actions) } -> std::same_as<void>;
  // The state after the player to move plays `action`. Throws IllegalMove for an illegal action.
  { game.apply(state, action) } -> std::same_as<typename G::State>;
  { game.is_terminal(state) } -> std::same_as<bool>;
  // +1 / -1 / 0 for `player` at a terminal state; 0 before the end.
  { game.returns(state, player) } -> std::same_as<double>;
  // A 64-bit key (Zobrist) for transposition tables; equal states have equal keys.
  { game.hash(state) } -> std::same_as<std::uint64_t>;
  // The board as plain ASCII lines (render.hpp draws nicer boards).
  { game.to_string(state) } -> std::same_as<std::string>;
  // What a human types for `action` and what tables print ("4", "col 3", "2:1").
  { game.action_name(state, action) } -> std::same_as<std::string>;
  { game.num_distinct_actions() } -> std::same_as<int>;  // actions are in [0, this)
  { game.max_game_length() } -> std::same_as<int>;       // an upper bound on plies to the end
};

// Optional: a move-ordering hint for alpha-beta (larger is searched first).
template <class G>
concept HasMovePriority = requires(const G& game, const typename G::State& state, Action action) {
  { game.move_priority(state, action) } -> std::convertible_to<int>;
};

// How render() draws a board: Unicode box drawing or plain ASCII, optional ANSI colour, and
// optionally one highlighted move (the last move of a principal variation, say).
struct BoardStyle {
  bool unicode = true;
  bool color = false;
  bool show_moves = true;  // label empty squares / columns with the action a human types
  Action highlight = -1;   // drawn in brackets (and bold with colour); -1: none
};

// Plays `actions` from the initial state (for tests and lessons).
template <Game G>
typename G::State play_sequence(const G& game, const std::vector<Action>& actions) {
  typename G::State s = game.initial_state();
  for (Action a : actions) s = game.apply(s, a);
  return s;
}

// The legal actions of `state` as a new vector (convenient outside inner loops).
template <Game G>
std::vector<Action> legal_actions(const G& game, const typename G::State& state) {
  std::vector<Action> actions;
  game.legal_actions(state, actions);
  return actions;
}

}  // namespace rl::planning
