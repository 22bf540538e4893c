// A few worker threads kept alive across many short parallel loops (the sweeps of one value
// iteration, the runs of one experiment). Each loop is one run(task) call: task(part) runs once
// for every part = 0..parts−1, and run() returns when every part is done.
//
// Between runs the workers sleep on a condition variable, so an idle team costs no CPU, and a
// team on a machine whose cores are busy with other work does not compete with it. Before going
// to sleep, a worker that has just finished a part watches for the next run for 20 microseconds
// (as OpenMP's runtime polls before it blocks), and so does the caller waiting for the last part:
// the sweeps of one solve follow each other that closely, and waking a sleeping thread costs about
// as much as a whole sweep of a small model. The parts are handed out one at a time: the calling
// thread takes part 0 and then any part no worker has claimed yet, so a worker that is slow to
// wake (its core busy elsewhere) delays nothing.
//
// Which thread runs which part is not fixed, but what a part computes is: a task whose parts
// write disjoint outputs (a synchronous sweep split by state ranges) gives bit-for-bit the same
// results on any number of threads.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rl {

class WorkerTeam {
 public:
  // Starts num_threads − 1 workers; throws InvalidOption unless 1 ≤ num_threads ≤ 256.
  explicit WorkerTeam(int num_threads);
  ~WorkerTeam();
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;

  // The number of threads, the calling thread included.
  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // task(part) for part = 0..size()−1.
  void run(const std::function<void(int part)>& task) { run(size(), task); }

  // task(part) for part = 0..parts−1, each exactly once, part 0 on the calling thread (with one
  // thread, or one part, every part runs on it, in order). If a part throws, parts not yet
  // started are skipped and run() rethrows the first exception once the started ones are done.
  // One run at a time: run() is not to be called from a task or from two threads at once.
  void run(int parts, const std::function<void(int part)>& task);

 private:
  void work(const std::stop_token& stop);
  // task(part), recording an exception (and skipping the unclaimed parts) instead of throwing.
  void run_part(const std::function<void(int)>& task, int part) noexcept;

  std::mutex mutex_;
  std::condition_variable_any wake_;  // workers: a run has parts left, or the team stops
  std::condition_variable done_;      // the caller: the last started part has finished
  // The current run, guarded by mutex_.
  const std::function<void(int)>* task_ = nullptr;  // null between runs
  int parts_ = 0;
  int next_part_ = 0;  // the first part nobody has claimed yet
  // Parts claimed by workers and not finished: written under mutex_, read without it by the
  // caller's short watch before it sleeps.
  std::atomic<int> running_ = 0;
  // Counts the runs: written under mutex_, read without it by a worker's watch for the next run.
  std::atomic<std::uint64_t> generation_ = 0;
  std::exception_ptr error_;
  std::vector<std::jthread> workers_;  // last: stopped and joined before the members above go
};

}  // namespace rl
