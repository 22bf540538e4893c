// Dynamic-programming throughput: value iteration and iterative policy evaluation.
//
// Problems: the N×N open gridworld (4 actions, −1 per step, absorbing goal; N = 100, 300, 1000)
// and a random MDP (S = 10^5, A = 4, 5 successors per pair), both at γ = 0.99.
// Counters: `backups/s` = state-action backups per second (pairs × sweeps / time); for the
// solve benchmarks also the sweeps and policy-iteration rounds to convergence. The last group
// builds and solves the large open maps of lesson-dp --map at γ = 1 (N = 100 and 1000).
//
//   cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
//   cmake --build build/release --target bench-dp && build/release/bin/bench-dp
//
// The peer (AI-Toolbox's sparse ValueIteration on the same gridworld, γ = 0.99, tolerance 1e-6,
// one thread, measured on this machine): 5.2e8 backups/s, 199 sweeps and 15 ms for N = 100,
// 599 sweeps and 0.42 s for N = 300.
#include <atomic>
#include <map>
#include <memory>
#include <thread>

#include <benchmark/benchmark.h>

#include "mdp/gridworlds.hpp"
#include "mdp/policy.hpp"
#include "mdp/random_mdp.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/policy_iteration.hpp"
#include "tabular/value_iteration.hpp"

namespace {

using rl::mdp::FiniteMdp;
using rl::mdp::TabularPolicy;
using rl::tabular::EvaluationMethod;
using rl::tabular::InitialValues;
using rl::tabular::StateOrder;
using rl::tabular::SweepMode;

constexpr double kGamma = 0.99;
constexpr double kTolerance = 1e-6;

// Models are built once per process (N = 1000 takes about a second).
const FiniteMdp& gridworld(int n) {
  static std::map<int, std::unique_ptr<FiniteMdp>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<FiniteMdp>(rl::mdp::open_gridworld(n));
  return *slot;
}

const FiniteMdp& random_model() {
  static const FiniteMdp mdp = rl::mdp::random_mdp(
      {.states = 100'000, .actions = 4, .branching = 5, .seed = 1, .gamma = kGamma});
  return mdp;
}

void set_rate(benchmark::State& state, long long backups_per_iteration) {
  state.counters["backups/s"] = benchmark::Counter(
      static_cast<double>(backups_per_iteration) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

// --- One sweep at a time: the raw throughput of the inner loop. -----------------------------

void value_iteration_sweeps(benchmark::State& state, const FiniteMdp& mdp, int threads,
                            SweepMode mode) {
  rl::tabular::ValueIteration vi(
      mdp, {.gamma = kGamma, .mode = mode, .order = StateOrder::Index, .threads = threads});
  for (auto _ : state) benchmark::DoNotOptimize(vi.sweep());
  set_rate(state, vi.backups_per_sweep());
}

void evaluation_sweeps(benchmark::State& state, const FiniteMdp& mdp, int threads) {
  rl::tabular::IterativePolicyEvaluation evaluation(mdp, TabularPolicy::uniform(mdp),
                                                    {.gamma = kGamma, .threads = threads});
  for (auto _ : state) benchmark::DoNotOptimize(evaluation.sweep());
  set_rate(state, evaluation.backups_per_sweep());
}

void BM_ValueIterationSweep_Grid(benchmark::State& state) {
  value_iteration_sweeps(state, gridworld(static_cast<int>(state.range(0))),
                         static_cast<int>(state.range(1)), SweepMode::Synchronous);
}
void BM_ValueIterationSweepInPlace_Grid(benchmark::State& state) {
  value_iteration_sweeps(state, gridworld(static_cast<int>(state.range(0))), 1, SweepMode::InPlace);
}
void BM_EvaluationSweep_Grid(benchmark::State& state) {
  evaluation_sweeps(state, gridworld(static_cast<int>(state.range(0))),
                    static_cast<int>(state.range(1)));
}
void BM_ValueIterationSweep_Random(benchmark::State& state) {
  value_iteration_sweeps(state, random_model(), static_cast<int>(state.range(0)),
                         SweepMode::Synchronous);
}
void BM_EvaluationSweep_Random(benchmark::State& state) {
  evaluation_sweeps(state, random_model(), static_cast<int>(state.range(0)));
}

BENCHMARK(BM_ValueIterationSweep_Grid)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{100, 300, 1000}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_ValueIterationSweepInPlace_Grid)
    ->ArgNames({"N"})
    ->Args({100})
    ->Args({300})
    ->Args({1000})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluationSweep_Grid)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{100, 300, 1000}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_ValueIterationSweep_Random)
    ->ArgNames({"threads"})
    ->Args({1})
    ->Args({2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_EvaluationSweep_Random)
    ->ArgNames({"threads"})
    ->Args({1})
    ->Args({2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// --- A busy machine: the same sweeps while another thread spins on one core. ---------------
//
// On a machine shared with other work a sweep split over threads must not wait for a part whose
// thread has no core: 2 threads should stay at least as fast as 1 (target ≥ 0.9×).

// A thread that keeps one core busy from construction to destruction.
class BusyCore {
 public:
  BusyCore()
      : spinner_([this] {
          while (!stop_.load(std::memory_order_relaxed)) benchmark::ClobberMemory();
        }) {}
  ~BusyCore() { stop_.store(true, std::memory_order_relaxed); }
  BusyCore(const BusyCore&) = delete;
  BusyCore& operator=(const BusyCore&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::jthread spinner_;  // declared last: joined before stop_ is destroyed
};

void BM_ValueIterationSweepBusy_Grid(benchmark::State& state) {
  const FiniteMdp& mdp = gridworld(static_cast<int>(state.range(0)));
  const BusyCore busy;
  value_iteration_sweeps(state, mdp, static_cast<int>(state.range(1)), SweepMode::Synchronous);
}
BENCHMARK(BM_ValueIterationSweepBusy_Grid)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{100, 300}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// --- Time to solution, everything included (packing, sweeps, greedy policy). ---------------

// mode 0: synchronous, 1 thread, V₀ = 0 (the peer's setting); 1: the same on 2 threads;
// 2: in place, backwards from the goal, from the lower bound V₀ = min r / (1 − γ).
void BM_ValueIterationSolve_Grid(benchmark::State& state) {
  const FiniteMdp& mdp = gridworld(static_cast<int>(state.range(0)));
  const int mode = static_cast<int>(state.range(1));
  const rl::tabular::ValueIterationOptions options{
      .gamma = kGamma,
      .theta = kTolerance,
      .mode = mode == 2 ? SweepMode::InPlace : SweepMode::Synchronous,
      .order = mode == 2 ? StateOrder::BackwardFromTerminals : StateOrder::Index,
      .initial = mode == 2 ? InitialValues::LowerBound : InitialValues::Zero,
      .threads = mode == 1 ? 2 : 1};
  int sweeps = 0;
  long long backups = 0;
  for (auto _ : state) {
    const rl::tabular::ValueIterationResult r = rl::tabular::value_iteration(mdp, options);
    sweeps = r.sweeps;
    backups = r.backups_per_sweep * r.sweeps;
    if (!r.converged) state.SkipWithError("value iteration did not converge");
  }
  state.counters["sweeps"] = sweeps;
  set_rate(state, backups);
}
BENCHMARK(BM_ValueIterationSolve_Grid)
    ->ArgNames({"N", "mode"})
    ->ArgsProduct({{100, 300}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// evaluation 0: exact (sparse LU); 1: iterative, in place, backwards from the goal; 2: modified
// (the same sweeps, improved early while the policy still changes; see EvaluationMethod).
EvaluationMethod evaluation_method(long long arg) {
  if (arg == 0) return EvaluationMethod::Exact;
  return arg == 1 ? EvaluationMethod::Iterative : EvaluationMethod::Modified;
}

// Times policy_iteration(mdp, options) and reports its iterations and evaluation sweeps.
void solve_by_policy_iteration(benchmark::State& state, const FiniteMdp& mdp,
                               const rl::tabular::PolicyIterationOptions& options) {
  int iterations = 0;
  int sweeps = 0;
  for (auto _ : state) {
    const rl::tabular::PolicyIterationResult r = rl::tabular::policy_iteration(mdp, options);
    iterations = r.iterations;
    sweeps = 0;
    for (int s : r.sweeps_per_iteration) sweeps += s;
    if (!r.converged) state.SkipWithError("policy iteration did not converge");
  }
  state.counters["iterations"] = iterations;
  state.counters["sweeps"] = sweeps;
}

void BM_PolicyIterationSolve_Grid(benchmark::State& state) {
  const FiniteMdp& mdp = gridworld(static_cast<int>(state.range(0)));
  const rl::tabular::PolicyIterationOptions options{.gamma = kGamma,
                                                    .evaluation = evaluation_method(state.range(1)),
                                                    .theta = kTolerance,
                                                    .mode = SweepMode::InPlace,
                                                    .order = StateOrder::BackwardFromTerminals};
  solve_by_policy_iteration(state, mdp, options);
}
BENCHMARK(BM_PolicyIterationSolve_Grid)
    ->ArgNames({"N", "evaluation"})
    ->ArgsProduct({{100, 300}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// --- Large maps as lesson-dp --map loads them: γ = 1, −1 a step, S and G in opposite corners. --

// Building the model: MdpBuilder::build() && moves the names and the grid into the FiniteMdp
// and frees the transitions (N = 1000: 10^6 states, 4·10^6 outcomes).
void BM_BuildOpenGridworld(benchmark::State& state) {
  for (auto _ : state) {
    const FiniteMdp mdp = rl::mdp::open_gridworld(static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(mdp.num_outcomes());
  }
}
BENCHMARK(BM_BuildOpenGridworld)
    ->ArgNames({"N"})
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);

// Modified policy iteration at γ = 1 (where a full evaluation of the random policy mixes very
// slowly), in place backwards from the goal, θ = 1e-4 as the lesson's comparison.
void BM_ModifiedPolicyIterationGamma1_Grid(benchmark::State& state) {
  const FiniteMdp& mdp = gridworld(static_cast<int>(state.range(0)));
  const rl::tabular::PolicyIterationOptions options{.gamma = 1.0,
                                                    .evaluation = EvaluationMethod::Modified,
                                                    .theta = 1e-4,
                                                    .mode = SweepMode::InPlace,
                                                    .order = StateOrder::BackwardFromTerminals};
  solve_by_policy_iteration(state, mdp, options);
}
BENCHMARK(BM_ModifiedPolicyIterationGamma1_Grid)
    ->ArgNames({"N"})
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
