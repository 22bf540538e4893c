// Environment steps per second of the control environments, and of semi-gradient SARSA with tile
// coding on Mountain Car (S&B §10.1), single-threaded.
//
//   cmake --build build/release --target bench-fa && build/release/bin/bench-fa
//
// BM_EnvStep<Env>: step() with uniformly random actions, reset() when an episode ends (counted in
// the steps' time). BM_EnvStepVirtual<Env>: the same through a ControlEnvironment&, to see what
// the virtual call costs. BM_PendulumContinuous: step_continuous() with random torques.
// BM_TileCoder: one active_tiles() call (8 tilings, 2-D). BM_SemiGradientSarsa: whole episodes
// through run_sarsa_episode (ε-greedy choice, env step, eq. 10.1 update) after 300 warm-up
// episodes, so the figures are for a trained agent's ~110-step episodes.
// items_per_second = environment steps (or tile-coder calls) per second.
#include <benchmark/benchmark.h>

#include "core/rng.hpp"
#include "deep/acrobot.hpp"
#include "deep/cartpole.hpp"
#include "deep/mountain_car.hpp"
#include "deep/pendulum.hpp"
#include "deep/semi_gradient_sarsa.hpp"
#include "deep/tile_coding.hpp"

namespace {

using namespace rl;
using namespace rl::deep;

template <class Env, class EnvRef = Env&>
void env_steps(benchmark::State& state) {
  Env concrete;
  EnvRef env = concrete;
  Rng rng = make_rng(3);
  env.reset(rng);
  const int actions = env.num_actions();
  double sum = 0.0;
  for (auto _ : state) {
    const ControlStep s = env.step(uniform_int(rng, actions), rng);
    sum += s.observation[0];
    if (s.terminated || s.truncated) env.reset(rng);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

void BM_PendulumContinuous(benchmark::State& state) {
  Pendulum env;
  Rng rng = make_rng(4);
  env.reset(rng);
  double sum = 0.0;
  for (auto _ : state) {
    const double u = 4.0 * uniform01(rng) - 2.0;
    const ControlStep s = env.step_continuous({&u, 1}, rng);
    sum += s.reward;
    if (s.truncated) env.reset(rng);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

void BM_TileCoder(benchmark::State& state) {
  const TileCoder coder({-1.2, -0.07}, {0.6, 0.07});
  Rng rng = make_rng(5);
  int tiles[8];
  double x[2] = {-0.5, 0.0};
  long long sum = 0;
  for (auto _ : state) {
    x[0] = -1.2 + 1.8 * uniform01(rng);
    coder.active_tiles(x, tiles);
    sum += tiles[7];
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

void BM_SemiGradientSarsa(benchmark::State& state) {
  MountainCar env;
  SemiGradientSarsa agent(TileCoder({-1.2, -0.07}, {0.6, 0.07}), 3, {.alpha = 0.5});
  Rng rng = make_rng(6);
  for (int e = 0; e < 300; ++e) run_sarsa_episode(env, agent, rng);
  long long steps = 0;
  for (auto _ : state) {
    const SarsaEpisode e = run_sarsa_episode(env, agent, rng);
    steps += e.steps;
    benchmark::DoNotOptimize(e.total_reward);
  }
  state.SetItemsProcessed(steps);
  state.counters["steps/episode"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK_TEMPLATE(env_steps, CartPole)->Name("BM_EnvStep/CartPole-v1");
BENCHMARK_TEMPLATE(env_steps, MountainCar)->Name("BM_EnvStep/MountainCar-v0");
BENCHMARK_TEMPLATE(env_steps, Acrobot)->Name("BM_EnvStep/Acrobot-v1");
BENCHMARK_TEMPLATE(env_steps, Pendulum)->Name("BM_EnvStep/Pendulum-v1-discrete");
BENCHMARK_TEMPLATE(env_steps, CartPole, ControlEnvironment&)->Name("BM_EnvStepVirtual/CartPole-v1");
BENCHMARK_TEMPLATE(env_steps, MountainCar, ControlEnvironment&)
    ->Name("BM_EnvStepVirtual/MountainCar-v0");
BENCHMARK(BM_PendulumContinuous)->Name("BM_EnvStep/Pendulum-v1-continuous");
BENCHMARK(BM_TileCoder);
BENCHMARK(BM_SemiGradientSarsa)->Name("BM_SemiGradientSarsa/MountainCar-v0");
