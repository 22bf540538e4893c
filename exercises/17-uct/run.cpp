// `exercise run 17`: lesson-mcts' section "The root's children as the iterations grow" with your
// UCT selection and backup, from the same seed as the lesson (so the same tables when they are
// right), and the toolkit's choice beside yours at each budget.
#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "exercises/17-uct/student_uct.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_mcts.hpp"
#include "lessons/text/table.hpp"
#include "planning/mcts.hpp"
#include "planning/tic_tac_toe.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 17-uct",
                         "The root's children as the iterations grow, with your UCT");
  double c = std::numbers::sqrt2;
  int tree_depth = 2;
  app.add_real("--c", c, "UCT exploration constant c", 0.0, 100.0);
  app.add_count("--tree-depth", tree_depth, "Depth of the printed tree", 1, 9);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  return rl::exercises::run_section([&] {
    using rl::planning::TicTacToe;
    const TicTacToe game;
    rl::lessons::ChildrenSettings settings{.c = c, .seed = out.seed()};
    if (out.quick()) settings.budgets.pop_back();

    // As rl::lessons::children_figure does it, with your UCT in place of the toolkit's.
    rl::lessons::ChildrenFigure figure;
    figure.minimax = rl::lessons::minimax_move_values(settings.root);
    rl::exercises::StudentUct<TicTacToe> yours(game, c);
    rl::planning::Mcts<TicTacToe> toolkit(game, {.uct_c = c});
    yours.set_root(settings.root);
    toolkit.set_root(settings.root);
    rl::Rng rng = rl::make_rng(settings.seed, 2);
    rl::Rng toolkit_rng = rl::make_rng(settings.seed, 2);
    std::vector<rl::Action> toolkit_choice;
    int done = 0;
    for (int budget : settings.budgets) {
      for (; done < budget; ++done) {
        yours.iterate(rng);
        toolkit.iterate(toolkit_rng);
      }
      rl::lessons::ChildrenSnapshot snapshot{.iterations = budget,
                                             .best_action = yours.best_action(),
                                             .children = yours.root_children()};
      std::sort(snapshot.children.begin(), snapshot.children.end(),
                [](const auto& a, const auto& b) { return a.action < b.action; });
      figure.snapshots.push_back(std::move(snapshot));
      toolkit_choice.push_back(toolkit.best_action());
    }
    figure.tree = yours.tree();

    rl::lessons::print_children_figure(out, figure, tree_depth);
    rl::text::Table table;
    table.title = "Your UCT and the toolkit's, the same random numbers";
    table.row_label_header = "iterations";
    table.columns = {"your move", "its visits", "toolkit's move"};
    table.precision = {0, 0, 0};
    for (std::size_t k = 0; k < figure.snapshots.size(); ++k) {
      const rl::lessons::ChildrenSnapshot& s = figure.snapshots[k];
      double visits = 0;
      for (const auto& child : s.children) {
        if (child.action == s.best_action) visits = child.visits;
      }
      table.add_row(std::to_string(s.iterations), {static_cast<double>(s.best_action), visits,
                                                   static_cast<double>(toolkit_choice[k])});
    }
    out.line();
    out.table(table);
    out.notice(
        "with the same seed your search should print lesson-mcts' tables number for number: the "
        "same random rollouts, the same UCT choices, the same N and W. Visits gather on the "
        "edges 1 3 5 7, the moves that draw; the corners lose to X's fork.");
    return 0;
  });
}
