// Players for tournaments and for playing in the terminal: random, alpha-beta at a depth, MCTS
// with a budget, and a human typing moves.
//
// A bot is called once per move, so it may be virtual (Bot<G>); the searches inside are templates.
#pragma once

#include <fmt/format.h>

#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/game.hpp"
#include "planning/mcts.hpp"

namespace rl::planning {

template <Game G>
class Bot {
 public:
  using State = typename G::State;
  virtual ~Bot() = default;
  virtual std::string name() const = 0;
  // The move to play at the non-terminal `state`; nothing when the player quits (a human at the
  // end of input).
  virtual std::optional<Action> act(const State& state, Rng& rng) = 0;
  // A new game begins: forget anything kept from the last one.
  virtual void reset() {}
};

// Picks a legal move uniformly at random.
template <Game G>
class RandomBot final : public Bot<G> {
 public:
  explicit RandomBot(const G& game) : game_(game) {}
  std::string name() const override { return "random"; }
  std::optional<Action> act(const typename G::State& state, Rng& rng) override {
    game_.legal_actions(state, legal_);
    return legal_[static_cast<std::size_t>(rl::uniform_int(rng, static_cast<int>(legal_.size())))];
  }

 private:
  const G& game_;
  std::vector<Action> legal_;
};

// Alpha-beta to a fixed depth (or to the end). Among equally good moves it picks one at random
// (random_ties) or the first; the transposition table is kept from move to move.
template <Game G, class Eval = ZeroEvaluation>
class AlphaBetaBot final : public Bot<G> {
 public:
  AlphaBetaBot(const G& game, AlphaBetaOptions options, Eval eval = {}, bool random_ties = true)
      : game_(game), search_(game, options, std::move(eval)), random_ties_(random_ties) {}
  std::string name() const override {
    const int d = search_.options().depth;
    return d < 0 ? "alpha-beta (full)" : "alpha-beta d=" + std::to_string(d);
  }
  std::optional<Action> act(const typename G::State& state, Rng& rng) override {
    const SearchResult r = search_.search(state);
    if (!random_ties_) return r.best_action;
    // The moves whose own search gives the best value, one of them at random.
    const int player = game_.current_player(state);
    std::vector<Action> best;
    for (Action a : legal_actions(game_, state)) {
      const typename G::State child = game_.apply(state, a);
      double v = 0.0;
      if (game_.is_terminal(child)) {
        v = game_.returns(child, player);
      } else {
        const double w = search_.search(child).value;
        v = game_.current_player(child) == player ? w : -w;
      }
      if (v >= r.value - 1e-12) best.push_back(a);
    }
    if (best.empty()) return r.best_action;
    return best[static_cast<std::size_t>(rl::uniform_int(rng, static_cast<int>(best.size())))];
  }
  void reset() override { search_.clear(); }

 private:
  const G& game_;
  AlphaBeta<G, Eval> search_;
  bool random_ties_;
};

// MCTS with its budget; the tree is reused from move to move within a game.
template <Game G, class Evaluator = RolloutEvaluator<>>
class MctsBot final : public Bot<G> {
 public:
  MctsBot(const G& game, MctsOptions options, Evaluator evaluator = {}, std::string name = "")
      : mcts_(game, options, std::move(evaluator)), name_(std::move(name)) {
    if (name_.empty()) {
      name_ = options.time_budget_seconds > 0.0
                  ? fmt::format("mcts {:g}s", options.time_budget_seconds)
                  : fmt::format("mcts {}", options.iterations);
    }
  }
  std::string name() const override { return name_; }
  std::optional<Action> act(const typename G::State& state, Rng& rng) override {
    mcts_.set_root(state);
    last_ = mcts_.search(rng);
    return last_.best_action;
  }
  void reset() override { mcts_.clear(); }
  const MctsResult& last_result() const { return last_; }
  Mcts<G, Evaluator>& mcts() { return mcts_; }

 private:
  Mcts<G, Evaluator> mcts_;
  std::string name_;
  MctsResult last_;
};

// Reads moves from `in`: shows the board and the legal moves, asks again after bad input, and
// quits (returns nothing) at the end of input or on "quit".
template <Game G>
class HumanBot final : public Bot<G> {
 public:
  using Render = std::function<std::string(const typename G::State&)>;
  HumanBot(const G& game, std::istream& in, std::ostream& out, Render render = {})
      : game_(game), in_(in), out_(out), render_(std::move(render)) {}
  std::string name() const override { return "human"; }
  std::optional<Action> act(const typename G::State& state, Rng&) override {
    const std::vector<Action> legal = legal_actions(game_, state);
    std::string names;
    for (Action a : legal) names += (names.empty() ? "" : " ") + game_.action_name(state, a);
    out_ << (render_ ? render_(state) : game_.to_string(state));
    while (true) {
      out_ << "legal moves: " << names << "\nyour move (or quit): " << std::flush;
      std::string line;
      if (!std::getline(in_, line)) {
        out_ << "\n(end of input: quitting)\n";
        return std::nullopt;
      }
      const auto first = line.find_first_not_of(" \t\r");
      const auto last = line.find_last_not_of(" \t\r");
      const std::string word =
          first == std::string::npos ? "" : line.substr(first, last - first + 1);
      if (word == "quit" || word == "q") return std::nullopt;
      for (Action a : legal) {
        if (game_.action_name(state, a) == word) return a;
      }
      out_ << "'" << word << "' is not a legal move here.\n";
    }
  }

 private:
  const G& game_;
  std::istream& in_;
  std::ostream& out_;
  Render render_;
};

}  // namespace rl::planning
