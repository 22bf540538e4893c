// Off-policy actor-critic on Pendulum-v1 (deep/ddpg.hpp, deep/td3.hpp, deep/sac.hpp), with the
// default options (hidden {64, 64}, batch 128, one update per environment step):
//
//   cmake --preset release && cmake --build --preset release --target bench-offpolicy
//   build/release/bin/bench-offpolicy
//
// BM_Throughput_<algo>: training environment steps per second at steady state, after 5,000 steps
// (well past update_after = 1000), each step being the behaviour action, the Pendulum step,
// storing the transition and ONE update (critics, actor — every 2nd step for TD3 —, α for SAC,
// targets) on a batch of 128. items_per_second = environment steps per second. The loop runs
// under FlushDenormals, as train_policy does.
// BM_Update_<algo>: one update alone on a fixed batch, to see the share of the networks.
#include <benchmark/benchmark.h>

#include "core/rng.hpp"
#include "deep/ddpg.hpp"
#include "deep/flush_denormals.hpp"
#include "deep/sac.hpp"
#include "deep/td3.hpp"

namespace {

using namespace rl;
using namespace rl::deep;

template <class Learner, class Options>
void throughput(benchmark::State& state, const Options& options) {
  const FlushDenormals flush;
  Rng rng = make_rng(3);
  Learner learner(options, rng);
  learner.train(5000, rng);  // warm-up: replay filled past update_after, Adam moments settled
  for (auto _ : state) benchmark::DoNotOptimize(learner.train(1, rng).steps);
  state.SetItemsProcessed(state.iterations());
}

void BM_Throughput_Ddpg(benchmark::State& state) {
  throughput<Ddpg>(state, DdpgOptions{});
}
void BM_Throughput_DdpgOrnsteinUhlenbeck(benchmark::State& state) {
  throughput<Ddpg>(state, DdpgOptions{.noise = NoiseType::ornstein_uhlenbeck});
}
void BM_Throughput_Td3(benchmark::State& state) {
  throughput<Td3>(state, Td3Options{});
}
void BM_Throughput_Sac(benchmark::State& state) {
  throughput<Sac>(state, SacOptions{});
}
BENCHMARK(BM_Throughput_Ddpg)->MinTime(2.0);
BENCHMARK(BM_Throughput_DdpgOrnsteinUhlenbeck)->MinTime(2.0);
BENCHMARK(BM_Throughput_Td3)->MinTime(2.0);
BENCHMARK(BM_Throughput_Sac)->MinTime(2.0);

// ---- one update on a fixed batch ----

template <class Learner, class Options>
void update_only(benchmark::State& state, const Options& options) {
  const FlushDenormals flush;
  Rng rng = make_rng(4);
  Learner learner(options, rng);
  learner.train(2000, rng);
  ContinuousReplayBatch batch(3, 1, 128);
  Rng sample_rng = make_rng(5);
  learner.replay().sample(batch, sample_rng);
  for (auto _ : state) benchmark::DoNotOptimize(learner.update(batch, rng));
}

void BM_Update_Ddpg(benchmark::State& state) {
  const FlushDenormals flush;
  Rng rng = make_rng(4);
  Ddpg learner(DdpgOptions{}, rng);
  learner.train(2000, rng);
  ContinuousReplayBatch batch(3, 1, 128);
  learner.replay().sample(batch, rng);
  for (auto _ : state) benchmark::DoNotOptimize(learner.update(batch));
}
void BM_Update_Td3(benchmark::State& state) {
  update_only<Td3>(state, Td3Options{});
}
void BM_Update_Sac(benchmark::State& state) {
  update_only<Sac>(state, SacOptions{});
}
BENCHMARK(BM_Update_Ddpg);
BENCHMARK(BM_Update_Td3);
BENCHMARK(BM_Update_Sac);

}  // namespace
