// ThreadTeam: workers spin briefly for the next sweep (sweeps follow each other within
// microseconds), then sleep on the atomic.
#include "tabular/thread_team.hpp"

#include <fmt/format.h>

#include "mdp/errors.hpp"

namespace rl::tabular {

namespace {

constexpr int kSpins = 1 << 14;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Waits until `value` differs from `old` (spinning first, then blocking).
template <typename T>
T wait_change(const std::atomic<T>& value, T old) {
  for (int i = 0; i < kSpins; ++i) {
    const T now = value.load(std::memory_order_acquire);
    if (now != old) return now;
    cpu_relax();
  }
  value.wait(old, std::memory_order_acquire);
  return value.load(std::memory_order_acquire);
}

}  // namespace

ThreadTeam::ThreadTeam(int num_threads) {
  if (num_threads < 1 || num_threads > 256) {
    throw InvalidOption(
        fmt::format("threads = {} is out of range: expected 1 to 256", num_threads));
  }
  workers_.reserve(static_cast<std::size_t>(num_threads - 1));
  for (int part = 1; part < num_threads; ++part)
    workers_.emplace_back([this, part] { work(part); });
}

ThreadTeam::~ThreadTeam() {
  stop_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadTeam::run_parts(void* context, Trampoline trampoline) {
  if (workers_.empty()) {
    trampoline(context, 0);
    return;
  }
  context_ = context;
  trampoline_ = trampoline;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_acq_rel);  // publishes the task and pending_
  generation_.notify_all();
  trampoline(context, 0);
  for (int left = pending_.load(std::memory_order_acquire); left != 0;
       left = pending_.load(std::memory_order_acquire)) {
    wait_change(pending_, left);
  }
}

void ThreadTeam::work(int part) {
  unsigned seen = 0;
  while (true) {
    seen = wait_change(generation_, seen);
    if (stop_.load(std::memory_order_acquire)) return;
    trampoline_(context_, part);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace rl::tabular
