// DQN on CartPole-v1 with a 4-64-64-2 network (deep/dqn.hpp, the default DqnOptions):
//
//   cmake --preset release -B build/release && cmake --build build/release --target bench-dqn
//   build/release/bin/bench-dqn                                   # everything (~2 min)
//   build/release/bin/bench-dqn --benchmark_filter=Throughput     # steps per second only
//
// BM_Throughput/<variant>: training environment steps per second at steady state (after 20,000
// steps), each step being the ε-greedy action, the
// CartPole step, storing the transition and ONE Adam update on a batch of 64 with a target
// network. items_per_second = environment steps per second. The target is ≥ 13,500
// (5× Debian's PyTorch 1.13 doing the same on one thread here). The loop runs under
// FlushDenormals, as train_dqn does; BM_Throughput_DqnSubnormals shows the cost without it.
// BM_Part/<part>: the pieces of a step alone, for seeing where the time goes.
// BM_SolveCartPole/<seed>: one whole seeded run against the sample-efficiency target: greedy
// evaluation over 100 episodes (ε = 0) every 5,000 training steps, stopping at the first average ≥
// 475, at most 100,000 steps. Counters: steps_to_475 (0 if never reached), last_eval (the last
// average), and the wall time of the run (real_time, in seconds, evaluations included).
#include <benchmark/benchmark.h>

#include <array>
#include <optional>
#include <span>

#include "core/rng.hpp"
#include "deep/cartpole.hpp"
#include "deep/dqn.hpp"
#include "deep/losses.hpp"
#include "deep/optimizers.hpp"

namespace {

using namespace rl;
using namespace rl::deep;

// The environment and agent loop of train_dqn, one step per call, with the observation copied
// into a fixed array (the environment's buffer is overwritten by step()).
struct Loop {
  explicit Loop(const DqnOptions& options) : rng(make_rng(3)), agent(options, rng) {
    copy(env.reset(rng));
  }
  void copy(std::span<const double> v) { std::copy(v.begin(), v.end(), obs.begin()); }
  void step() {
    const int a = agent.act(obs, rng);
    const ControlStep s = env.step(a, rng);
    agent.observe({.obs = obs,
                   .action = a,
                   .reward = s.reward,
                   .next_obs = s.observation,
                   .terminated = s.terminated,
                   .truncated = s.truncated},
                  rng);
    if (s.terminated || s.truncated) {
      copy(env.reset(rng));
    } else {
      copy(s.observation);
    }
  }
  Rng rng;
  CartPole env;
  Dqn agent;
  std::array<double, 4> obs{};
};

void throughput(benchmark::State& state, DqnOptions options, bool flush_denormals = true) {
  options.total_steps = 100'000;  // ε reaches 0.05 at 10,000 steps, as in a real run
  std::optional<FlushDenormals> flush;
  if (flush_denormals) flush.emplace();  // as train_dqn does (deep/dqn.hpp)
  Loop loop(options);
  // 20,000 steps first: the replay is well past learning_starts and Adam's moments of the
  // parameters without gradient have had time to decay into the subnormal range.
  for (int k = 0; k < 20000; ++k) loop.step();
  const long long updates = loop.agent.updates();
  for (auto _ : state) loop.step();
  state.SetItemsProcessed(state.iterations());
  state.counters["updates/step"] =
      static_cast<double>(loop.agent.updates() - updates) / static_cast<double>(state.iterations());
}

void BM_Throughput_Dqn(benchmark::State& state) {
  throughput(state, {});
}
// The same without FlushDenormals: what subnormal numbers cost.
void BM_Throughput_DqnSubnormals(benchmark::State& state) {
  throughput(state, {}, false);
}
void BM_Throughput_DoubleDqn(benchmark::State& state) {
  throughput(state, {.double_dqn = true});
}
void BM_Throughput_Dueling(benchmark::State& state) {
  throughput(state, {.dueling = true});
}
void BM_Throughput_Prioritized(benchmark::State& state) {
  throughput(state, {.prioritized = true});
}
void BM_Throughput_NStep3(benchmark::State& state) {
  throughput(state, {.n_step = 3});
}
void BM_Throughput_Polyak(benchmark::State& state) {
  throughput(state, {.target_update_interval = 1, .tau = 0.005});
}
BENCHMARK(BM_Throughput_Dqn);
BENCHMARK(BM_Throughput_DqnSubnormals);
BENCHMARK(BM_Throughput_DoubleDqn);
BENCHMARK(BM_Throughput_Dueling);
BENCHMARK(BM_Throughput_Prioritized);
BENCHMARK(BM_Throughput_NStep3);
BENCHMARK(BM_Throughput_Polyak);

// ---- the pieces ----

struct Batch64 {
  Batch64() : rng(make_rng(4)), net(MlpOptions{.layer_sizes = {4, 64, 64, 2}}, rng) {
    x = Eigen::MatrixXd::Random(4, 64);
    grad = Eigen::MatrixXd::Random(2, 64);
    net.forward(x);
  }
  Rng rng;
  Mlp net;
  Eigen::MatrixXd x, grad;
};

void BM_Part_Forward64(benchmark::State& state) {
  Batch64 b;
  for (auto _ : state) benchmark::DoNotOptimize(b.net.forward(b.x).data());
}
void BM_Part_Backward64(benchmark::State& state) {
  Batch64 b;
  for (auto _ : state) {
    b.net.backward(b.grad);
    benchmark::DoNotOptimize(b.net.gradients().data());
  }
}
void BM_Part_AdamStep(benchmark::State& state) {
  Batch64 b;
  Adam adam(b.net.num_parameters());
  b.net.gradients().setConstant(1e-3);
  for (auto _ : state) {
    adam.step(b.net);
    benchmark::DoNotOptimize(b.net.parameters().data());
  }
}
void BM_Part_Act(benchmark::State& state) {
  Loop loop({});
  const std::array<double, 4> obs{0.01, -0.02, 0.03, 0.04};
  for (auto _ : state) benchmark::DoNotOptimize(loop.agent.greedy(obs));
}
void BM_Part_SampleUniform64(benchmark::State& state) {
  Loop loop({});
  for (int k = 0; k < 5000; ++k) loop.step();
  ReplayBuffer buffer(50000, 4);
  const std::array<double, 4> obs{0.01, -0.02, 0.03, 0.04};
  for (int k = 0; k < 5000; ++k) buffer.add({.obs = obs, .next_obs = obs}, 0.99);
  ReplayBatch batch(4, 64);
  for (auto _ : state) {
    buffer.sample(batch, loop.rng);
    benchmark::DoNotOptimize(batch.obs.data());
  }
}
void BM_Part_SamplePrioritized64(benchmark::State& state) {
  PrioritizedReplay replay(50000, 4);
  Rng rng = make_rng(5);
  const std::array<double, 4> obs{0.01, -0.02, 0.03, 0.04};
  for (int k = 0; k < 5000; ++k) replay.add({.obs = obs, .next_obs = obs}, 0.99);
  ReplayBatch batch(4, 64);
  const Eigen::VectorXd td = Eigen::VectorXd::Random(64);
  for (auto _ : state) {
    replay.sample(batch, rng, 0.5);
    replay.update_priorities(batch.indices, td);
    benchmark::DoNotOptimize(batch.weights.data());
  }
}
void BM_Part_TrainOn64(benchmark::State& state) {
  Loop loop({});
  for (int k = 0; k < 5000; ++k) loop.step();
  ReplayBatch batch(4, 64);
  ReplayBuffer buffer(100, 4);
  const std::array<double, 4> obs{0.01, -0.02, 0.03, 0.04};
  for (int k = 0; k < 100; ++k) buffer.add({.obs = obs, .next_obs = obs}, 0.99);
  buffer.sample(batch, loop.rng);
  for (auto _ : state) benchmark::DoNotOptimize(loop.agent.train_on(batch).loss);
}
BENCHMARK(BM_Part_Forward64);
BENCHMARK(BM_Part_Backward64);
BENCHMARK(BM_Part_AdamStep);
BENCHMARK(BM_Part_Act);
BENCHMARK(BM_Part_SampleUniform64);
BENCHMARK(BM_Part_SamplePrioritized64);
BENCHMARK(BM_Part_TrainOn64);

// ---- the sample-efficiency target ----

void BM_SolveCartPole(benchmark::State& state) {
  const auto seed = static_cast<std::uint64_t>(state.range(0));
  long long steps_to_475 = 0;
  double last = 0.0;
  for (auto _ : state) {
    Rng rng = make_rng(seed);
    Dqn agent({}, rng);  // the defaults: tuned for CartPole-v1, 4-64-64-2
    CartPole env;
    CartPole eval_env;
    const DqnTrainingResult r = train_dqn(agent, env, eval_env, rng,
                                          {.steps = 100000,
                                           .eval_every = 5000,
                                           .eval_episodes = 100,
                                           .eval_seed = derive_seed(seed, 1000),
                                           .stop_at_return = 475.0});
    steps_to_475 = r.first_step_reaching(475.0);
    last = r.evaluations.empty() ? 0.0 : r.evaluations.back().mean_return;
  }
  state.counters["steps_to_475"] = static_cast<double>(steps_to_475 > 0 ? steps_to_475 : 0);
  state.counters["last_eval"] = last;
}
BENCHMARK(BM_SolveCartPole)
    ->DenseRange(1, 5)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
