// REINFORCE (deep/reinforce.hpp):
//
//   cmake --preset release && cmake --build --preset release --target bench-reinforce
//   build/release/bin/bench-reinforce
//
// BM_CartPoleSteps/<baseline>: training environment steps per second of the neural REINFORCE on
// CartPole-v1 with the default options (64-64 tanh policy, and a 64-64 value baseline when the
// argument is 1): sampling the action, the CartPole step, storing it, and the update after every
// episode (one Adam step of the policy, one of the baseline). Each iteration is one whole episode
// and its update, after 100 warm-up episodes; items_per_second = environment steps per second.
// BM_CorridorEpisodes/<baseline>: short-corridor episodes per second of LinearSoftmaxReinforce
// (the exact boxed algorithm) in Fig 13.2's settings, each run restarted from π(right) = 0.05
// every 1000 episodes as in the figure; counter steps/episode.
// BM_Figure13_1 / BM_Figure13_2: the whole figures (1000 episodes × 100 runs per curve), one
// iteration each: the time a lesson waits for its chart.
#include <benchmark/benchmark.h>

#include <optional>

#include "core/rng.hpp"
#include "deep/flush_denormals.hpp"
#include "deep/reinforce.hpp"
#include "deep/short_corridor.hpp"

namespace {

using namespace rl;
using namespace rl::deep;

void BM_CartPoleSteps(benchmark::State& state) {
  const bool baseline = state.range(0) != 0;
  Rng rng = make_rng(1);
  Reinforce learner({.baseline = baseline}, rng);
  const FlushDenormals flush;
  for (int e = 0; e < 100; ++e) learner.train(1, rng);
  const long long start = learner.steps_done();
  for (auto _ : state) learner.train(1, rng);  // one episode and its update
  const long long steps = learner.steps_done() - start;
  state.SetItemsProcessed(steps);
  state.counters["steps/episode"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CartPoleSteps)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_CorridorEpisodes(benchmark::State& state) {
  const bool baseline = state.range(0) != 0;
  const LinearReinforceOptions options{.alpha = baseline ? 0x1p-9 : 0x1p-13,
                                       .baseline = baseline,
                                       .alpha_w = 0x1p-6,
                                       .initial_theta = short_corridor_initial_theta(0.05),
                                       .min_probability = 0.05};
  Rng rng = make_rng(2);
  ShortCorridor env;
  std::optional<LinearSoftmaxReinforce> agent;
  long long episodes = 0, steps = 0;
  for (auto _ : state) {
    if (episodes % 1000 == 0) agent.emplace(short_corridor_features(), options);
    steps += agent->run_episode(env, rng).length;
    ++episodes;
  }
  state.SetItemsProcessed(episodes);
  state.counters["steps/episode"] = static_cast<double>(steps) / static_cast<double>(episodes);
}
BENCHMARK(BM_CorridorEpisodes)->Arg(0)->Arg(1);

void BM_Figure13_1(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(short_corridor_figure_13_1());
}
BENCHMARK(BM_Figure13_1)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Figure13_2(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(short_corridor_figure_13_2());
}
BENCHMARK(BM_Figure13_2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
