// `exercise run 15`: Russell & Norvig's Figure 5.2 and the first section of lesson-minimax
// (tic-tac-toe solved from the empty board) with your minimax, beside the toolkit's.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/15-minimax/game_tree.hpp"
#include "exercises/15-minimax/minimax_search.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_minimax.hpp"
#include "lessons/text/table.hpp"
#include "planning/clock.hpp"
#include "planning/minimax.hpp"
#include "planning/tic_tac_toe.hpp"

namespace {

using rl::exercises::GameTree;
using rl::exercises::MinimaxCount;
using rl::exercises::plain_minimax;
using rl::planning::TicTacToe;

// The toolkit's minimax, for MAX.
template <class G>
MinimaxCount toolkit_minimax(const G& game, const typename G::State& s) {
  const rl::planning::SearchResult r = rl::planning::minimax(game, s);
  return {game.current_player(s) == 0 ? r.value : -r.value, r.stats.nodes};
}

void print_figure_5_2(rl::cli::Output& out) {
  const GameTree tree = GameTree::figure_5_2();
  out.heading("Russell & Norvig, Figure 5.2",
              "A two-ply game tree: MAX moves at A, MIN at B, C, D");
  out.line("  A -> B (3 12 8), C (2 4 6), D (14 5 2): the leaves are the utilities for MAX.");
  out.line();
  rl::text::Table table;
  table.title = "Minimax values of the inner nodes";
  table.row_label_header = "node";
  table.columns = {"to move", "your value", "your nodes", "toolkit's value", "toolkit's nodes"};
  table.precision = {0, 0, 0, 0, 0};
  for (int n : {0, 1, 2, 3}) {
    const MinimaxCount mine = plain_minimax(tree, tree.node(n));
    const MinimaxCount ref = toolkit_minimax(tree, tree.node(n));
    table.add_row(tree.label(n),
                  {tree.current_player(tree.node(n)) == 0 ? "MAX" : "MIN", mine.value,
                   static_cast<double>(mine.nodes), ref.value, static_cast<double>(ref.nodes)});
  }
  out.table(table);
}

// lesson-minimax's tic-tac-toe section: every value from your minimax, and the nodes it visits
// next to the toolkit's.
rl::lessons::TicTacToeSolution solve_with_yours() {
  const TicTacToe game;
  rl::lessons::TicTacToeSolution solution;
  auto move_values = [&](const TicTacToe::State& s) {
    std::vector<rl::planning::ActionValue> values;
    for (rl::Action a : rl::planning::legal_actions(game, s)) {
      values.push_back({a, plain_minimax(game, game.apply(s, a)).value});  // X's values
    }
    return values;
  };
  solution.first_moves = move_values(game.initial_state());
  solution.replies = move_values(rl::planning::play_sequence(game, solution.weak_opening));
  const rl::planning::Stopwatch watch;
  const MinimaxCount mine = plain_minimax(game, game.initial_state());
  rl::planning::SearchResult yours;
  yours.value = mine.value;  // X is to move on the empty board
  yours.stats.nodes = mine.nodes;
  yours.stats.seconds = watch.seconds();
  solution.searches.push_back({"minimax (yours)", yours});
  solution.searches.push_back({"minimax (toolkit)", rl::planning::timed([&] {
                                 return rl::planning::minimax(game, game.initial_state());
                               })});
  return solution;
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 15-minimax",
                         "Figure 5.2 and tic-tac-toe solved with your minimax");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  return rl::exercises::run_section([&] {
    print_figure_5_2(out);
    rl::lessons::print_tic_tac_toe(out, solve_with_yours());
    out.notice(
        "your values and node counts should equal the toolkit's: A = 3 in Figure 5.2 (13 nodes), "
        "0 for the empty board (a draw) and for every first move of X, and 549,946 positions "
        "visited, the same as the game tree's nodes counted by perft.");
    return 0;
  });
}
