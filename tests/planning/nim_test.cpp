// Nim against Bouton's theorem: the player to move loses exactly when the nim-sum is 0.
#include "planning/nim.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/minimax.hpp"
#include "planning/negamax.hpp"

namespace rl::planning {
namespace {

TEST(Nim, LossesAreExactlyThePositionsWithNimSumZero) {
  const Nim game({.heaps = {3, 4, 5}});
  AlphaBeta<Nim> search(game, {.tt_log2_size = 16});
  int positions = 0;
  int losses = 0;
  for (int a = 0; a <= 3; ++a) {
    for (int b = 0; b <= 4; ++b) {
      for (int c = 0; c <= 5; ++c) {
        for (int to_move : {0, 1}) {
          const Nim::State s = game.state_of({a, b, c}, to_move);
          const bool lost = (a ^ b ^ c) == 0;  // Bouton (1901), computed here independently
          const SearchResult r = search.search(s);
          ASSERT_EQ(r.value, lost ? -1.0 : 1.0) << a << " " << b << " " << c;
          EXPECT_TRUE(r.exact);
          if (!lost) {
            // The best move found leads to a nim-sum of 0.
            const Nim::State next = game.apply(s, r.best_action);
            EXPECT_EQ(game.nim_sum(next), 0);
          }
          // Plain minimax and negamax on the smaller positions.
          if (a + b + c <= 8) {
            EXPECT_EQ(minimax(game, s).value, r.value);
            EXPECT_EQ(negamax(game, s).value, r.value);
          }
          ++positions;
          losses += lost ? 1 : 0;
        }
      }
    }
  }
  EXPECT_EQ(positions, 240);
  // For each (a, b) the one losing c is a ^ b, when it is at most 5: 18 of the 20 pairs.
  EXPECT_EQ(losses, 2 * 18);
}

TEST(Nim, RulesAndNames) {
  const Nim game({.heaps = {1, 2}});
  const auto s = game.initial_state();
  EXPECT_EQ(game.to_string(s), "1 2");
  EXPECT_EQ(game.name(), "nim 1-2");
  const std::vector<Action> legal = legal_actions(game, s);
  ASSERT_EQ(legal.size(), 3u);  // 1 from heap 0; 1 or 2 from heap 1
  EXPECT_EQ(game.action_name(s, legal[0]), "0:1");
  EXPECT_EQ(game.action_name(s, legal[2]), "1:2");
  const auto t = game.apply(s, game.action(1, 2));
  EXPECT_EQ(game.to_string(t), "1 0");
  EXPECT_EQ(game.current_player(t), 1);
  const auto end = game.apply(t, game.action(0, 1));
  EXPECT_TRUE(game.is_terminal(end));
  EXPECT_EQ(game.returns(end, 1), 1.0);  // player 1 took the last object
  EXPECT_EQ(game.returns(end, 0), -1.0);
  EXPECT_THROW(static_cast<void>(game.apply(t, game.action(1, 1))), IllegalMove);
  EXPECT_NE(game.hash(game.state_of({1, 0}, 0)), game.hash(game.state_of({1, 0}, 1)));
}

TEST(Nim, RejectsBadHeaps) {
  EXPECT_THROW(Nim({.heaps = {}}), InvalidOption);
  EXPECT_THROW(Nim({.heaps = {1, 2, 3, 4, 5, 6, 7, 8, 9}}), InvalidOption);
  EXPECT_THROW(Nim({.heaps = {256}}), InvalidOption);
  EXPECT_THROW(Nim({.heaps = {-1}}), InvalidOption);
  const Nim game;
  EXPECT_THROW(static_cast<void>(game.state_of({1, 2})), InvalidModel);
  EXPECT_THROW(static_cast<void>(game.state_of({9, 0, 0})), InvalidModel);
}

}  // namespace
}  // namespace rl::planning
