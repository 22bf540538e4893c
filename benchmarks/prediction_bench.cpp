// Environment steps per second of the prediction learners, single-threaded, and the cost of one
// batch solve.
//
//   cmake --build build/release --target bench-prediction && build/release/bin/bench-prediction
//
// BM_Walk19/<learner>: whole episodes of the 19-state random walk (S&B Figure 7.2) through
// run_episode (a template on the final MdpEnvironment: no virtual call, no allocation per step);
// each step is act() (sampling the evaluated policy), the environment step and the update.
// items_per_second = environment steps per second. The learners keep learning across iterations.
// BM_BatchSolve_<method>: one run of S&B Figure 6.2 on the 5-state walk: 100 episodes, each added
// to the batch and followed by a solve (α = 0.001, θ = 1e-6); items = sweeps of the batch.
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/rng.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/random_walk.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/batch_prediction.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/mc_prediction.hpp"
#include "tabular/n_step_td.hpp"
#include "tabular/td_lambda.hpp"
#include "tabular/td_zero.hpp"

namespace {

using namespace rl;
using namespace rl::tabular;

template <class L, class Options>
void walk19(benchmark::State& state, Options options) {
  const mdp::FiniteMdp walk = mdp::random_walk_19();
  mdp::MdpEnvironment env(walk);
  L learner(walk.num_states(), options);
  Rng rng = make_rng(7);
  long long steps = 0;
  for (auto _ : state) {
    const EpisodeStats stats = run_episode(env, learner, rng);
    steps += stats.steps;
    benchmark::DoNotOptimize(learner.v().data());
  }
  state.SetItemsProcessed(steps);
  state.counters["steps/episode"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
}

void BM_Walk19_TdZero(benchmark::State& state) {
  walk19<TdZero>(state, TdZeroOptions{.alpha = 0.05});
}
void BM_Walk19_McEveryVisit(benchmark::State& state) {
  walk19<McPrediction>(state, McPredictionOptions{.visits = Visits::Every, .alpha = 0.01});
}
void BM_Walk19_NStepTd(benchmark::State& state) {
  walk19<NStepTd>(state, NStepTdOptions{.n = static_cast<int>(state.range(0)), .alpha = 0.05});
}
void BM_Walk19_TdLambda(benchmark::State& state) {
  walk19<TdLambda>(state, TdLambdaOptions{.lambda = 0.9, .alpha = 0.05});
}
BENCHMARK(BM_Walk19_TdZero);
BENCHMARK(BM_Walk19_McEveryVisit);
BENCHMARK(BM_Walk19_NStepTd)->Arg(1)->Arg(4)->Arg(64)->Arg(512);
BENCHMARK(BM_Walk19_TdLambda);

void batch_solve(benchmark::State& state, BatchMethod method) {
  const mdp::FiniteMdp walk = mdp::random_walk();
  mdp::MdpEnvironment env(walk);
  long long sweeps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    // A fresh batch of 100 episodes, one solve per episode as in Figure 6.2.
    BatchPrediction batch(walk.num_states(),
                          {.method = method, .alpha = 0.001, .theta = 1e-6, .initial_value = 0.5});
    Rng rng = make_rng(static_cast<std::uint64_t>(sweeps));
    std::vector<mdp::Episode> episodes;
    for (int e = 0; e < 100; ++e) {
      episodes.push_back(mdp::run_episode(
          env, [](State, Rng&) { return Action{0}; }, rng, 1'000'000));
    }
    state.ResumeTiming();
    for (const mdp::Episode& ep : episodes) {
      batch.add_episode(ep);
      sweeps += batch.solve().sweeps;
    }
    benchmark::DoNotOptimize(batch.v().data());
  }
  state.SetItemsProcessed(sweeps);
}
void BM_BatchSolve_Td(benchmark::State& state) {
  batch_solve(state, BatchMethod::Td);
}
void BM_BatchSolve_Mc(benchmark::State& state) {
  batch_solve(state, BatchMethod::MonteCarlo);
}
BENCHMARK(BM_BatchSolve_Td);
BENCHMARK(BM_BatchSolve_Mc);

}  // namespace
