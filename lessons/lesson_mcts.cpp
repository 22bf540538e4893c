// lesson-mcts: Monte Carlo tree search in the lectures' four steps.
//
// Sections: one iteration traced on a tic-tac-toe position (selection with the UCT numbers,
// expansion, the rollout's moves, the backup of N, W and Q on every edge); the root's children
// after 10 ... 10000 iterations; the tree to a chosen depth; how the move choice converges to the
// minimax answer; AlphaZero's PUCT with priors; MCTS planning in a gridworld through a simulator;
// tournaments against alpha-beta and random play. --play: play against a bot in the terminal.
#include "lessons/lesson_mcts.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/rng.hpp"
#include "lessons/cli/grid_csv.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/table.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/reachability.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/connect_four.hpp"
#include "planning/environment_mcts.hpp"
#include "planning/mcts.hpp"
#include "planning/mdp_simulator.hpp"
#include "planning/minimax.hpp"
#include "planning/play.hpp"
#include "planning/render.hpp"
#include "planning/tic_tac_toe.hpp"
#include "planning/tournament.hpp"

namespace {

using rl::Action;
using rl::planning::BoardStyle;
using rl::planning::ConnectFour;
using rl::planning::Mcts;
using rl::planning::MctsChildStats;
using rl::planning::MctsOptions;
using rl::planning::MctsTrace;
using rl::planning::TicTacToe;

struct Settings {
  double c = std::sqrt(2.0);
  int tree_depth = 2;
  int games = 20;
  int seeds = 20;
  bool play = false;
  std::string game = "tic-tac-toe";
  std::string bot = "mcts";
  int iterations = 2000;
  bool second = false;
};

BoardStyle board_style(const rl::cli::Output& out, Action highlight = -1) {
  return {.unicode = out.style().unicode,
          .color = out.style().color,
          .show_moves = false,
          .highlight = highlight};
}

char mark(int player) {
  return player == 0 ? 'X' : 'O';
}

std::string score_text(double score) {
  return std::isinf(score) ? "inf" : fmt::format("{:.3f}", score);
}

void print_trace(rl::cli::Output& out, const Settings& settings) {
  const TicTacToe game;
  const rl::lessons::TracedIteration t =
      rl::lessons::traced_iteration({.c = settings.c, .seed = out.seed()});
  const auto& tree = t.tree;
  out.heading("MCTS in four steps: one iteration, traced",
              "Tic-tac-toe, O to move; W counts wins (+1) and losses (-1) for the player who "
              "made the move");
  out.formula(
      fmt::format("UCT(s,a) = Q(s,a) + c {} sqrt( ln N(s) / N(s,a) ),   Q = W / N,   c = {:.3f}",
                  out.glyph("·", "*"), settings.c));
  out.print(game.render(t.root, board_style(out)));
  out.line(
      fmt::format("  After {} iterations the root's children have all been visited; "
                  "iteration {} goes like this.",
                  t.warmup, t.warmup + 1));

  auto path_name = [&](int node) {
    std::string name;
    std::vector<int> chain;
    for (int n = node; n > 0; n = tree[n].parent) chain.push_back(n);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      name += fmt::format("{}{} {}", name.empty() ? "" : ", ", mark(tree[*it].player),
                          tree[*it].action);
    }
    return name.empty() ? std::string("the root") : name;
  };

  out.line();
  out.line("  1. Selection: at each fully expanded node take the child with the highest UCT.");
  out.line();
  for (const MctsTrace::Selection& step : t.trace.selection) {
    // The statistics as they were before this iteration's backup.
    rl::text::Table table;
    const int before = tree[step.node].visits - 1;
    table.title = fmt::format("at {} (N = {}), {} to move", path_name(step.node), before,
                              mark(game.current_player(tree[step.node].state)));
    table.row_label_header = "move";
    table.columns = {"N(s,a)", "W(s,a)", "Q = W/N", "exploration", "UCT", ""};
    table.precision = {0, 1, 3, 3, 3};
    for (const MctsChildStats& c : step.children) {
      const double q = c.visits ? c.value_sum / c.visits : 0.0;
      const double explore = c.visits ? settings.c * std::sqrt(std::log(before) / c.visits) : 0.0;
      const bool chosen = c.action == tree[step.chosen].action;
      table.add_row(std::to_string(c.action),
                    {static_cast<double>(c.visits), c.value_sum, q, explore, c.score,
                     chosen ? out.glyph("◀ chosen", "<- chosen") : ""});
    }
    out.table(table);
  }
  const int leaf = t.trace.leaf;
  out.line(
      fmt::format("  2. Expansion: the node reached ({}) has unvisited children; one, {} {}, is "
                  "added.",
                  path_name(tree[leaf].parent), mark(tree[leaf].player), tree[leaf].action));
  std::string moves;
  TicTacToe::State s = tree[leaf].state;
  for (Action a : t.trace.rollout) {
    if (!moves.empty()) moves += ", ";
    moves += fmt::format("{} {}", mark(game.current_player(s)), a);
    s = game.apply(s, a);
  }
  const std::string result =
      t.winner == 0 ? "a draw" : fmt::format("{} wins", t.winner == 1 ? 'X' : 'O');
  out.line(fmt::format("  3. Simulation: random moves from there to the end: {} -> {}.",
                       t.trace.rollout.empty() ? std::string("(the game is over)") : moves,
                       result));
  out.print(rl::planning::boards_side_by_side(
      {"the new node\n" + game.render(tree[leaf].state, board_style(out, tree[leaf].action)),
       "end of the rollout\n" + game.render(t.rollout_end, board_style(out))},
      6));
  out.line(
      "  4. Backup: every edge on the path adds 1 to N and the result to W, seen from the player");
  out.line("     who made the move (+1 for the winner's moves, -1 for the loser's, 0 for a draw).");
  rl::text::Table backup;
  backup.title = "Backup, from the new leaf to the root";
  backup.row_label_header = "edge";
  backup.columns = {"made by", "N before", "N after", "W before", "W after", "Q after"};
  backup.precision = {0, 0, 0, 1, 1, 3};
  for (const MctsTrace::Backup& b : t.trace.backup) {
    if (b.node == 0) continue;  // the root is no edge
    const int n_after = b.visits_before + 1;
    const double w_after = b.value_sum_before + b.delta;
    backup.add_row(path_name(b.node),
                   {std::string(1, mark(b.player)), static_cast<double>(b.visits_before),
                    static_cast<double>(n_after), b.value_sum_before, w_after, w_after / n_after});
  }
  out.line();
  out.table(backup);
  out.line(fmt::format("  And the root's visit count goes from {} to {}.", t.warmup, t.warmup + 1));
}

void print_children(rl::cli::Output& out, const Settings& settings) {
  rl::lessons::ChildrenSettings children{.c = settings.c, .seed = out.seed()};
  if (out.quick()) children.budgets.pop_back();
  rl::lessons::print_children_figure(out, rl::lessons::children_figure(children),
                                     settings.tree_depth);
}

}  // namespace

void rl::lessons::print_children_figure(rl::cli::Output& out, const ChildrenFigure& figure,
                                        int tree_depth) {
  const TicTacToe game;
  out.heading("The root's children as the iterations grow",
              "Same position; visits concentrate on the edges 1 3 5 7, the moves that draw");
  for (const rl::lessons::ChildrenSnapshot& snapshot : figure.snapshots) {
    rl::text::Table table;
    table.title = fmt::format("After N = {} iterations (best move: {})", snapshot.iterations,
                              snapshot.best_action);
    table.row_label_header = "O plays";
    table.columns = {"N", "W", "Q", "UCT", "prior", "minimax value"};
    table.precision = {0, 1, 3, 3, 3, 0};
    for (const MctsChildStats& c : snapshot.children) {
      table.add_row(std::to_string(c.action),
                    {static_cast<double>(c.visits), c.value_sum, c.q, score_text(c.score), c.prior,
                     figure.minimax.at(c.action)});
    }
    out.table(table);
  }
  out.heading("The tree", fmt::format("After {} iterations, to depth {}; the 3 most visited "
                                      "children of each node",
                                      figure.snapshots.back().iterations, tree_depth));
  out.print(rl::planning::render_tree(game, figure.tree,
                                      {.depth = tree_depth,
                                       .max_children = 3,
                                       .unicode = out.style().unicode,
                                       .show_prior = false}));
}

namespace {

void print_convergence(rl::cli::Output& out, const Settings& settings) {
  rl::lessons::ConvergenceSettings convergence{
      .c = settings.c, .seeds = out.quick() ? 4 : settings.seeds, .seed = out.seed()};
  if (out.quick()) convergence.budgets = {10, 30, 100, 300, 1000};
  const rl::lessons::ConvergenceFigure figure = rl::lessons::convergence_figure(convergence);
  const int seeds = convergence.seeds;
  out.heading("Convergence to the minimax answer",
              fmt::format("{} independent searches per budget; a move is right when its minimax "
                          "value is 0 (an edge)",
                          seeds));
  rl::text::Table table;
  table.title = "Move choice against the budget";
  table.row_label_header = "iterations";
  table.columns = {"right move %", "mean Q of the move", "minimax value"};
  table.precision = {1, 3, 0};
  std::vector<double> xs;
  std::vector<double> right;
  for (const rl::lessons::ConvergenceRow& row : figure.rows) {
    xs.push_back(row.iterations);
    right.push_back(100.0 * row.right / seeds);
    table.add_row(std::to_string(row.iterations), {right.back(), row.mean_q, 0.0});
  }
  out.table(table);
  out.chart({{.name = "right move %", .y = right, .x = xs}},
            {.title = "MCTS picks a drawing move more often as the budget grows",
             .x_label = "iterations (log)",
             .y_label = "%",
             .width = 80,
             .height = 10,
             .log_x = true,
             .y_min = 0,
             .y_max = 100});
  out.line(
      "  Q of the chosen move tends to the minimax value 0 only slowly: it averages the random");
  out.line("  rollouts of every visit, the early exploratory ones included.");
}

void print_puct(rl::cli::Output& out) {
  out.heading("AlphaZero's selection: PUCT with priors",
              "Every leaf is scored by an evaluator that also gives prior probabilities P(s,a)");
  out.formula(fmt::format("PUCT(s,a) = Q(s,a) + C(s) {0} P(s,a) {0} sqrt(N(s)) / (1 + N(s,a))",
                          out.glyph("·", "*")));
  out.formula("C(s) = log((1 + N(s) + c_base) / c_base) + c_init,   c_base = 19652, c_init = 1.25");
  const int iterations = out.quick() ? 300 : 2000;
  const rl::lessons::PuctFigure figure =
      rl::lessons::puct_figure({.iterations = iterations, .seed = out.seed()});
  rl::text::Table table;
  table.title = fmt::format("Empty board after {} PUCT iterations (C(s) = {:.4f})", iterations,
                            figure.exploration_rate);
  table.row_label_header = "X plays";
  table.columns = {"prior P", "N", "Q", "PUCT"};
  table.precision = {3, 0, 3, 3};
  for (const MctsChildStats& c : figure.result.children) {
    table.add_row(std::to_string(c.action), {c.prior, static_cast<double>(c.visits), c.q, c.score});
  }
  out.table(table);
  out.line("  Unvisited children are not tried first as in UCT: the prior decides which ones get");
  out.line("  looked at, and N(s,a) in the denominator hands the visits on as Q takes over.");
}

std::string plan_picture(rl::cli::Output& out, const rl::mdp::FiniteMdp& mdp,
                         const rl::lessons::GridPlan& plan, const std::string& title) {
  std::vector<std::vector<Action>> chosen(plan.first_action.size());
  for (std::size_t s = 0; s < chosen.size(); ++s) {
    if (plan.first_action[s] >= 0) chosen[s] = {plan.first_action[s]};
  }
  const std::vector<std::uint16_t> arrows = rl::cli::arrows_on_grid(mdp, chosen);
  return out.policy_grid_block(rl::cli::grid_shape(mdp), arrows, title,
                               rl::cli::policy_cells(mdp, arrows));
}

void print_gridworld(rl::cli::Output& out) {
  const int iterations = out.quick() ? 200 : 1000;
  const rl::lessons::GridworldFigure figure = rl::lessons::gridworld_figure(iterations, out.seed());
  const rl::lessons::GridPlan& a = figure.small;
  const rl::lessons::GridPlan& b = figure.maze;
  out.heading("MCTS with a simulator: planning in gridworlds",
              fmt::format("One agent; in every state {} iterations on a copy of the model, random "
                          "rollouts of up to 60 steps",
                          iterations));
  out.print(rl::planning::boards_side_by_side(
      {plan_picture(out, rl::mdp::small_gridworld_4_1(), a, "S&B Ex. 4.1: -1 a step"),
       plan_picture(out, rl::mdp::dyna_maze(), b, "Dyna maze (S&B Ex. 8.1): +1 at G")},
      4));
  rl::text::Table plans;  // one row per planned grid, for the CSV
  plans.title = "MCTS with a simulator: each gridworld";
  plans.row_label_header = "gridworld";
  plans.columns = {"states planned", "first actions on a shortest path", "steps from S to G"};
  plans.add_row("S&B Ex. 4.1", {static_cast<double>(a.states), static_cast<double>(a.optimal),
                                static_cast<double>(a.steps_from_start)});
  plans.add_row("Dyna maze", {static_cast<double>(b.states), static_cast<double>(b.optimal),
                              static_cast<double>(b.steps_from_start)});
  out.csv(plans.title, rl::text::to_csv(plans));
  out.line(
      fmt::format("  First actions on a shortest path: {} of {} states in the 4x4 gridworld "
                  "(c = 10),",
                  a.optimal, a.states));
  out.line(
      fmt::format("  {} of {} in the maze (c = 0.5). Acting by planning again at every step "
                  "goes from S to G in",
                  b.optimal, b.states));
  out.line(
      fmt::format("  {} steps in the maze (the shortest path has 14). A random rollout is a "
                  "noisy estimate (a",
                  b.steps_from_start));
  out.line(
      "  random walk's length varies a lot, and in the maze it rarely reaches G at all), so with");
  out.line(
      "  this budget some states settle for a detour: more iterations or a better rollout policy");
  out.line("  would fix them.");
}

void print_tournaments(rl::cli::Output& out, const Settings& settings) {
  const int games = out.quick() ? 2 : settings.games;
  out.heading("Tournaments",
              fmt::format("{} games per pairing, the first move alternating; results "
                          "from the first-named player's side",
                          games));
  rl::text::Table table;
  table.title = "Wins, draws and losses";
  table.row_label_header = "game";
  table.columns = {"player A", "player B", "A wins", "draws", "A losses", "A score %"};
  table.precision = {0, 0, 0, 0, 0, 1};
  auto add = [&](const std::string& game_name, const std::vector<rl::planning::MatchResult>& ms) {
    for (const rl::planning::MatchResult& m : ms) {
      table.add_row(game_name,
                    {m.a_name, m.b_name, static_cast<double>(m.wins), static_cast<double>(m.draws),
                     static_cast<double>(m.losses), 100.0 * m.score()});
    }
  };
  add("tic-tac-toe",
      rl::lessons::tic_tac_toe_tournament({.c = settings.c, .games = games, .seed = out.seed()}));
  add("connect four",
      rl::lessons::connect_four_tournament({.games = std::max(2, games / 2),
                                            .strong_iterations = out.quick() ? 300 : 2000,
                                            .weak_iterations = out.quick() ? 30 : 200,
                                            .seed = out.seed()}));
  out.table(table);
  out.line("  alpha-beta d=4 on Connect Four scores its leaves with a window-counting heuristic.");
}

template <class G>
int play(const G& game, rl::planning::Bot<G>& bot, const Settings& settings, rl::cli::Output& out) {
  rl::Rng rng = rl::make_rng(out.seed(), 99);
  const BoardStyle style{.unicode = out.style().unicode, .color = out.style().color};
  std::cout.flush();
  rl::planning::play_in_terminal<G>(
      game, bot, !settings.second, std::cin, std::cout, rng,
      [&](const typename G::State& s) { return game.render(s, style); });
  return 0;
}

// The bot named by --bot on `game`; make_alpha_beta builds the game's alpha-beta bot.
template <class G, class MakeAlphaBeta>
int play_bot(const G& game, MakeAlphaBeta make_alpha_beta, const Settings& settings,
             rl::cli::Output& out) {
  using namespace rl::planning;
  if (settings.bot == "random") {
    RandomBot<G> bot(game);
    return play(game, bot, settings, out);
  }
  if (settings.bot == "alpha-beta") {
    auto bot = make_alpha_beta();
    return play(game, bot, settings, out);
  }
  MctsBot<G> bot(game, MctsOptions{.uct_c = settings.c, .iterations = settings.iterations});
  return play(game, bot, settings, out);
}

int run_play(const Settings& settings, rl::cli::Output& out) {
  using namespace rl::planning;
  if (settings.game == "tic-tac-toe") {
    const TicTacToe game;
    return play_bot(
        game, [&] { return AlphaBetaBot<TicTacToe>(game, {.tt_log2_size = 16}); }, settings, out);
  }
  const ConnectFour game;
  auto alpha_beta = [&] {
    return AlphaBetaBot<ConnectFour, HeuristicEvaluation<ConnectFour>>(
        game, {.depth = 6, .tt_log2_size = 20}, HeuristicEvaluation<ConnectFour>{&game});
  };
  return play_bot(game, alpha_beta, settings, out);
}

int run_mcts(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-mcts",
                         "Monte Carlo tree search: the four steps traced, convergence, PUCT, "
                         "planning in a gridworld, tournaments");
  Settings settings;
  app.add_real("--c", settings.c, "UCT exploration constant c", 0.0, 100.0);
  app.add_count("--tree-depth", settings.tree_depth, "Depth of the printed tree", 1, 9);
  app.add_count("--games", settings.games, "Games per tournament pairing", 1, 10000);
  app.add_count("--seeds", settings.seeds, "Searches per budget in the convergence table", 1,
                10000);
  app.add_flag("--play", settings.play, "Play against a bot in the terminal instead");
  app.add_choice("--game", settings.game, "Game for --play", {"tic-tac-toe", "connect-four"});
  app.add_choice("--bot", settings.bot, "Opponent for --play", {"mcts", "alpha-beta", "random"});
  app.add_count("--iterations", settings.iterations, "MCTS iterations per move with --play", 1,
                10'000'000);
  app.add_flag("--second", settings.second, "With --play: the bot moves first");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (settings.play) return run_play(settings, out);

  print_trace(out, settings);
  out.pause("one iteration");
  print_children(out, settings);
  out.pause("children");
  print_convergence(out, settings);
  out.pause("convergence");
  print_puct(out);
  out.pause("PUCT");
  print_gridworld(out);
  out.pause("gridworld");
  print_tournaments(out, settings);
  out.notice(
      "MCTS never enumerates the tree: the UCT rule spends iterations on the moves that look "
      "best while still sampling the others (the sqrt(ln N / n) term), so it is the visit counts, "
      "more than the noisy Q values, that converge to the minimax choice. With a thousand random "
      "rollouts a move it rarely loses at tic-tac-toe, yet against perfect play an occasional "
      "loss shows that a budget is not a proof; on Connect Four, with no evaluation function of "
      "its own, it holds its own against a shallow alpha-beta that has one.");
  return 0;
}

// The tour's picture: the position of the lesson (X corner, O centre, X opposite corner) and the
// top of UCT's tree after 2000 iterations: the visits go to the edges, the moves that draw.
void preview_mcts(rl::cli::Output& out) {
  using namespace rl::planning;
  const TicTacToe game;
  const TicTacToe::State root = rl::lessons::mcts_lesson_position();
  Mcts<TicTacToe> mcts(game, {});
  mcts.set_root(root);
  rl::Rng rng = rl::make_rng(out.seed(), 2);
  for (int i = 0; i < 2000; ++i) mcts.iterate(rng);
  const std::string board = game.render(root, board_style(out));
  const std::string tree = render_tree(
      game, mcts.tree(), {.depth = 1, .max_children = 4, .unicode = out.style().unicode});
  out.print(boards_side_by_side({board, "UCT after 2000 iterations, O to move:\n" + tree}, 4));
}

const rl::cli::Registrar registrar{{.name = "lesson-mcts",
                                    .summary = "Monte Carlo tree search: UCT in four steps, "
                                               "PUCT, tournaments",
                                    .figure = "course lectures: MCTS, AlphaZero; S&B 8.11",
                                    .run = run_mcts,
                                    .order = 61,
                                    .preview = preview_mcts}};

}  // namespace

namespace rl::lessons {

namespace {

// Priors from a tiny "policy": each cell in proportion to the lines through it (corners 3,
// edges 2, centre 4); the value comes from one random rollout, as in AlphaGo's mix.
class LinePriors {
 public:
  double evaluate(const TicTacToe& game, const TicTacToe::State& s, std::span<const Action> legal,
                  std::span<double> priors, rl::Rng& rng) {
    static constexpr double kLines[9] = {3, 2, 3, 2, 4, 2, 3, 2, 3};
    double total = 0.0;
    for (Action a : legal) total += kLines[a];
    for (std::size_t k = 0; k < priors.size(); ++k) priors[k] = kLines[legal[k]] / total;
    return rollout_.evaluate(game, s, legal, {}, rng);
  }

 private:
  rl::planning::RolloutEvaluator<> rollout_;
};

}  // namespace

TicTacToe::State mcts_lesson_position() {
  return planning::play_sequence(TicTacToe{}, {0, 4, 8});
}

std::map<Action, double> minimax_move_values(const TicTacToe::State& state) {
  std::map<Action, double> values;
  for (const planning::ActionValue& av : planning::minimax(TicTacToe{}, state).root_values) {
    values[av.action] = av.value;
  }
  return values;
}

TracedIteration traced_iteration(const TraceSettings& settings) {
  const TicTacToe game;
  TracedIteration t;
  t.root = mcts_lesson_position();
  t.warmup = settings.warmup;
  planning::RolloutEvaluator<> evaluator;
  evaluator.set_recording(true);
  Mcts<TicTacToe> mcts(game, {.uct_c = settings.c}, evaluator);
  mcts.set_root(t.root);
  Rng rng = make_rng(settings.seed, 1);
  for (int i = 0; i < settings.warmup; ++i) mcts.iterate(rng);
  mcts.iterate(rng, &t.trace);
  t.tree = mcts.tree();
  t.rollout_end = t.tree[t.trace.leaf].state;
  for (Action a : t.trace.rollout) t.rollout_end = game.apply(t.rollout_end, a);
  t.winner = game.winner(t.rollout_end);
  return t;
}

ChildrenFigure children_figure(const ChildrenSettings& settings) {
  const TicTacToe game;
  ChildrenFigure figure;
  figure.minimax = minimax_move_values(settings.root);
  Mcts<TicTacToe> mcts(game, {.uct_c = settings.c});
  mcts.set_root(settings.root);
  Rng rng = make_rng(settings.seed, 2);
  int done = 0;
  for (int budget : settings.budgets) {
    for (; done < budget; ++done) mcts.iterate(rng);
    ChildrenSnapshot snapshot{
        .iterations = budget, .best_action = mcts.best_action(), .children = mcts.root_children()};
    std::sort(snapshot.children.begin(), snapshot.children.end(),
              [](const MctsChildStats& a, const MctsChildStats& b) { return a.action < b.action; });
    figure.snapshots.push_back(std::move(snapshot));
  }
  figure.tree = mcts.tree();
  return figure;
}

ConvergenceFigure convergence_figure(const ConvergenceSettings& settings) {
  const TicTacToe game;
  ConvergenceFigure figure;
  figure.minimax = minimax_move_values(settings.root);
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& [action, value] : figure.minimax) best = std::max(best, value);
  for (int budget : settings.budgets) {
    ConvergenceRow row;
    row.iterations = budget;
    for (int k = 0; k < settings.seeds; ++k) {
      Mcts<TicTacToe> mcts(game, {.uct_c = settings.c, .iterations = budget});
      mcts.set_root(settings.root);
      Rng rng = make_rng(settings.seed, static_cast<std::uint64_t>(1000 * budget + k));
      const planning::MctsResult r = mcts.search(rng);
      row.choices.push_back(r.best_action);
      row.right += figure.minimax.at(r.best_action) == best ? 1 : 0;
      row.mean_q += r.value / settings.seeds;
    }
    figure.rows.push_back(std::move(row));
  }
  return figure;
}

PuctFigure puct_figure(const PuctSettings& settings) {
  const TicTacToe game;
  Mcts<TicTacToe, LinePriors> mcts(
      game, {.selection = planning::MctsSelection::Puct, .iterations = settings.iterations});
  mcts.set_root(settings.root);
  Rng rng = make_rng(settings.seed, 3);
  PuctFigure figure;
  figure.result = mcts.search(rng);
  figure.exploration_rate = planning::puct_exploration_rate(
      figure.result.root_visits, mcts.options().c_base, mcts.options().c_init);
  return figure;
}

GridPlan plan_grid(const mdp::FiniteMdp& mdp, const GridPlanSettings& settings) {
  using planning::FiniteMdpSimulator;
  planning::EnvironmentMcts<FiniteMdpSimulator> mcts({.gamma = settings.gamma,
                                                      .uct_c = settings.c,
                                                      .iterations = settings.iterations,
                                                      .max_depth = settings.max_depth});
  Rng rng = make_rng(settings.seed, settings.stream);
  const std::vector<int> dist = mdp::steps_to_terminal(mdp);
  GridPlan plan;
  plan.first_action.assign(static_cast<std::size_t>(mdp.num_states()), -1);
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s)) continue;
    const Action a = mcts.search(FiniteMdpSimulator(mdp, s), s, rng).best_action;
    plan.first_action[static_cast<std::size_t>(s)] = a;
    ++plan.states;
    const auto next = static_cast<std::size_t>(mdp.outcomes(s, a)[0].next);
    if (dist[next] + 1 == dist[static_cast<std::size_t>(s)]) ++plan.optimal;
  }
  // Acting: plan, take the action, plan again from where it leads.
  plan.start = settings.start;
  for (State t = 0; settings.start < 0 && t < mdp.num_states(); ++t) {
    if (mdp.start_distribution()[t] > 0) plan.start = t;
  }
  State s = plan.start;
  FiniteMdpSimulator world(mdp, s);
  while (!mdp.is_terminal(s) && plan.steps_from_start < 200) {
    s = world.step(mcts.search(FiniteMdpSimulator(mdp, s), s, rng).best_action, rng).next;
    ++plan.steps_from_start;
  }
  return plan;
}

GridworldFigure gridworld_figure(int iterations, std::uint64_t seed) {
  GridworldFigure figure;
  figure.iterations = iterations;
  figure.small =
      plan_grid(mdp::small_gridworld_4_1(),
                {.gamma = 1.0, .c = 10.0, .iterations = iterations, .seed = seed, .stream = 4});
  figure.maze =
      plan_grid(mdp::dyna_maze(),
                {.gamma = 0.95, .c = 0.5, .iterations = iterations, .seed = seed, .stream = 5});
  return figure;
}

std::vector<planning::MatchResult> tic_tac_toe_tournament(
    const TicTacToeTournamentSettings& settings) {
  using namespace rl::planning;
  const TicTacToe game;
  const std::uint64_t seed = derive_seed(settings.seed, 5);
  const int games = settings.games;
  MctsBot<TicTacToe> strong(game, {.uct_c = settings.c, .iterations = settings.strong_iterations});
  MctsBot<TicTacToe> weak(game, {.uct_c = settings.c, .iterations = settings.weak_iterations});
  AlphaBetaBot<TicTacToe> perfect(game, {.tt_log2_size = 16});
  RandomBot<TicTacToe> random(game);
  return {play_match<TicTacToe>(game, strong, random, games, seed),
          play_match<TicTacToe>(game, weak, random, games, seed + 1),
          play_match<TicTacToe>(game, strong, perfect, games, seed + 2),
          play_match<TicTacToe>(game, weak, strong, games, seed + 3),
          play_match<TicTacToe>(game, perfect, random, games, seed + 4)};
}

std::vector<planning::MatchResult> connect_four_tournament(
    const ConnectFourTournamentSettings& settings) {
  using namespace rl::planning;
  const ConnectFour game;
  const std::uint64_t seed = derive_seed(settings.seed, 5) + 5;
  const int games = settings.games;
  MctsBot<ConnectFour> strong(game, {.iterations = settings.strong_iterations});
  MctsBot<ConnectFour> weak(game, {.iterations = settings.weak_iterations});
  AlphaBetaBot<ConnectFour, HeuristicEvaluation<ConnectFour>> ab(
      game, {.depth = settings.alpha_beta_depth, .tt_log2_size = 16},
      HeuristicEvaluation<ConnectFour>{&game});
  RandomBot<ConnectFour> random(game);
  return {play_match<ConnectFour>(game, strong, random, games, seed),
          play_match<ConnectFour>(game, strong, ab, games, seed + 1),
          play_match<ConnectFour>(game, weak, strong, games, seed + 2),
          play_match<ConnectFour>(game, ab, random, games, seed + 3)};
}

}  // namespace rl::lessons
