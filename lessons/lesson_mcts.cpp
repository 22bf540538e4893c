// lesson-mcts: Monte Carlo tree search in the lectures' four steps.
//
// Sections: one iteration traced on a tic-tac-toe position (selection with the UCT numbers,
// expansion, the rollout's moves, the backup of N, W and Q on every edge); the root's children
// after 10 ... 10000 iterations; the tree to a chosen depth; how the move choice converges to the
// minimax answer; AlphaZero's PUCT with priors; MCTS planning in a gridworld through a simulator;
// tournaments against alpha-beta and random play. --play: play against a bot in the terminal.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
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
#include "planning/clock.hpp"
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

// X took a corner, O the centre, X the opposite corner: O must take an edge (a corner loses).
TicTacToe::State lesson_position(const TicTacToe& game) {
  return rl::planning::play_sequence(game, {0, 4, 8});
}

std::string score_text(double score) {
  return std::isinf(score) ? "inf" : fmt::format("{:.3f}", score);
}

void trace_one_iteration(rl::cli::Output& out, const Settings& settings) {
  using namespace rl::planning;
  const TicTacToe game;
  const TicTacToe::State root = lesson_position(game);
  out.heading("MCTS in four steps: one iteration, traced",
              "Tic-tac-toe, O to move; W counts wins (+1) and losses (-1) for the player who "
              "made the move");
  out.formula(
      fmt::format("UCT(s,a) = Q(s,a) + c {} sqrt( ln N(s) / N(s,a) ),   Q = W / N,   c = {:.3f}",
                  out.glyph("·", "*"), settings.c));
  out.print(game.render(root, board_style(out)));
  RolloutEvaluator<> evaluator;
  evaluator.set_recording(true);
  Mcts<TicTacToe> mcts(game, {.uct_c = settings.c}, evaluator);
  mcts.set_root(root);
  rl::Rng rng = rl::make_rng(out.seed(), 1);
  const int warmup = 40;
  for (int i = 0; i < warmup; ++i) mcts.iterate(rng);
  out.line(
      fmt::format("  After {} iterations the root's children have all been visited; "
                  "iteration {} goes like this.",
                  warmup, warmup + 1));
  MctsTrace trace;
  mcts.iterate(rng, &trace);
  const auto& tree = mcts.tree();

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
  for (const MctsTrace::Selection& step : trace.selection) {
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
  const int leaf = trace.leaf;
  out.line(
      fmt::format("  2. Expansion: the node reached ({}) has unvisited children; one, {} {}, is "
                  "added.",
                  path_name(tree[leaf].parent), mark(tree[leaf].player), tree[leaf].action));
  std::string moves;
  TicTacToe::State s = tree[leaf].state;
  for (Action a : trace.rollout) {
    moves += fmt::format("{} {}, ", mark(game.current_player(s)), a);
    s = game.apply(s, a);
  }
  const int w = game.winner(s);
  const std::string result = w == 0 ? "a draw" : fmt::format("{} wins", w == 1 ? 'X' : 'O');
  if (moves.size() >= 2) moves.resize(moves.size() - 2);
  out.line(fmt::format("  3. Simulation: random moves from there to the end: {} -> {}.",
                       trace.rollout.empty() ? std::string("(the game is over)") : moves, result));
  out.print(boards_side_by_side(
      {"the new node\n" + game.render(tree[leaf].state, board_style(out, tree[leaf].action)),
       "end of the rollout\n" + game.render(s, board_style(out))},
      6));
  out.line(
      "  4. Backup: every edge on the path adds 1 to N and the result to W, seen from the player");
  out.line("     who made the move (+1 for the winner's moves, -1 for the loser's, 0 for a draw).");
  rl::text::Table backup;
  backup.title = "Backup, from the new leaf to the root";
  backup.row_label_header = "edge";
  backup.columns = {"made by", "N before", "N after", "W before", "W after", "Q after"};
  backup.precision = {0, 0, 0, 1, 1, 3};
  for (const MctsTrace::Backup& b : trace.backup) {
    if (b.node == 0) continue;  // the root is no edge
    const int n_after = b.visits_before + 1;
    const double w_after = b.value_sum_before + b.delta;
    backup.add_row(path_name(b.node),
                   {std::string(1, mark(b.player)), static_cast<double>(b.visits_before),
                    static_cast<double>(n_after), b.value_sum_before, w_after, w_after / n_after});
  }
  out.line();
  out.table(backup);
  out.line(fmt::format("  And the root's visit count goes from {} to {}.", warmup, warmup + 1));
}

std::map<Action, double> exact_values(const TicTacToe& game, const TicTacToe::State& s) {
  std::map<Action, double> values;
  for (const rl::planning::ActionValue& av : rl::planning::minimax(game, s).root_values) {
    values[av.action] = av.value;
  }
  return values;
}

void children_tables(rl::cli::Output& out, const Settings& settings) {
  const TicTacToe game;
  const TicTacToe::State root = lesson_position(game);
  const std::map<Action, double> exact = exact_values(game, root);
  out.heading("The root's children as the iterations grow",
              "Same position; visits concentrate on the edges 1 3 5 7, the moves that draw");
  Mcts<TicTacToe> mcts(game, {.uct_c = settings.c});
  mcts.set_root(root);
  rl::Rng rng = rl::make_rng(out.seed(), 2);
  std::vector<int> budgets = {10, 100, 1000, 10000};
  if (out.quick()) budgets.pop_back();
  int done = 0;
  for (int budget : budgets) {
    for (; done < budget; ++done) mcts.iterate(rng);
    rl::text::Table table;
    table.title =
        fmt::format("After N = {} iterations (best move: {})", budget, mcts.best_action());
    table.row_label_header = "O plays";
    table.columns = {"N", "W", "Q", "UCT", "prior", "minimax value"};
    table.precision = {0, 1, 3, 3, 3, 0};
    std::vector<MctsChildStats> children = mcts.root_children();
    std::sort(children.begin(), children.end(),
              [](const MctsChildStats& a, const MctsChildStats& b) { return a.action < b.action; });
    for (const MctsChildStats& c : children) {
      table.add_row(std::to_string(c.action), {static_cast<double>(c.visits), c.value_sum, c.q,
                                               score_text(c.score), c.prior, exact.at(c.action)});
    }
    out.table(table);
  }
  out.heading("The tree", fmt::format("After {} iterations, to depth {}; the 3 most visited "
                                      "children of each node",
                                      done, settings.tree_depth));
  out.print(rl::planning::render_tree(game, mcts.tree(),
                                      {.depth = settings.tree_depth,
                                       .max_children = 3,
                                       .unicode = out.style().unicode,
                                       .show_prior = false}));
}

void convergence(rl::cli::Output& out, const Settings& settings) {
  const TicTacToe game;
  const TicTacToe::State root = lesson_position(game);
  const std::map<Action, double> exact = exact_values(game, root);
  const int seeds = out.quick() ? 4 : settings.seeds;
  out.heading("Convergence to the minimax answer",
              fmt::format("{} independent searches per budget; a move is right when its minimax "
                          "value is 0 (an edge)",
                          seeds));
  std::vector<int> budgets = {10, 30, 100, 300, 1000, 3000, 10000};
  if (out.quick()) budgets = {10, 30, 100, 300, 1000};
  rl::text::Table table;
  table.title = "Move choice against the budget";
  table.row_label_header = "iterations";
  table.columns = {"right move %", "mean Q of the move", "minimax value"};
  table.precision = {1, 3, 0};
  std::vector<double> xs;
  std::vector<double> right;
  for (int budget : budgets) {
    int ok = 0;
    double q = 0.0;
    for (int k = 0; k < seeds; ++k) {
      Mcts<TicTacToe> mcts(game, {.uct_c = settings.c, .iterations = budget});
      mcts.set_root(root);
      rl::Rng rng = rl::make_rng(out.seed(), static_cast<std::uint64_t>(1000 * budget + k));
      const rl::planning::MctsResult r = mcts.search(rng);
      ok += exact.at(r.best_action) == 0.0 ? 1 : 0;
      q += r.value / seeds;
    }
    xs.push_back(budget);
    right.push_back(100.0 * ok / seeds);
    table.add_row(std::to_string(budget), {100.0 * ok / seeds, q, 0.0});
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

void puct(rl::cli::Output& out) {
  using namespace rl::planning;
  const TicTacToe game;
  out.heading("AlphaZero's selection: PUCT with priors",
              "Every leaf is scored by an evaluator that also gives prior probabilities P(s,a)");
  out.formula(fmt::format("PUCT(s,a) = Q(s,a) + C(s) {0} P(s,a) {0} sqrt(N(s)) / (1 + N(s,a))",
                          out.glyph("·", "*")));
  out.formula("C(s) = log((1 + N(s) + c_base) / c_base) + c_init,   c_base = 19652, c_init = 1.25");
  const int iterations = out.quick() ? 300 : 2000;
  Mcts<TicTacToe, LinePriors> mcts(game,
                                   {.selection = MctsSelection::Puct, .iterations = iterations});
  mcts.set_root(game.initial_state());
  rl::Rng rng = rl::make_rng(out.seed(), 3);
  const MctsResult r = mcts.search(rng);
  rl::text::Table table;
  table.title = fmt::format("Empty board after {} PUCT iterations (C(s) = {:.4f})", iterations,
                            puct_exploration_rate(r.root_visits, 19652.0, 1.25));
  table.row_label_header = "X plays";
  table.columns = {"prior P", "N", "Q", "PUCT"};
  table.precision = {3, 0, 3, 3};
  for (const MctsChildStats& c : r.children) {
    table.add_row(std::to_string(c.action), {c.prior, static_cast<double>(c.visits), c.q, c.score});
  }
  out.table(table);
  out.line("  Unvisited children are not tried first as in UCT: the prior decides which ones get");
  out.line("  looked at, and N(s,a) in the denominator hands the visits on as Q takes over.");
}

struct GridPlan {
  std::string picture;
  int optimal = 0;
  int states = 0;
  int steps_from_start = 0;
};

// Plans the first action in every state with MCTS; counts those on a shortest path.
// c is in the units of the returns.
GridPlan plan_grid(rl::cli::Output& out, const rl::mdp::FiniteMdp& mdp, double gamma, double c,
                   int iterations, const std::string& title, std::uint64_t stream) {
  using namespace rl::planning;
  EnvironmentMcts<FiniteMdpSimulator> mcts(
      {.gamma = gamma, .uct_c = c, .iterations = iterations, .max_depth = 60});
  rl::Rng rng = rl::make_rng(out.seed(), stream);
  const std::vector<int> dist = rl::mdp::steps_to_terminal(mdp);
  GridPlan plan;
  std::vector<std::vector<Action>> chosen(static_cast<std::size_t>(mdp.num_states()));
  for (rl::State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s)) continue;
    const Action a = mcts.search(FiniteMdpSimulator(mdp, s), s, rng).best_action;
    chosen[static_cast<std::size_t>(s)] = {a};
    ++plan.states;
    const auto next = static_cast<std::size_t>(mdp.outcomes(s, a)[0].next);
    if (dist[next] + 1 == dist[static_cast<std::size_t>(s)]) ++plan.optimal;
  }
  const std::vector<std::uint16_t> arrows = rl::cli::arrows_on_grid(mdp, chosen);
  plan.picture = out.policy_grid_block(rl::cli::grid_shape(mdp), arrows, title,
                                       rl::cli::policy_cells(mdp, arrows));
  // Acting: plan, take the action, plan again from where it leads.
  rl::State s = 0;
  for (rl::State t = 0; t < mdp.num_states(); ++t) {
    if (mdp.start_distribution()[t] > 0) s = t;
  }
  FiniteMdpSimulator world(mdp, s);
  while (!mdp.is_terminal(s) && plan.steps_from_start < 200) {
    s = world.step(mcts.search(FiniteMdpSimulator(mdp, s), s, rng).best_action, rng).next;
    ++plan.steps_from_start;
  }
  return plan;
}

void gridworld(rl::cli::Output& out) {
  const int iterations = out.quick() ? 200 : 1000;
  out.heading("MCTS with a simulator: planning in gridworlds",
              fmt::format("One agent; in every state {} iterations on a copy of the model, random "
                          "rollouts of up to 60 steps",
                          iterations));
  const rl::mdp::FiniteMdp small = rl::mdp::small_gridworld_4_1();
  const rl::mdp::FiniteMdp maze = rl::mdp::dyna_maze();
  const GridPlan a = plan_grid(out, small, 1.0, 10.0, iterations, "S&B Ex. 4.1: -1 a step", 4);
  const GridPlan b =
      plan_grid(out, maze, 0.95, 0.5, iterations, "Dyna maze (S&B Ex. 8.1): +1 at G", 5);
  out.print(rl::planning::boards_side_by_side({a.picture, b.picture}, 4));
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

void tournaments(rl::cli::Output& out, const Settings& settings) {
  using namespace rl::planning;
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
  auto add = [&](const std::string& game_name, const MatchResult& m) {
    table.add_row(game_name,
                  {m.a_name, m.b_name, static_cast<double>(m.wins), static_cast<double>(m.draws),
                   static_cast<double>(m.losses), 100.0 * m.score()});
  };
  const std::uint64_t seed = rl::derive_seed(out.seed(), 5);
  {
    const TicTacToe game;
    MctsBot<TicTacToe> mcts1000(game, {.uct_c = settings.c, .iterations = 1000});
    MctsBot<TicTacToe> mcts100(game, {.uct_c = settings.c, .iterations = 100});
    AlphaBetaBot<TicTacToe> perfect(game, {.tt_log2_size = 16});
    RandomBot<TicTacToe> random(game);
    add("tic-tac-toe", play_match<TicTacToe>(game, mcts1000, random, games, seed));
    add("tic-tac-toe", play_match<TicTacToe>(game, mcts100, random, games, seed + 1));
    add("tic-tac-toe", play_match<TicTacToe>(game, mcts1000, perfect, games, seed + 2));
    add("tic-tac-toe", play_match<TicTacToe>(game, mcts100, mcts1000, games, seed + 3));
    add("tic-tac-toe", play_match<TicTacToe>(game, perfect, random, games, seed + 4));
  }
  {
    const ConnectFour game;
    const int c4_games = std::max(2, games / 2);
    MctsBot<ConnectFour> mcts(game, {.iterations = out.quick() ? 300 : 2000});
    MctsBot<ConnectFour> mcts_small(game, {.iterations = out.quick() ? 30 : 200});
    AlphaBetaBot<ConnectFour, HeuristicEvaluation<ConnectFour>> ab(
        game, {.depth = 4, .tt_log2_size = 16}, HeuristicEvaluation<ConnectFour>{&game});
    RandomBot<ConnectFour> random(game);
    add("connect four", play_match<ConnectFour>(game, mcts, random, c4_games, seed + 5));
    add("connect four", play_match<ConnectFour>(game, mcts, ab, c4_games, seed + 6));
    add("connect four", play_match<ConnectFour>(game, mcts_small, mcts, c4_games, seed + 7));
    add("connect four", play_match<ConnectFour>(game, ab, random, c4_games, seed + 8));
  }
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

int run_play(const Settings& settings, rl::cli::Output& out) {
  using namespace rl::planning;
  const MctsOptions options{.uct_c = settings.c, .iterations = settings.iterations};
  if (settings.game == "tic-tac-toe") {
    const TicTacToe game;
    if (settings.bot == "random") {
      RandomBot<TicTacToe> bot(game);
      return play(game, bot, settings, out);
    }
    if (settings.bot == "alpha-beta") {
      AlphaBetaBot<TicTacToe> bot(game, {.tt_log2_size = 16});
      return play(game, bot, settings, out);
    }
    MctsBot<TicTacToe> bot(game, options);
    return play(game, bot, settings, out);
  }
  const ConnectFour game;
  if (settings.bot == "random") {
    RandomBot<ConnectFour> bot(game);
    return play(game, bot, settings, out);
  }
  if (settings.bot == "alpha-beta") {
    AlphaBetaBot<ConnectFour, HeuristicEvaluation<ConnectFour>> bot(
        game, {.depth = 6, .tt_log2_size = 20}, HeuristicEvaluation<ConnectFour>{&game});
    return play(game, bot, settings, out);
  }
  MctsBot<ConnectFour> bot(game, options);
  return play(game, bot, settings, out);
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

  trace_one_iteration(out, settings);
  out.pause("one iteration");
  children_tables(out, settings);
  out.pause("children");
  convergence(out, settings);
  out.pause("convergence");
  puct(out);
  out.pause("PUCT");
  gridworld(out);
  out.pause("gridworld");
  tournaments(out, settings);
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
  const TicTacToe::State root = lesson_position(game);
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
