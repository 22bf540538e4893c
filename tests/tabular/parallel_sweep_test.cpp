#include "tabular/parallel_sweep.hpp"

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/random_mdp.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

TEST(ParallelSweep, RangesCoverEveryRowOnceAndTheResultIsTheirMax) {
  // 101 rows with 0..4 thousand entries each (200,000 in all: worth splitting on 2 to 6
  // threads).
  std::vector<int> row_begin = {0};
  for (int r = 0; r < 101; ++r) row_begin.push_back(row_begin.back() + 1000 * (r % 5));
  for (int threads : {1, 2, 3, 6}) {
    ParallelSweep sweep(row_begin, threads);
    EXPECT_EQ(sweep.threads(), threads);
    EXPECT_EQ(sweep.ranges(), threads == 1 ? 1 : 4 * threads);
    std::mutex mutex;
    std::vector<int> visits(101, 0);
    const double delta = sweep.run([&](int begin, int end) {
      const std::lock_guard lock(mutex);
      for (int r = begin; r < end; ++r) ++visits[static_cast<std::size_t>(r)];
      return end > begin ? static_cast<double>(end - 1) : 0.0;  // the max row of the range
    });
    EXPECT_EQ(visits, std::vector<int>(101, 1)) << threads << " threads";
    EXPECT_EQ(delta, 100.0);
  }
}

TEST(ParallelSweep, ASmallModelIsSweptByTheCallingThreadAlone) {
  // 40,000 entries (a 100 × 100 grid's state-action pairs): below 32,768 a thread on 2 threads.
  const std::vector<int> small = {0, 20'000, 40'000};
  ParallelSweep sweep(small, 2);
  EXPECT_EQ(sweep.ranges(), 1);
  int calls = 0;
  EXPECT_EQ(sweep.run([&](int begin, int end) {
    ++calls;
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(end, 2);
    return 1.5;
  }),
            1.5);
  EXPECT_EQ(calls, 1);
  // 70,000 entries are split.
  EXPECT_EQ(ParallelSweep({0, 35'000, 70'000}, 2).ranges(), 8);
}

TEST(ParallelSweep, ValueIterationIsBitIdenticalOnOneTwoAndThreeThreads) {
  // Large enough to be split on 3 threads (over 3 × 32,768 state-action pairs).
  const auto random = mdp::random_mdp({.states = 30'000, .actions = 4, .branching = 5, .seed = 3});
  const auto grid = mdp::open_gridworld(200);  // deterministic: the packed model's other branch
  for (const mdp::FiniteMdp* model : {&random, &grid}) {
    const ValueIterationResult one = value_iteration(*model, {.gamma = 0.9, .theta = 1e-8});
    for (int threads : {2, 3}) {
      const ValueIterationResult many =
          value_iteration(*model, {.gamma = 0.9, .theta = 1e-8, .threads = threads});
      EXPECT_EQ(one.sweeps, many.sweeps) << threads;
      EXPECT_EQ(one.residuals, many.residuals) << threads;
      EXPECT_TRUE(one.values == many.values) << threads;  // bit for bit
      EXPECT_EQ(one.optimal_actions, many.optimal_actions) << threads;
    }
  }
}

TEST(ParallelSweep, PolicyEvaluationIsBitIdenticalOnOneTwoAndThreeThreads) {
  // Large enough to be split on 3 threads: 20,000 states with about 8 chain entries each (4
  // actions with 1 to 3 successors), over 3 × 32,768.
  const auto mdp = testing::random_test_mdp(20'000, 4, 5, 10);
  const auto pi = testing::random_policy(mdp, 6);
  const EvaluationResult one = evaluate_policy(mdp, pi, {.gamma = 0.9, .theta = 1e-8});
  for (int threads : {2, 3}) {
    const EvaluationResult many =
        evaluate_policy(mdp, pi, {.gamma = 0.9, .theta = 1e-8, .threads = threads});
    EXPECT_EQ(one.sweeps, many.sweeps) << threads;
    EXPECT_EQ(one.residuals, many.residuals) << threads;
    EXPECT_TRUE(one.values == many.values) << threads;  // bit for bit
  }
}

}  // namespace
}  // namespace rl::tabular
