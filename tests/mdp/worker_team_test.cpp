#include "mdp/worker_team.hpp"

#include <atomic>
#include <chrono>
#include <ctime>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace rl {
namespace {

using ::testing::Each;
using ::testing::ElementsAre;

TEST(WorkerTeam, SizeCountsTheCallingThread) {
  EXPECT_EQ(WorkerTeam(1).size(), 1);
  EXPECT_EQ(WorkerTeam(3).size(), 3);
}

TEST(WorkerTeam, RejectsSizesOutOfRange) {
  EXPECT_THROW(WorkerTeam(0), InvalidOption);
  EXPECT_THROW(WorkerTeam(257), InvalidOption);
  try {
    WorkerTeam team(-2);
    FAIL() << "no exception";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("threads = -2"));
  }
}

TEST(WorkerTeam, EveryPartRunsExactlyOncePerRun) {
  for (int threads : {2, 3, 4}) {
    WorkerTeam team(threads);
    for (int parts : {1, 2, threads, 3 * threads + 1}) {
      std::vector<std::atomic<int>> count(static_cast<std::size_t>(parts));
      constexpr int kRuns = 200;
      for (int run = 0; run < kRuns; ++run) {
        team.run(parts, [&](int part) { count[static_cast<std::size_t>(part)].fetch_add(1); });
      }
      for (int part = 0; part < parts; ++part) {
        EXPECT_EQ(count[static_cast<std::size_t>(part)].load(), kRuns)
            << threads << " threads, " << parts << " parts, part " << part;
      }
    }
  }
}

TEST(WorkerTeam, RunWithoutPartCountRunsOnePartPerThread) {
  WorkerTeam team(3);
  std::vector<std::atomic<int>> count(3);
  team.run([&](int part) { count[static_cast<std::size_t>(part)].fetch_add(1); });
  EXPECT_EQ(count[0].load() + count[1].load() + count[2].load(), 3);
  EXPECT_EQ(count[0].load(), 1);
  EXPECT_EQ(count[1].load(), 1);
  EXPECT_EQ(count[2].load(), 1);
}

TEST(WorkerTeam, ManyConsecutiveRunsEachSeeTheWritesOfThePrevious) {
  // Each run adds 1 to every slot; a run that returned before a part finished, or a part run
  // twice, shows up as a slot behind or ahead of the run count.
  WorkerTeam team(3);
  constexpr int kParts = 7;
  std::vector<long long> slot(kParts, 0);  // plain ints: run() must order the writes
  constexpr int kRuns = 20'000;
  for (int run = 1; run <= kRuns; ++run) {
    team.run(kParts, [&](int part) {
      auto& x = slot[static_cast<std::size_t>(part)];
      if (x == run - 1) x = run;  // else stays behind
    });
  }
  EXPECT_THAT(slot, Each(kRuns));
}

TEST(WorkerTeam, PartZeroRunsOnTheCallingThread) {
  WorkerTeam team(2);
  const std::thread::id caller = std::this_thread::get_id();
  for (int run = 0; run < 100; ++run) {
    std::thread::id first;
    team.run(4, [&](int part) {
      if (part == 0) first = std::this_thread::get_id();
    });
    ASSERT_EQ(first, caller);
  }
}

TEST(WorkerTeam, SizeOneRunsInlineInOrder) {
  WorkerTeam team(1);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<int> order;
  bool all_on_caller = true;
  team.run(5, [&](int part) {
    order.push_back(part);
    all_on_caller = all_on_caller && std::this_thread::get_id() == caller;
  });
  EXPECT_THAT(order, ElementsAre(0, 1, 2, 3, 4));
  EXPECT_TRUE(all_on_caller);
}

TEST(WorkerTeam, PartsRunConcurrently) {
  // Part 0 (on the caller) waits for part 1: only a worker can run part 1 meanwhile.
  WorkerTeam team(2);
  std::atomic<bool> part1_done{false};
  bool part0_saw_part1 = false;
  team.run([&](int part) {
    if (part == 1) {
      part1_done = true;
      return;
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!part1_done && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    part0_saw_part1 = part1_done;
  });
  EXPECT_TRUE(part0_saw_part1);
}

TEST(WorkerTeam, ExceptionOfAWorkerPartPropagatesToTheCaller) {
  WorkerTeam team(3);
  for (int run = 0; run < 20; ++run) {
    try {
      team.run(6, [&](int part) {
        if (part == 4) throw std::runtime_error("part 4 failed");
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "part 4 failed");
    }
  }
  // The team still works afterwards.
  std::atomic<int> count{0};
  team.run(6, [&](int) { count.fetch_add(1); });
  EXPECT_EQ(count.load(), 6);
}

TEST(WorkerTeam, ExceptionOfTheCallersPartPropagates) {
  WorkerTeam team(2);
  EXPECT_THROW(team.run([&](int part) {
    if (part == 0) throw InvalidModel("part 0");
  }),
               InvalidModel);
  WorkerTeam inline_team(1);
  EXPECT_THROW(inline_team.run(3,
                               [&](int part) {
                                 if (part == 1) throw InvalidModel("part 1");
                               }),
               InvalidModel);
}

TEST(WorkerTeam, IdleWorkersUseNoCpu) {
  // Workers that spun between runs would burn about the whole wait in CPU time.
  WorkerTeam team(3);
  team.run([](int) {});
  const std::clock_t before = std::clock();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double cpu_seconds = static_cast<double>(std::clock() - before) / CLOCKS_PER_SEC;
  EXPECT_LT(cpu_seconds, 0.1);
}

}  // namespace
}  // namespace rl
