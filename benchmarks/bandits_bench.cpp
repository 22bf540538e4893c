// Pulls per second of every bandit agent on the 10-armed testbed, and of the experiment runner.
//
//   cmake --build build/release --target bench-bandits && build/release/bin/bench-bandits
//
// BM_Agent/<name>: one select + pull + update per iteration, on one testbed instance (Bernoulli
// arms for Beta Thompson sampling), so items_per_second is pulls per second of that agent.
// BM_Figure22/threads:N: the whole S&B Fig 2.2 experiment (2000 runs × 1000 steps × 3 agents).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bandits/agents.hpp"
#include "bandits/experiment.hpp"
#include "bandits/testbed.hpp"
#include "core/rng.hpp"

namespace {

using namespace rl::bandits;

constexpr int kArms = 10;

template <class A>
void pull_loop(benchmark::State& state, A agent, ArmKind kind) {
  rl::Rng testbed_rng = rl::make_rng(42, 0);
  Testbed testbed = make_testbed({.arms = kArms, .kind = kind}, testbed_rng);
  rl::Rng agent_rng = rl::make_rng(42, 1);
  rl::Rng reward_rng = rl::make_rng(42, 2);
  int steps = 0;
  for (auto _ : state) {
    if (++steps > 1000) {  // keep t in the range of a typical run (schedules, ln t, posteriors)
      agent.reset();
      steps = 1;
    }
    const int arm = agent.select(agent_rng);
    const double reward = testbed.pull(arm, reward_rng);
    benchmark::DoNotOptimize(agent.update(arm, reward));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(agent.name());
}

template <BanditAgent A>
void register_agent(const std::string& name, A agent, ArmKind kind = ArmKind::Gaussian) {
  benchmark::RegisterBenchmark(
      ("BM_Agent/" + name).c_str(),
      [agent, kind](benchmark::State& state) { pull_loop(state, agent, kind); });
}

void register_agents() {
  register_agent("greedy", EpsilonGreedy(kArms, {.epsilon = 0.0}));
  register_agent("eps-greedy", EpsilonGreedy(kArms, {.epsilon = 0.1}));
  register_agent("eps-greedy-alpha", EpsilonGreedy(kArms, {.epsilon = 0.1, .alpha = 0.1}));
  register_agent("eps-greedy-course-notes",
                 EpsilonGreedy(kArms, {.epsilon = 1.0, .schedule = EpsilonDecay::CourseNotes}));
  register_agent("optimistic",
                 EpsilonGreedy(kArms, {.epsilon = 0.0, .alpha = 0.1, .initial_value = 5.0}));
  register_agent("explore-first", ExploreFirst(kArms, {.pulls_per_arm = 10}));
  register_agent("ucb", Ucb(kArms, {.c = 2.0}));
  register_agent("gradient", GradientBandit(kArms, {.alpha = 0.1}));
  register_agent("softmax", Softmax(kArms, {.temperature = 0.1}));
  register_agent("thompson-gaussian", GaussianThompson(kArms));
  register_agent("thompson-beta", BetaThompson(kArms), ArmKind::Bernoulli);
}

void BM_Figure22(benchmark::State& state) {
  const std::vector<Agent> agents = {EpsilonGreedy(kArms, {.epsilon = 0.0}),
                                     EpsilonGreedy(kArms, {.epsilon = 0.01}),
                                     EpsilonGreedy(kArms, {.epsilon = 0.1})};
  ExperimentOptions options{.runs = 2000,
                            .steps = 1000,
                            .seed = 1,
                            .threads = static_cast<int>(state.range(0)),
                            .record_steps = {}};
  long long pulls = 0;
  for (auto _ : state) {
    const ExperimentResult result = run_experiment(TestbedOptions{}, agents, options);
    pulls += result.pulls;
    benchmark::DoNotOptimize(result.agents.back().optimal.mean.back());
  }
  state.SetItemsProcessed(pulls);
}
BENCHMARK(BM_Figure22)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

const int registered = (register_agents(), 0);

}  // namespace
