/** @file Runs independent work items on a few threads; results do not depend on how many.
And a periodic task on a thread of its own. **/
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace polywear {

/** Calls fn(i) for i < n on up to `jobs` threads (jobs ≤ 1: in this thread). If items
throw, the exception of the lowest index is rethrown after all threads have stopped;
items not yet started are skipped once one has failed. **/
inline void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= n || failed.load()) return;
      try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  const std::size_t threads =
      std::min<std::size_t>(n, jobs > 1 ? static_cast<std::size_t>(jobs) : 1);
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

/** Calls fn() at once and then every `period` on a thread of its own (a progress reporter
polling the work's counters), until stop() or destruction; stop() wakes the thread, so the
work is never held up by a period's remainder. **/
class PeriodicTask {
 public:
  PeriodicTask(std::chrono::milliseconds period, std::function<void()> fn)
      : thread_([this, period, fn = std::move(fn)] {
          std::unique_lock<std::mutex> lock(mutex_);
          while (running_) {
            fn();
            wake_.wait_for(lock, period, [this] { return !running_; });
          }
        }) {}
  ~PeriodicTask() { stop(); }
  PeriodicTask(const PeriodicTask&) = delete;
  PeriodicTask& operator=(const PeriodicTask&) = delete;
  void stop() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      running_ = false;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = true;
  std::thread thread_;  // last: started once the members it uses exist
};

}  // namespace polywear
