// A few worker threads kept alive across the sweeps of one run, for synchronous sweeps split by
// state range. Each sweep is one run(task) call: task(part) runs for part = 0..size()−1, part 0
// on the calling thread, and run() returns when every part is done.
//
// A synchronous sweep reads only v_k and writes each v_{k+1}(s) once, so splitting it over threads
// gives bit-for-bit the same values as one thread (and max |Δ| is the max of the parts' maxima).
#pragma once

#include <atomic>
#include <memory>
#include <type_traits>
#include <thread>
#include <vector>

namespace rl::tabular {

// One slot per thread for a per-sweep result, each on its own cache line (no false sharing).
struct alignas(64) PartResult {
  double value = 0.0;
};

class ThreadTeam {
 public:
  explicit ThreadTeam(int num_threads);  // starts num_threads − 1 workers; throws InvalidOption < 1
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs task(part) on every part; `task` is any callable taking an int (a lambda, usually).
  template <typename Task>
  void run(Task&& task) {
    using T = std::remove_reference_t<Task>;
    run_parts(const_cast<void*>(static_cast<const void*>(std::addressof(task))),
              [](void* context, int part) { (*static_cast<T*>(context))(part); });
  }

 private:
  using Trampoline = void (*)(void* context, int part);
  void run_parts(void* context, Trampoline trampoline);
  void work(int part);

  std::vector<std::thread> workers_;
  void* context_ = nullptr;  // the task of the current run, called through trampoline_
  Trampoline trampoline_ = nullptr;
  // Each on its own cache line: the main thread writes generation_, the workers pending_.
  alignas(64) std::atomic<unsigned> generation_{0};  // bumped once per run(); workers wait for it
  alignas(64) std::atomic<int> pending_{0};          // workers still busy with the current run
  alignas(64) std::atomic<bool> stop_{false};
};

}  // namespace rl::tabular
