// lesson-minimax: game-tree search on tic-tac-toe and small Connect Four boards.
//
// Sections: tic-tac-toe solved from the empty board (the value of every first move, and the nodes
// minimax, negamax and alpha-beta with and without a transposition table and move ordering visit);
// the principal variation as boards; the lectures' game-tree complexity ladder; the size of the
// tic-tac-toe and Connect Four trees ply by ply (nodes, positions, outcomes); depth-limited
// minimax with Monte Carlo rollout leaves (--depth); small Connect Four boards solved exactly.
// --play: play against a bot in the terminal.
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/core.h>

#include "core/rng.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/lesson_minimax.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/table.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/clock.hpp"
#include "planning/connect_four.hpp"
#include "planning/minimax.hpp"
#include "planning/negamax.hpp"
#include "planning/perft.hpp"
#include "planning/play.hpp"
#include "planning/render.hpp"
#include "planning/tic_tac_toe.hpp"

namespace {

// Counts the tree of `game` from its initial state to `max_ply` plies: paths and outcomes by
// perft, distinct positions by a breadth-first walk. A position of ply d has d marks or stones, so
// positions of different plies always differ and each layer is deduplicated on its own.
template <class G>
rl::lessons::GameTreeSize count_game_tree(const G& game, const std::string& name, int max_ply) {
  using State = typename G::State;
  const rl::planning::Stopwatch watch;
  const rl::planning::PerftCounts perft = rl::planning::perft(game, game.initial_state(), max_ply);
  rl::lessons::GameTreeSize size;
  size.game = name;
  size.max_ply = max_ply;
  auto hasher = [&game](const State& s) { return static_cast<std::size_t>(game.hash(s)); };
  std::vector<State> layer = {game.initial_state()};
  std::vector<rl::Action> moves;
  for (int d = 0; d <= max_ply; ++d) {
    const auto i = static_cast<std::size_t>(d);
    const rl::lessons::PlyCount row{
        .ply = d,
        .nodes = perft.nodes[i],
        .positions = static_cast<long long>(layer.size()),
        .games = perft.games[i],
        .first_wins = perft.first_wins[i],
        .second_wins = perft.second_wins[i],
        .draws = perft.games[i] - perft.first_wins[i] - perft.second_wins[i]};
    size.plies.push_back(row);
    size.total_nodes += row.nodes;
    size.total_positions += row.positions;
    size.total_games += row.games;
    size.first_wins += row.first_wins;
    size.second_wins += row.second_wins;
    size.draws += row.draws;
    if (d == max_ply) break;
    std::unordered_set<State, decltype(hasher)> next(layer.size() * 8 + 16, hasher);
    for (const State& s : layer) {
      game.legal_actions(s, moves);  // none when s is terminal
      for (const rl::Action a : moves) next.insert(game.apply(s, a));
    }
    layer.assign(next.begin(), next.end());
  }
  size.complete = size.plies.back().nodes == size.plies.back().games;
  size.seconds = watch.seconds();
  return size;
}

}  // namespace

namespace rl::lessons {

using planning::ActionValue;
using planning::SearchResult;
using planning::TicTacToe;

TicTacToeSolution solve_tic_tac_toe(const TicTacToeSettings& settings) {
  using namespace rl::planning;
  const TicTacToe game;
  const TicTacToe::State root = game.initial_state();
  TicTacToeSolution solution;
  // Minimax visits the whole tree and values every root move on the way.
  const SearchResult full = timed([&] { return minimax(game, root); });
  solution.first_moves = full.root_values;
  solution.replies = minimax(game, play_sequence(game, solution.weak_opening)).root_values;
  solution.searches.push_back({"minimax", full});
  solution.searches.push_back({"negamax", timed([&] { return negamax(game, root); })});
  for (const AlphaBetaVariant& variant : settings.alpha_beta) {
    AlphaBeta<TicTacToe> search(game, variant.options);
    SolvedBy solved{variant.name, timed([&] { return search.search(root); })};
    if (search.table() != nullptr)
      solved.tt_entries = static_cast<long long>(search.table()->used());
    solution.searches.push_back(std::move(solved));
  }
  return solution;
}

std::vector<PvMove> principal_variation_boards(const std::vector<Action>& line) {
  const TicTacToe game;
  std::vector<PvMove> moves;
  TicTacToe::State s = game.initial_state();
  for (const Action a : line) {
    const int player = game.current_player(s);
    s = game.apply(s, a);
    moves.push_back({player, a, s});
  }
  return moves;
}

GameTreeSize tic_tac_toe_tree_size() {
  const rl::planning::TicTacToe game;
  return count_game_tree(game, "tic-tac-toe", game.max_game_length());
}

GameTreeSize connect_four_tree_size(int max_ply) {
  const rl::planning::ConnectFour game;
  return count_game_tree(game, "Connect Four 7x6", max_ply);
}

ComplexityLadder complexity_ladder(const GameTreeSize& tic_tac_toe) {
  const long long positions = tic_tac_toe.total_positions;
  const long long games = tic_tac_toe.total_games;
  const double tree = std::log10(static_cast<double>(games));
  ComplexityLadder ladder;
  // Tic-tac-toe as counted above; the larger games from Allis (1994), Tromp's count of the
  // Connect Four positions, and the lecture's 3^361 boards and 250^150 games of Go.
  ladder.games = {
      {"tic-tac-toe", std::log10(static_cast<double>(positions)), tree,
       fmt::format("{} positions, {} games, counted", positions, games)},
      {"Connect Four 7x6", 12.6, 21.0, "Tromp (4.5e12 positions); Allis 1994"},
      {"chess", 43.0, 123.0, "the lecture"},
      {"Go 19x19", 172.0, 360.0, "the lecture: 3^361, 250^150"},
  };
  // The lecture's yardsticks in whole powers of ten: a century is 3.2e9 s, the universe
  // 4.4e17 s old, and it holds about 10^80 atoms.
  ladder.bars = {
      {"tic-tac-toe", tree},    {"seconds in a century", 9},   {"age of universe (s)", 17},
      {"Connect Four 7x6", 21}, {"atoms in the universe", 80}, {"chess", 123},
      {"Go 19x19", 360}};
  return ladder;
}

DepthLimitedSearch depth_limited_search(const DepthLimitedSettings& settings) {
  using namespace rl::planning;
  const TicTacToe game;
  DepthLimitedSearch search;
  search.position = play_sequence(game, settings.opening);
  search.exact = minimax(game, search.position);
  const int plies_left = game.max_game_length() - static_cast<int>(settings.opening.size());
  for (int d = 1; d <= std::min(settings.max_depth, plies_left); ++d) {
    rl::Rng rng = rl::make_rng(settings.seed, static_cast<std::uint64_t>(d));
    DepthLimitedRow row{
        .depth = d,
        .result = minimax(game, search.position, {.depth = d},
                          RolloutEvaluation<TicTacToe>(game, settings.rollouts, rng))};
    for (const ActionValue& av : search.exact.root_values) {
      if (av.action == row.result.best_action) row.exact_value_of_choice = av.value;
    }
    row.rollouts = row.result.stats.leaves * settings.rollouts;
    search.depths.push_back(std::move(row));
  }
  return search;
}

ConnectFourSolution solve_connect_four(const ConnectFourSettings& settings) {
  using namespace rl::planning;
  ConnectFourSolution solution;
  for (const auto& [rows, cols] : settings.boards) {
    const ConnectFour game({.rows = rows, .cols = cols});
    solution.boards.push_back(
        {rows, cols,
         timed([&] { return alpha_beta(game, game.initial_state(), {.tt_log2_size = 20}); })});
  }
  const ConnectFour small(
      {.rows = settings.first_moves_board.first, .cols = settings.first_moves_board.second});
  solution.first_moves_board = settings.first_moves_board;
  solution.first_moves = move_values(small, small.initial_state(), {.tt_log2_size = 18});
  return solution;
}

}  // namespace rl::lessons

namespace {

using rl::Action;
using rl::planning::ActionValue;
using rl::planning::AlphaBetaOptions;
using rl::planning::boards_side_by_side;
using rl::planning::BoardStyle;
using rl::planning::ConnectFour;
using rl::planning::play_sequence;
using rl::planning::SearchResult;
using rl::planning::TicTacToe;

struct Settings {
  int depth = 3;
  int rollouts = 40;
  bool play = false;
  std::string game = "tic-tac-toe";
  std::string bot = "alpha-beta";
  bool second = false;
};

BoardStyle board_style(const rl::cli::Output& out, Action highlight = -1) {
  return {.unicode = out.style().unicode,
          .color = out.style().color,
          .show_moves = false,
          .highlight = highlight};
}

// 549946 -> "549,946" (n >= 0).
std::string with_commas(long long n) {
  const std::string digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string signed_value(double v) {
  if (v == 0.0) return "0";
  return fmt::format("{:+.2g}", v);
}

// A tic-tac-toe board whose empty cells show a number each (the value of playing there).
std::string value_board(const TicTacToe& game, const TicTacToe::State& s,
                        const std::map<Action, std::string>& cell_text, bool unicode) {
  const std::array<int, 9> cells = game.cells(s);
  std::string out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int i = 3 * r + c;
      std::string text = cells[static_cast<std::size_t>(i)] == 1   ? "X"
                         : cells[static_cast<std::size_t>(i)] == 2 ? "O"
                         : cell_text.count(i)                      ? cell_text.at(i)
                                                                   : "";
      out += fmt::format("{:^5}", text);
      if (c < 2) out += unicode ? "│" : "|";
    }
    out += "\n";
    if (r < 2) out += unicode ? "─────┼─────┼─────\n" : "-----+-----+-----\n";
  }
  return out;
}

std::map<Action, std::string> value_text(const std::vector<ActionValue>& values) {
  std::map<Action, std::string> text;
  for (const ActionValue& av : values) text[av.action] = signed_value(av.value);
  return text;
}

}  // namespace

void rl::lessons::print_tic_tac_toe(rl::cli::Output& out, const TicTacToeSolution& solution) {
  const TicTacToe game;
  out.heading("Minimax on tic-tac-toe (the lectures' game tree)",
              "X is MAX and moves first, O is MIN; a finished game is worth +1 (X wins), "
              "-1 (O wins) or 0");
  const std::string dot = out.glyph("·", ".");
  out.formula(
      fmt::format("V(s) = result(s) at the end;  max_a V(s{0}a) when X moves;  "
                  "min_a V(s{0}a) when O moves",
                  dot));
  const SearchResult& full = solution.searches.front().result;
  out.line(fmt::format("  Value of the empty board: {}: with best play on both sides it is a {}.",
                       signed_value(full.value), full.value == 0 ? "draw" : "win"));
  out.line();
  const bool unicode = out.style().unicode;
  out.print(boards_side_by_side(
      {"X's first moves, their values:\n\n" +
           value_board(game, game.initial_state(), value_text(solution.first_moves), unicode),
       fmt::format("After X {}, O {}, X's moves:\n\n", solution.weak_opening[0],
                   solution.weak_opening[1]) +
           value_board(game, play_sequence(game, solution.weak_opening),
                       value_text(solution.replies), unicode)},
      6));
  out.line();

  rl::text::Table table;
  table.title = "Nodes visited to solve tic-tac-toe from the empty board";
  table.row_label_header = "search";
  table.columns = {"value", "nodes", "% of minimax", "cut-offs", "TT hits", "ms"};
  table.precision = {0, 0, 2, 0, 0, 3};
  for (const rl::lessons::SolvedBy& v : solution.searches) {
    const auto& st = v.result.stats;
    table.add_row(
        v.name,
        {v.result.value, static_cast<double>(st.nodes),
         100.0 * static_cast<double>(st.nodes) / static_cast<double>(full.stats.nodes),
         static_cast<double>(st.cutoffs), static_cast<double>(st.tt_hits), 1e3 * st.seconds});
  }
  out.table(table);
  out.line(
      "  Minimax visits every node of the game tree (549,946); alpha-beta skips subtrees that");
  out.line("  cannot change the result, and the transposition table merges the 5,478 positions");
  out.line("  the tree reaches by different move orders.");
}

namespace {

void print_principal_variation(rl::cli::Output& out, const std::vector<rl::lessons::PvMove>& pv) {
  const TicTacToe game;
  out.heading("The principal variation", "Best play from both sides, one board per move");
  std::vector<std::string> boards;
  for (std::size_t k = 0; k < pv.size(); ++k) {
    boards.push_back(
        fmt::format("{}. {} {}\n", k + 1, pv[k].player == 0 ? 'X' : 'O', pv[k].action) +
        game.render(pv[k].after, board_style(out, pv[k].action)));
  }
  for (std::size_t at = 0; at < boards.size(); at += 5) {
    const std::vector<std::string> row(
        boards.begin() + static_cast<long>(at),
        boards.begin() + static_cast<long>(std::min(at + 5, boards.size())));
    out.print(boards_side_by_side(row, 4));
    out.line();
  }
}

void print_complexity_ladder(rl::cli::Output& out, const rl::lessons::ComplexityLadder& ladder) {
  out.heading("How big are game trees?", "The lectures' ladder: state space and game tree, log10");
  rl::text::Table table;
  table.title = "Game-tree complexity";
  table.row_label_header = "game";
  table.columns = {"state space (log10)", "game tree (log10)", "counted / source"};
  table.precision = {1, 1};
  for (const rl::lessons::ComplexityRow& g : ladder.games) {
    table.add_row(g.game, {g.state_space_log10, g.game_tree_log10, g.source});
  }
  out.table(table);
  rl::text::BarChartOptions bars{.title = "log10 of the game tree, with the lecture's yardsticks",
                                 .width = 50,
                                 .precision = 0};
  std::vector<std::string> labels;
  std::vector<double> values;
  for (const rl::lessons::Yardstick& y : ladder.bars) {
    labels.push_back(y.label);
    values.push_back(y.log10);
  }
  out.print(rl::text::render_bar_chart(labels, values, bars, out.style()));
  out.line();
  out.line(
      "  A tree walk handles tic-tac-toe in milliseconds; chess and Go need search that looks");
  out.line("  at a tiny part of the tree: depth limits with evaluations, or Monte Carlo sampling.");
}

// One game's tree, ply by ply: nodes, distinct positions and the games that end there.
void print_tree_table(rl::cli::Output& out, const rl::lessons::GameTreeSize& size,
                      const std::string& first, const std::string& second) {
  rl::text::Table table;
  table.title = fmt::format("{}: the game tree by ply", size.game);
  table.row_label_header = "ply";
  table.columns = {"nodes (paths)", "positions",      "games ending",
                   first + " wins", second + " wins", "draws"};
  table.precision = {0, 0, 0, 0, 0, 0};
  for (const rl::lessons::PlyCount& p : size.plies) {
    table.add_row(std::to_string(p.ply),
                  {static_cast<double>(p.nodes), static_cast<double>(p.positions),
                   static_cast<double>(p.games), static_cast<double>(p.first_wins),
                   static_cast<double>(p.second_wins), static_cast<double>(p.draws)});
  }
  table.add_row(size.complete ? "total" : fmt::format("0-{}", size.max_ply),
                {static_cast<double>(size.total_nodes), static_cast<double>(size.total_positions),
                 static_cast<double>(size.total_games), static_cast<double>(size.first_wins),
                 static_cast<double>(size.second_wins), static_cast<double>(size.draws)});
  out.table(table);
  out.line(fmt::format("  counted by brute force in {:.1f} ms", 1e3 * size.seconds));
  out.line();
}

void print_game_tree_sizes(rl::cli::Output& out, const rl::lessons::GameTreeSize& ttt,
                           const rl::lessons::GameTreeSize& c4) {
  out.heading("The game trees, ply by ply",
              "Every path from the empty board (perft) and every distinct position (breadth "
              "first), by brute force.\nA path stops where its game ends, so later plies count "
              "only the games still going; ply 0 is the empty board.");
  print_tree_table(out, ttt, "X", "O");
  out.line(fmt::format("  {} nodes with the empty board ({} below it) and {} distinct positions;",
                       with_commas(ttt.total_nodes), with_commas(ttt.total_nodes - 1),
                       with_commas(ttt.total_positions)));
  out.line(fmt::format("  {} complete games: X wins {}, O wins {}, {} draws. No game ends before",
                       with_commas(ttt.total_games), with_commas(ttt.first_wins),
                       with_commas(ttt.second_wins), with_commas(ttt.draws)));
  out.line("  ply 5, X's third mark.");
  out.line();
  print_tree_table(out, c4, "red", "yellow");
  out.line(
      fmt::format("  The first {} plies only (the whole tree has about 10^21 nodes). Until a "
                  "column fills,",
                  c4.max_ply));
  out.line("  every ply has 7 moves, so the paths grow as 7^d; the positions grow more slowly,");
  out.line("  because different move orders stack the same board. No game ends before ply 7,");
  out.line("  when red has four stones.");
}

void print_depth_limited(rl::cli::Output& out, const rl::lessons::DepthLimitedSearch& search,
                         int rollouts) {
  const TicTacToe game;
  out.heading("Fixed-depth minimax with Monte Carlo rollout leaves",
              "Search d plies, then score each leaf by the mean of R random games played from it");
  out.formula(
      fmt::format("V_0(s) = (1/R) {} result(random playout r from s);   "
                  "V_d(s) = max / min_a V_(d-1)(s{}a)",
                  out.glyph("Σ_r", "sum_r"), out.glyph("·", ".")));
  out.line("  X took two opposite corners, O is in the centre and must now take an edge: a corner");
  out.line("  loses to a fork. Which move does each depth choose, with R = " +
           std::to_string(rollouts) + " rollouts per leaf?");
  out.print(game.render(search.position, board_style(out)));
  rl::text::Table table;
  table.title = "Depth-limited minimax with rollout leaves (O to move)";
  table.row_label_header = "depth";
  table.columns = {"O plays", "estimate for O", "exact value", "leaves", "rollouts", "nodes"};
  table.precision = {0, 3, 0, 0, 0, 0};
  for (const rl::lessons::DepthLimitedRow& row : search.depths) {
    table.add_row(std::to_string(row.depth),
                  {std::to_string(row.result.best_action), row.result.value,
                   row.exact_value_of_choice, static_cast<double>(row.result.stats.leaves),
                   static_cast<double>(row.rollouts), static_cast<double>(row.result.stats.nodes)});
  }
  out.table(table);
  // The estimate of every move at the deepest depth, next to the exact values.
  const rl::lessons::DepthLimitedRow& deepest = search.depths.back();
  std::map<Action, std::string> est;
  for (const ActionValue& av : deepest.result.root_values) {
    est[av.action] = fmt::format("{:+.2f}", av.value);
  }
  const bool unicode = out.style().unicode;
  out.print(boards_side_by_side(
      {fmt::format("Estimates at depth {} (for O):\n\n", deepest.depth) +
           value_board(game, search.position, est, unicode),
       "Exact values (for O):\n\n" +
           value_board(game, search.position, value_text(search.exact.root_values), unicode)},
      6));
}

void print_connect_four(rl::cli::Output& out, const rl::lessons::ConnectFourSolution& solution) {
  out.heading("Small Connect Four boards, solved",
              "Alpha-beta with a transposition table and centre-first ordering, to the end");
  rl::text::Table table;
  table.title = "Connect Four solved exactly";
  table.row_label_header = "rows x cols";
  table.columns = {"value (first player)", "result", "nodes", "cut-offs", "TT hits", "seconds"};
  table.precision = {0, 0, 0, 0, 0, 3};
  for (const rl::lessons::SolvedBoard& b : solution.boards) {
    const SearchResult& r = b.result;
    table.add_row(fmt::format("{} x {}", b.rows, b.cols),
                  {r.value,
                   r.value > 0   ? "first player wins"
                   : r.value < 0 ? "second wins"
                                 : "draw",
                   static_cast<double>(r.stats.nodes), static_cast<double>(r.stats.cutoffs),
                   static_cast<double>(r.stats.tt_hits), r.stats.seconds});
  }
  out.table(table);
  std::string line =
      fmt::format("  {} x {}, value of each first column:", solution.first_moves_board.first,
                  solution.first_moves_board.second);
  for (const ActionValue& av : solution.first_moves)
    line += fmt::format("  {}: {}", av.action, signed_value(av.value));
  out.line(line);
  out.line(
      "  (7 x 6 Connect Four is a first-player win, Allis 1988 and Allen 1988; solving it takes");
  out.line("  a much stronger solver than this one.)");
}

template <class G>
int play(const G& game, std::unique_ptr<rl::planning::Bot<G>> bot, const Settings& settings,
         rl::cli::Output& out) {
  rl::Rng rng = rl::make_rng(out.seed(), 99);
  const BoardStyle style{.unicode = out.style().unicode, .color = out.style().color};
  std::cout.flush();
  rl::planning::play_in_terminal<G>(
      game, *bot, !settings.second, std::cin, std::cout, rng,
      [&](const typename G::State& s) { return game.render(s, style); });
  return 0;
}

int run_play(const Settings& settings, rl::cli::Output& out) {
  using namespace rl::planning;
  if (settings.game == "tic-tac-toe") {
    static const TicTacToe game;
    std::unique_ptr<Bot<TicTacToe>> bot;
    if (settings.bot == "random") bot = std::make_unique<RandomBot<TicTacToe>>(game);
    if (settings.bot == "mcts")
      bot = std::make_unique<MctsBot<TicTacToe>>(game, MctsOptions{.iterations = 2000});
    if (settings.bot == "alpha-beta") {
      bot = std::make_unique<AlphaBetaBot<TicTacToe>>(game, AlphaBetaOptions{.tt_log2_size = 16});
    }
    return play(game, std::move(bot), settings, out);
  }
  static const ConnectFour game;
  std::unique_ptr<Bot<ConnectFour>> bot;
  if (settings.bot == "random") bot = std::make_unique<RandomBot<ConnectFour>>(game);
  if (settings.bot == "mcts") {
    bot = std::make_unique<MctsBot<ConnectFour>>(game, MctsOptions{.iterations = 20000});
  }
  if (settings.bot == "alpha-beta") {
    bot = std::make_unique<AlphaBetaBot<ConnectFour, HeuristicEvaluation<ConnectFour>>>(
        game, AlphaBetaOptions{.depth = std::max(settings.depth, 6), .tt_log2_size = 20},
        HeuristicEvaluation<ConnectFour>{&game});
  }
  return play(game, std::move(bot), settings, out);
}

int run_minimax(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-minimax",
                         "Minimax and alpha-beta: tic-tac-toe solved, the game-tree ladder, "
                         "rollout leaves, Connect Four");
  Settings settings;
  app.add_count("--depth", settings.depth, "Deepest depth-limited search with rollout leaves", 1,
                6);
  app.add_count("--rollouts", settings.rollouts, "Random rollouts per leaf", 1, 10000);
  app.add_flag("--play", settings.play, "Play against a bot in the terminal instead");
  app.add_choice("--game", settings.game, "Game for --play", {"tic-tac-toe", "connect-four"});
  app.add_choice("--bot", settings.bot, "Opponent for --play", {"alpha-beta", "mcts", "random"});
  app.add_flag("--second", settings.second, "With --play: the bot moves first");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (settings.play) return run_play(settings, out);
  if (out.quick()) settings.depth = std::min(settings.depth, 2);
  const rl::lessons::GameTreeSize tic_tac_toe_tree = rl::lessons::tic_tac_toe_tree_size();
  const rl::lessons::GameTreeSize connect_four_tree = rl::lessons::connect_four_tree_size(7);

  const rl::lessons::TicTacToeSolution solution = rl::lessons::solve_tic_tac_toe();
  rl::lessons::print_tic_tac_toe(out, solution);
  // The line of the last search (alpha-beta with the table, ordering and iterative deepening).
  print_principal_variation(out, rl::lessons::principal_variation_boards(
                                     solution.searches.back().result.principal_variation));
  out.pause("tic-tac-toe solved");
  print_complexity_ladder(out, rl::lessons::complexity_ladder(tic_tac_toe_tree));
  out.pause("complexity");
  print_game_tree_sizes(out, tic_tac_toe_tree, connect_four_tree);
  out.pause("game-tree sizes");
  print_depth_limited(
      out,
      rl::lessons::depth_limited_search(
          {.max_depth = settings.depth, .rollouts = settings.rollouts, .seed = out.seed()}),
      settings.rollouts);
  out.pause("depth-limited search");
  rl::lessons::ConnectFourSettings boards;
  if (out.quick()) boards.boards = {{4, 4}};
  print_connect_four(out, rl::lessons::solve_connect_four(boards));
  out.notice(
      "minimax and negamax visit the same 549,946 nodes and agree everywhere; alpha-beta returns "
      "the same values from a fraction of them, and a transposition table with good move ordering "
      "cuts tic-tac-toe to a few thousand. Shallow search with random rollouts is cheap but can "
      "misjudge a position whose danger lies beyond its horizon (compare the estimates with the "
      "exact values), which is why MCTS grows the tree where the rollouts look interesting.");
  return 0;
}

// The tour's picture: minimax's value of each first move of tic-tac-toe (every one a draw with
// best play), and how much of the tree alpha-beta skips.
void preview_minimax(rl::cli::Output& out) {
  using namespace rl::planning;
  const TicTacToe game;
  const SearchResult full = minimax(game, game.initial_state());
  const SearchResult ab = alpha_beta(game, game.initial_state(), {.tt_log2_size = 14});
  std::string board =
      value_board(game, game.initial_state(), value_text(full.root_values), out.style().unicode);
  std::vector<std::string> lines = rl::text::split_lines(board);
  const std::vector<std::string> notes = {
      "X's first moves and their minimax values",
      fmt::format("minimax visits {} positions;", full.stats.nodes),
      "alpha-beta with a transposition table and",
      fmt::format(
          "move ordering visits {} ({:.2f}%).", ab.stats.nodes,
          100.0 * static_cast<double>(ab.stats.nodes) / static_cast<double>(full.stats.nodes)),
      "",
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string line = fmt::format("  {}    {}", lines[i], i < notes.size() ? notes[i] : "");
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out.line(line);
  }
}

const rl::cli::Registrar registrar{{.name = "lesson-minimax",
                                    .summary = "minimax, negamax and alpha-beta on tic-tac-toe "
                                               "and Connect Four",
                                    .figure = "course lectures: minimax, alpha-beta",
                                    .run = run_minimax,
                                    .order = 60,
                                    .preview = preview_minimax}};

}  // namespace
