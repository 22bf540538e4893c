// `exercise run 16`: Russell & Norvig's Figure 5.5 and the first section of lesson-minimax
// (tic-tac-toe solved from the empty board) with your alpha-beta, beside the toolkit's.
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/15-minimax/game_tree.hpp"
#include "exercises/16-alpha-beta/alpha_beta_search.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_minimax.hpp"
#include "lessons/text/table.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/clock.hpp"
#include "planning/minimax.hpp"
#include "planning/tic_tac_toe.hpp"

namespace {

using rl::exercises::alpha_beta_count;
using rl::exercises::AlphaBetaCount;
using rl::exercises::GameTree;
using rl::planning::TicTacToe;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The toolkit's alpha-beta in its plain form: the moves in the game's order, no table.
constexpr rl::planning::AlphaBetaOptions kPlain{.transposition_table = false,
                                                .move_ordering = false};

// The leaves of MIN node `node` that the last search reached, and those it skipped.
std::pair<std::string, std::string> leaves_of(const GameTree& tree, int node) {
  std::string seen;
  std::string pruned;
  for (int leaf : tree.children(node)) {
    bool reached = false;
    for (int n : tree.reached()) reached = reached || n == leaf;
    std::string& list = reached ? seen : pruned;
    list +=
        fmt::format("{}{} ({:g})", list.empty() ? "" : ", ", tree.label(leaf), tree.utility(leaf));
  }
  return {seen, pruned.empty() ? std::string("-") : pruned};
}

void print_figure_5_5(rl::cli::Output& out) {
  const GameTree tree = GameTree::figure_5_2();
  out.heading("Russell & Norvig, Figure 5.5",
              "Alpha-beta on the tree of Figure 5.2: MAX at A, MIN at B, C, D");
  out.line("  A -> B (3 12 8), C (2 4 6), D (14 5 2): the leaves are the utilities for MAX.");
  out.line();
  tree.forget();
  const AlphaBetaCount mine = alpha_beta_count(tree, tree.initial_state(), -kInf, kInf);
  rl::text::Table table;
  table.title = fmt::format("Your search: A = {:g}, {} nodes, {} cut-off{}", mine.value, mine.nodes,
                            mine.cutoffs, mine.cutoffs == 1 ? "" : "s");
  table.row_label_header = "MIN node";
  table.columns = {"leaves searched", "leaves pruned"};
  std::vector<std::pair<std::string, std::string>> yours;
  for (int n : {1, 2, 3}) {
    yours.push_back(leaves_of(tree, n));
    table.add_row(tree.label(n), {yours.back().first, yours.back().second});
  }
  out.table(table);
  tree.forget();
  const rl::planning::SearchResult ref =
      rl::planning::alpha_beta(tree, tree.initial_state(), kPlain);
  rl::text::Table toolkit;
  toolkit.title =
      fmt::format("The toolkit's alpha-beta: A = {:g}, {} nodes, {} cut-off{}", ref.value,
                  ref.stats.nodes, ref.stats.cutoffs, ref.stats.cutoffs == 1 ? "" : "s");
  toolkit.row_label_header = "MIN node";
  toolkit.columns = {"leaves searched", "leaves pruned"};
  for (int n : {1, 2, 3}) {
    const auto [seen, pruned] = leaves_of(tree, n);
    toolkit.add_row(tree.label(n), {seen, pruned});
  }
  out.table(toolkit);
}

// lesson-minimax's tic-tac-toe section: every value from your alpha-beta, and the nodes it
// visits next to minimax's and the toolkit's plain alpha-beta's.
rl::lessons::TicTacToeSolution solve_with_yours() {
  const TicTacToe game;
  rl::lessons::TicTacToeSolution solution;
  auto move_values = [&](const TicTacToe::State& s) {
    std::vector<rl::planning::ActionValue> values;
    for (rl::Action a : rl::planning::legal_actions(game, s)) {
      values.push_back({a, alpha_beta_count(game, game.apply(s, a), -kInf, kInf).value});
    }
    return values;
  };
  solution.first_moves = move_values(game.initial_state());
  solution.replies = move_values(rl::planning::play_sequence(game, solution.weak_opening));
  const TicTacToe::State root = game.initial_state();
  solution.searches.push_back({"minimax (toolkit)", rl::planning::timed([&] {
                                 return rl::planning::minimax(game, root);
                               })});
  solution.searches.push_back({"alpha-beta (toolkit)", rl::planning::timed([&] {
                                 return rl::planning::alpha_beta(game, root, kPlain);
                               })});
  const rl::planning::Stopwatch watch;
  const AlphaBetaCount mine = alpha_beta_count(game, root, -kInf, kInf);
  rl::planning::SearchResult yours;
  yours.value = mine.value;  // X is to move on the empty board
  yours.stats.nodes = mine.nodes;
  yours.stats.cutoffs = mine.cutoffs;
  yours.stats.seconds = watch.seconds();
  solution.searches.push_back({"alpha-beta (yours)", yours});
  return solution;
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 16-alpha-beta",
                         "Figure 5.5 and tic-tac-toe solved with your alpha-beta");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  return rl::exercises::run_section([&] {
    print_figure_5_5(out);
    rl::lessons::print_tic_tac_toe(out, solve_with_yours());
    out.notice(
        "your search should prune what the toolkit's prunes: c2 and c3 in Figure 5.5 (11 nodes "
        "instead of minimax's 13), and on tic-tac-toe the same nodes and cut-offs as the "
        "toolkit's alpha-beta without table or ordering, with the value of minimax: 0.");
    return 0;
  });
}
