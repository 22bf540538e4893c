// WorkerTeam: the workers sleep on a condition variable between runs and claim parts under a
// mutex; the calling thread claims parts too, so a run never waits for a worker that has not
// started. A short, bounded watch before each sleep saves the wake-up between two quick runs.
#include "mdp/worker_team.hpp"

#include <chrono>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl {
namespace {

// How long a thread polls for what it waits on before it goes to sleep. Back-to-back sweeps of
// one solve follow each other within microseconds, and the two halves of a sweep end within
// microseconds of each other, while waking a sleeping thread costs about as much as sweeping
// 10,000 states: polling for 20 µs keeps a 300 × 300 sweep on 2 threads as fast as with threads
// that never sleep (bench-dp). It is bounded, so an idle team costs nothing. Next to a busy core
// a polling thread takes some time from the thread doing the work: 2 threads stay at 0.9–0.95 of
// 1 thread there with 20 µs or 50 µs of polling, and yielding instead of polling falls to 0.1
// (bench-dp's Busy benchmarks). Sweeps too small to pay for a second thread run on one
// (ParallelSweep).
constexpr std::chrono::microseconds kWatch{20};

// Polls done() until it is true or kWatch has passed; true if it became true.
template <class Done>
bool watch_for(const Done& done) {
  const auto until = std::chrono::steady_clock::now() + kWatch;
  for (int polls = 1;; ++polls) {
    if (done()) return true;
    if (polls % 64 == 0 && std::chrono::steady_clock::now() >= until) return done();
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
}

}  // namespace

WorkerTeam::WorkerTeam(int num_threads) {
  if (num_threads < 1 || num_threads > 256) {
    throw InvalidOption(
        fmt::format("threads = {} is out of range: expected 1 to 256", num_threads));
  }
  workers_.reserve(static_cast<std::size_t>(num_threads - 1));
  for (int i = 1; i < num_threads; ++i) {
    workers_.emplace_back([this](const std::stop_token& stop) { work(stop); });
  }
}

WorkerTeam::~WorkerTeam() {
  for (std::jthread& worker : workers_) worker.request_stop();  // wakes them all at once
  workers_.clear();                                             // joins
}

void WorkerTeam::run(int parts, const std::function<void(int part)>& task) {
  if (workers_.empty() || parts <= 1) {
    for (int part = 0; part < parts; ++part) task(part);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    task_ = &task;
    parts_ = parts;
    next_part_ = 1;  // part 0 is the caller's
    running_ = 0;
    error_ = nullptr;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  run_part(task, 0);
  std::unique_lock lock(mutex_);
  while (next_part_ < parts_) {  // parts no worker has claimed yet
    const int part = next_part_++;
    lock.unlock();
    run_part(task, part);
    lock.lock();
  }
  if (running_.load(std::memory_order_acquire) > 0) {
    lock.unlock();
    watch_for([this] { return running_.load(std::memory_order_acquire) == 0; });
    lock.lock();
  }
  done_.wait(lock, [this] { return running_ == 0; });
  task_ = nullptr;
  const std::exception_ptr error = std::exchange(error_, nullptr);
  lock.unlock();
  if (error) std::rethrow_exception(error);
}

void WorkerTeam::run_part(const std::function<void(int)>& task, int part) noexcept {
  try {
    task(part);
  } catch (...) {
    const std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    next_part_ = parts_;  // start no further part
  }
}

void WorkerTeam::work(const std::stop_token& stop) {
  std::uint64_t seen = 0;  // the last run this worker took part in
  std::unique_lock lock(mutex_);
  while (true) {
    if (task_ == nullptr || next_part_ >= parts_) {
      // Watches for the next run for a moment, then sleeps until one has a part left (or the
      // team stops).
      lock.unlock();
      watch_for([&] {
        return generation_.load(std::memory_order_acquire) != seen || stop.stop_requested();
      });
      lock.lock();
      if (!wake_.wait(lock, stop, [this] { return task_ != nullptr && next_part_ < parts_; })) {
        return;
      }
    }
    seen = generation_.load(std::memory_order_relaxed);
    const std::function<void(int)>& task = *task_;
    const int part = next_part_++;
    ++running_;
    lock.unlock();
    run_part(task, part);
    lock.lock();
    if (--running_ == 0 && next_part_ >= parts_) done_.notify_one();
  }
}

}  // namespace rl
