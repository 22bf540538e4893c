// Speed of rl::planning: random playouts, MCTS simulations, minimax and alpha-beta.
//
// The reference is OpenSpiel's C++ core measured on the same machine: MCTSBot with one
// random rollout per simulation, uct_c = 2, 10,000 simulations: 1.98e5 simulations/s from the
// 7×6 Connect Four start and 1.13e6/s from the tic-tac-toe start; AlphaBetaSearch solves
// tic-tac-toe in 0.97 ms; a plain walk over all 549,946 tic-tac-toe nodes takes 19 ms.
// Targets: MCTS on 7×6 Connect Four ≥ 1e6 simulations/s, tic-tac-toe solved by alpha-beta with a
// transposition table in < 0.2 ms, the 549,946-node minimax walk in < 5 ms, 5×4 and 4×5
// Connect Four solved in < 10 s each.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.hpp"
#include "planning/alpha_beta.hpp"
#include "planning/connect_four.hpp"
#include "planning/mcts.hpp"
#include "planning/minimax.hpp"
#include "planning/perft.hpp"
#include "planning/rollout.hpp"
#include "planning/tic_tac_toe.hpp"

namespace {

using namespace rl::planning;

template <class G>
void random_playouts(benchmark::State& state, const G& game) {
  rl::Rng rng(1);
  std::vector<rl::Action> buffer;
  long long moves = 0;
  double total = 0.0;
  for (auto _ : state) {
    const auto end = rollout(game, game.initial_state(), rng, buffer);
    total += game.returns(end, 0);
    moves += 1;
  }
  benchmark::DoNotOptimize(total);
  state.SetItemsProcessed(moves);
  state.counters["playouts/s"] =
      benchmark::Counter(static_cast<double>(moves), benchmark::Counter::kIsRate);
}

void BM_RandomPlayoutTicTacToe(benchmark::State& state) {
  random_playouts(state, TicTacToe());
}
void BM_RandomPlayoutConnectFour(benchmark::State& state) {
  random_playouts(state, ConnectFour());
}

// OpenSpiel's setting: 10,000 simulations from the start, one random rollout each, c = 2.
template <class G>
void mcts_from_start(benchmark::State& state, const G& game) {
  const int simulations = 10000;
  rl::Rng rng(2);
  long long total = 0;
  for (auto _ : state) {
    Mcts<G> mcts(game, {.uct_c = 2.0, .iterations = simulations});
    mcts.set_root(game.initial_state());
    const MctsResult r = mcts.search(rng);
    benchmark::DoNotOptimize(r.best_action);
    total += r.iterations;
  }
  state.counters["simulations/s"] =
      benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsRate);
}

void BM_MctsTicTacToe(benchmark::State& state) {
  mcts_from_start(state, TicTacToe());
}
void BM_MctsConnectFour7x6(benchmark::State& state) {
  mcts_from_start(state, ConnectFour());
}

void BM_MinimaxWalkTicTacToe(benchmark::State& state) {
  const TicTacToe game;
  long long nodes = 0;
  for (auto _ : state) {
    const SearchResult r = minimax(game, game.initial_state());
    benchmark::DoNotOptimize(r.value);
    nodes += r.stats.nodes;
  }
  state.counters["nodes/s"] =
      benchmark::Counter(static_cast<double>(nodes), benchmark::Counter::kIsRate);
}

void BM_PerftTicTacToe(benchmark::State& state) {
  const TicTacToe game;
  for (auto _ : state) {
    const PerftCounts p = perft(game, game.initial_state());
    benchmark::DoNotOptimize(p.nodes.data());
  }
}

// A fresh search (and table of 2^12 entries) for every solve.
void BM_AlphaBetaSolveTicTacToe(benchmark::State& state) {
  const TicTacToe game;
  long long nodes = 0;
  for (auto _ : state) {
    const SearchResult r = alpha_beta(game, game.initial_state(), {.tt_log2_size = 12});
    benchmark::DoNotOptimize(r.value);
    nodes += r.stats.nodes;
  }
  state.counters["nodes/s"] =
      benchmark::Counter(static_cast<double>(nodes), benchmark::Counter::kIsRate);
}

void solve_connect_four(benchmark::State& state, int rows, int cols) {
  const ConnectFour game({.rows = rows, .cols = cols});
  long long nodes = 0;
  double value = 0.0;
  for (auto _ : state) {
    const SearchResult r = alpha_beta(game, game.initial_state(), {.tt_log2_size = 22});
    value = r.value;
    nodes += r.stats.nodes;
  }
  state.counters["value"] = value;
  state.counters["nodes/s"] =
      benchmark::Counter(static_cast<double>(nodes), benchmark::Counter::kIsRate);
}

void BM_SolveConnectFour5x4(benchmark::State& state) {
  solve_connect_four(state, 5, 4);
}
void BM_SolveConnectFour4x5(benchmark::State& state) {
  solve_connect_four(state, 4, 5);
}

}  // namespace

BENCHMARK(BM_RandomPlayoutTicTacToe);
BENCHMARK(BM_RandomPlayoutConnectFour);
BENCHMARK(BM_MctsTicTacToe)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MctsConnectFour7x6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MinimaxWalkTicTacToe)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerftTicTacToe)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlphaBetaSolveTicTacToe)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SolveConnectFour5x4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveConnectFour4x5)->Unit(benchmark::kMillisecond);
