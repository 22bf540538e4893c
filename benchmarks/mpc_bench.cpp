// Model-predictive control on Pendulum-v1 (deep/cem.hpp, deep/random_shooting.hpp,
// deep/model_based_rl.hpp), one control step = one full plan from the current state:
//
//   cmake --preset release && cmake --build --preset release --target bench-mpc
//   build/release/bin/bench-mpc
//
// BM_CemStep_TrueModel: CEM with Pendulum's own dynamics (deep/pendulum_model.hpp) at the default
// options (H = 30, P = 300, 5 iterations, 10 % elites): 45,000 simulated steps per control step.
// Real time at Pendulum's dt = 0.05 s is 20 control steps per second, 50 ms each.
// BM_RandomShootingStep_TrueModel: random shooting with the same number of simulated steps
// (P = 1500, H = 30).
// BM_CemStep_Ensemble: CEM through a learned ensemble at ModelBasedOptions' defaults (3 members
// of {64} ReLU, H = 15, P = 200, 3 iterations): 135 forward passes of 200 columns.
// Each run steps the pendulum with the planned torque, so the warm start is exercised.
// Measured on one idle core (taskset -c 1), dev build (-O2) / -O3 -march=native: CEM with the true
// model 2.3 / 2.4 ms, random shooting 1.1 / 1.2 ms, CEM through the ensemble 4.4 / 2.5 ms per
// control step. The true model's cost is mostly sin, fmod and the Box-Muller draws.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/rng.hpp"
#include "deep/cem.hpp"
#include "deep/flush_denormals.hpp"
#include "deep/model_based_rl.hpp"
#include "deep/pendulum.hpp"
#include "deep/pendulum_model.hpp"
#include "deep/random_shooting.hpp"

namespace {

using namespace rl;
using namespace rl::deep;

// Plans and steps the pendulum; resets it every 200 steps as an episode would.
void control_loop(benchmark::State& state, MpcPlanner& planner, BatchModel& model, bool observe) {
  Pendulum env;
  Rng rng = make_rng(1);
  env.reset(rng);
  Eigen::VectorXd s(model.state_size());
  for (auto _ : state) {
    if (observe) {
      s = as_vector(env.observation());
    } else {
      s << env.state()[0], env.state()[1];
    }
    const std::span<const double> a = planner.act(model, s, rng);
    if (env.step_torque(a[0]).truncated) {
      env.reset(rng);
      planner.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());  // control steps per second
}

void BM_CemStep_TrueModel(benchmark::State& state) {
  PendulumModel model;
  CemPlanner cem(CemOptions{}, model.action_box());
  control_loop(state, cem, model, false);
}
BENCHMARK(BM_CemStep_TrueModel)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_RandomShootingStep_TrueModel(benchmark::State& state) {
  PendulumModel model;
  RandomShootingPlanner rs({.horizon = 30, .population = 1500}, model.action_box());
  control_loop(state, rs, model, false);
}
BENCHMARK(BM_RandomShootingStep_TrueModel)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_CemStep_Ensemble(benchmark::State& state) {
  const FlushDenormals flush;
  Rng rng = make_rng(2);
  const ModelBasedOptions o;
  ModelBasedRl mb(std::make_unique<Pendulum>(), pendulum_observation_reward(), o, rng);
  mb.iterate(rng);  // the random data and the first fit: a trained, not a random, network
  control_loop(state, mb.planner(), mb.model(), true);
}
BENCHMARK(BM_CemStep_Ensemble)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
