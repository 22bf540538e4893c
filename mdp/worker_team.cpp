// WorkerTeam: the workers sleep on a condition variable between runs and claim parts under a
// mutex; the calling thread claims parts too, so a run never waits for a worker that has not
// started. A short, bounded watch before each sleep saves the wake-up between two quick runs.
#include "mdp/worker_team.hpp"

#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl {
namespace {

// How many times a thread polls for what it waits on before it goes to sleep: a few
// microseconds, about what one wake-up costs. Polling longer keeps two quick sweeps from paying
// a wake-up between them on an idle machine, but on a machine whose other core is busy a
// polling worker takes time from the thread doing the work (bench-dp's Busy benchmarks: 64 polls
// keep 2 threads at about 0.9 of 1 thread on the smallest sweeps there, 50 µs of polling drops
// it to 0.7, and yielding instead of polling to 0.1).
constexpr int kWatchPolls = 256;

// Polls done() up to kWatchPolls times; true if it became true.
template <class Done>
bool watch_for(const Done& done) {
  for (int polls = 0; polls < kWatchPolls; ++polls) {
    if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  return done();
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
