// Environment steps per second of the TD control learners on cliff walking (S&B Example 6.6),
// single-threaded: each step is the ε-greedy choice, the environment step and the update.
//
//   cmake --build build/release --target bench-control && build/release/bin/bench-control
//
// BM_Learner/<name>: whole episodes through run_episode (the loop is a template on the concrete
// final MdpEnvironment, so no step makes a virtual call, and no step allocates). The learner keeps
// learning across iterations after 1,000 warm-up episodes, so the figures are for the short
// episodes of a trained agent (about 15–25 steps, ε = 0.1, α = 0.5 as in Fig 6.4).
// items_per_second = environment steps per second.
// BM_Part<part>: the pieces alone (ε-greedy choice, greedy choice, env step, Q-learning update,
// one random draw), for seeing where the time goes.
#include <random>

#include <benchmark/benchmark.h>

#include "core/rng.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/double_q_learning.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/expected_sarsa.hpp"
#include "tabular/n_step_sarsa.hpp"
#include "tabular/q_learning.hpp"
#include "tabular/sarsa.hpp"
#include "tabular/sarsa_lambda.hpp"
#include "tabular/watkins_q_lambda.hpp"

namespace {

using namespace rl;
using namespace rl::tabular;

template <class L, class Options>
void episodes_loop(benchmark::State& state, Options options) {
  mdp::MdpEnvironment env(mdp::cliff_walking());
  L agent(env, options);
  Rng rng = make_rng(7);
  for (int e = 0; e < 1000; ++e) run_episode(env, agent, rng);  // warm-up: learn the cliff
  long long steps = 0;
  for (auto _ : state) {
    const EpisodeStats stats = run_episode(env, agent, rng);
    steps += stats.steps;
    benchmark::DoNotOptimize(stats.total_reward);
  }
  state.SetItemsProcessed(steps);
  state.counters["steps/episode"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
}

void BM_QLearning(benchmark::State& state) {
  episodes_loop<QLearning>(state, QLearningOptions{.alpha = 0.5, .epsilon = 0.1});
}
void BM_Sarsa(benchmark::State& state) {
  episodes_loop<Sarsa>(state, SarsaOptions{.alpha = 0.5, .epsilon = 0.1});
}
void BM_ExpectedSarsa(benchmark::State& state) {
  episodes_loop<ExpectedSarsa>(state, ExpectedSarsaOptions{.alpha = 0.5, .epsilon = 0.1});
}
void BM_DoubleQLearning(benchmark::State& state) {
  episodes_loop<DoubleQLearning>(state, DoubleQLearningOptions{.alpha = 0.5, .epsilon = 0.1});
}
void BM_NStepSarsa4(benchmark::State& state) {
  episodes_loop<NStepSarsa>(state, NStepSarsaOptions{.n = 4, .alpha = 0.5, .epsilon = 0.1});
}
// Replacing traces: with accumulating ones and α = 0.5 the values diverge after ~10^5 episodes
// here (a pair revisited in a loop gets a trace above 1/α), which SarsaLambda reports.
void BM_SarsaLambda09(benchmark::State& state) {
  episodes_loop<SarsaLambda>(
      state, SarsaLambdaOptions{
                 .lambda = 0.9, .trace = TraceKind::Replacing, .alpha = 0.5, .epsilon = 0.1});
}
void BM_WatkinsQLambda09(benchmark::State& state) {
  episodes_loop<WatkinsQLambda>(
      state, WatkinsQLambdaOptions{
                 .lambda = 0.9, .trace = TraceKind::Replacing, .alpha = 0.5, .epsilon = 0.1});
}
BENCHMARK(BM_QLearning);
BENCHMARK(BM_Sarsa);
BENCHMARK(BM_ExpectedSarsa);
BENCHMARK(BM_DoubleQLearning);
BENCHMARK(BM_NStepSarsa4);
BENCHMARK(BM_SarsaLambda09);
BENCHMARK(BM_WatkinsQLambda09);

// The pieces of one Q-learning step, each alone.
void BM_PartEpsilonGreedy(benchmark::State& state) {
  mdp::MdpEnvironment env(mdp::cliff_walking());
  QLearning agent(env, {.alpha = 0.5, .epsilon = 0.1});
  Rng rng = make_rng(7);
  for (int e = 0; e < 1000; ++e) run_episode(env, agent, rng);
  State s = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent.act(s, rng));
    s = s == 46 ? 0 : s + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
// The greedy choice alone on the rows of a trained agent: the plain arg-max greedy_action and
// greedy_action_branch_free (the same choices), which ε-greedy act() uses.
template <bool kBranchFree>
void BM_PartGreedyAction(benchmark::State& state) {
  mdp::MdpEnvironment env(mdp::cliff_walking());
  QLearning agent(env, {.alpha = 0.5, .epsilon = 0.1});
  Rng rng = make_rng(7);
  for (int e = 0; e < 1000; ++e) run_episode(env, agent, rng);
  const LegalActions& legal = agent.legal_actions();
  State s = 0;
  for (auto _ : state) {
    if constexpr (kBranchFree) {
      benchmark::DoNotOptimize(greedy_action_branch_free(agent.q(), s, legal, rng));
    } else {
      benchmark::DoNotOptimize(greedy_action(agent.q(), s, legal, rng));
    }
    s = s == 46 ? 0 : s + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_PartEnvironmentStep(benchmark::State& state) {
  mdp::MdpEnvironment env(mdp::cliff_walking());
  Rng rng = make_rng(7);
  env.reset(rng);
  Action a = 0;
  for (auto _ : state) {
    const StepResult r = env.step(a, rng);  // up, down, left, right in turn: never the goal
    benchmark::DoNotOptimize(r);
    a = (a + 1) & 3;
    if (r.terminated) env.reset(rng);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_PartQLearningUpdate(benchmark::State& state) {
  QLearning agent(48, 4, {.alpha = 0.5});
  State s = 0;
  for (auto _ : state) {
    const Update u = agent.update({s, 1, -1.0, s + 1, false, false});
    benchmark::DoNotOptimize(u.new_value);
    s = s == 46 ? 0 : s + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
// One 64-bit draw of rl::Rng (xoshiro256**) against std::mt19937_64, which it replaced: the
// ε-greedy choice draws once per step.
template <class Generator>
void BM_PartRandomDraw(benchmark::State& state) {
  Generator generator(7);
  for (auto _ : state) benchmark::DoNotOptimize(generator());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PartEpsilonGreedy);
BENCHMARK(BM_PartGreedyAction<false>)->Name("BM_PartGreedyAction/plain");
BENCHMARK(BM_PartGreedyAction<true>)->Name("BM_PartGreedyAction/branch_free");
BENCHMARK(BM_PartEnvironmentStep);
BENCHMARK(BM_PartQLearningUpdate);
BENCHMARK(BM_PartRandomDraw<Rng>);
BENCHMARK(BM_PartRandomDraw<std::mt19937_64>);

}  // namespace
