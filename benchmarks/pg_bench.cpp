// Policy-gradient and actor-critic learners on CartPole-v1 (deep/a2c.hpp, deep/ppo.hpp, with
// their default options, 64-64 tanh actor and critic):
//
//   cmake --preset release && cmake --build --preset release --target bench-pg
//   build/release/bin/bench-pg
//
// BM_Throughput/<learner>: training environment steps per second at steady state (after 20,000
// steps), everything included: acting in the K environments (policy sample and critic value
// per step), GAE, and the updates (A2C: one per 8×5 steps; PPO: 4 epochs × 4 minibatches of 256
// per 8×128 steps). Each iteration is one rollout and its update; items_per_second =
// environment steps per second. Runs under FlushDenormals, as train_policy does.
// BM_Part/<part>: the pieces alone.
//
// Other learners (REINFORCE, DDPG, TD3, SAC) have their own bench files.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.hpp"
#include "deep/a2c.hpp"
#include "deep/flush_denormals.hpp"
#include "deep/ppo.hpp"

namespace {

using namespace rl;
using namespace rl::deep;

template <class Learner, class Options>
void throughput(benchmark::State& state, const Options& options) {
  const FlushDenormals flush;
  Rng rng = make_rng(1);
  Learner learner(options, rng);
  const long long rollout = static_cast<long long>(options.num_envs) * options.num_steps;
  learner.train(20000, rng);
  long long steps = 0;
  for (auto _ : state) steps += learner.train(rollout, rng).steps;
  state.SetItemsProcessed(steps);
}

void BM_Throughput_A2c(benchmark::State& state) {
  throughput<A2c>(state, A2cOptions{});
}
void BM_Throughput_PpoClip(benchmark::State& state) {
  throughput<Ppo>(state, PpoOptions{});
}
void BM_Throughput_PpoAdaptiveKl(benchmark::State& state) {
  throughput<Ppo>(state, PpoOptions{.variant = PpoVariant::adaptive_kl});
}
BENCHMARK(BM_Throughput_A2c);
BENCHMARK(BM_Throughput_PpoClip);
BENCHMARK(BM_Throughput_PpoAdaptiveKl);

// ---- the pieces ----

// Collecting one PPO rollout (8 × 128 steps) without updating: the acting cost per step.
void BM_Part_CollectRollout(benchmark::State& state) {
  const FlushDenormals flush;
  Rng rng = make_rng(2);
  Ppo ppo({}, rng);
  RolloutCollector& c = ppo.collector();
  for (auto _ : state) {
    c.clear();
    c.collect(ppo.policy(), ppo.value(), rng, c.num_steps());
  }
  state.SetItemsProcessed(state.iterations() * c.num_steps() * c.num_envs());
}
// GAE over a full rollout.
void BM_Part_Gae(benchmark::State& state) {
  Rng rng = make_rng(3);
  Ppo ppo({}, rng);
  RolloutCollector& c = ppo.collector();
  c.collect(ppo.policy(), ppo.value(), rng, c.num_steps());
  for (auto _ : state) {
    c.compute_advantages(0.99, 0.95);
    benchmark::DoNotOptimize(c.batch().advantages.data());
  }
}
// One PPO minibatch step (256 samples): loss, gradients, clipping, Adam.
void BM_Part_PpoMinibatch(benchmark::State& state) {
  const FlushDenormals flush;
  Rng rng = make_rng(4);
  Ppo ppo({}, rng);
  RolloutCollector& c = ppo.collector();
  c.collect(ppo.policy(), ppo.value(), rng, c.num_steps());
  c.compute_advantages(0.99, 0.95);
  OnPolicyBatch mb;
  mb.resize(4, 1, 256);
  mb.obs = c.batch().obs.leftCols(256);
  mb.actions = c.batch().actions.leftCols(256);
  mb.log_probs = c.batch().log_probs.head(256);
  mb.advantages = c.batch().advantages.head(256);
  mb.returns = c.batch().returns.head(256);
  for (auto _ : state) benchmark::DoNotOptimize(ppo.update_minibatch(mb).total);
  state.SetItemsProcessed(state.iterations() * 256);
}
BENCHMARK(BM_Part_CollectRollout);
BENCHMARK(BM_Part_Gae);
BENCHMARK(BM_Part_PpoMinibatch);

}  // namespace
