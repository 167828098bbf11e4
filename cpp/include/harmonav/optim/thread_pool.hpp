// harmonav::optim: a small fixed pool of std::threads for batch evaluation.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "harmonav/cancel.hpp"

namespace harmonav::optim {

//! parallel_for(n, fn) runs fn(0) .. fn(n - 1) on the pool's threads and the
//! calling thread, and returns when all are done (rethrowing the first exception;
//! after a failure the tasks not yet started are skipped). The caller's
//! cancel::Scope reaches the tasks on every thread. One parallel_for at a time.
class ThreadPool {
 public:
  //! `threads` workers in all, the calling thread included (threads - 1 are started).
  //! Throws ConfigError("threads", ...) when the system cannot start them all (the
  //! threads already started are stopped first).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const noexcept { return static_cast<int>(workers_.size()) + 1; }
  void parallel_for(int n, const std::function<void(int)>& fn);

 private:
  void work();
  void run_tasks();
  void stop() noexcept;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_{nullptr};
  int count_{0};
  int next_{0};
  int finished_{0};
  long generation_{0};
  bool stop_{false};
  std::exception_ptr error_;
  const cancel::Scope* scope_{nullptr};
};

//! Number of threads to use for a request: 0 means the hardware concurrency.
int resolve_threads(int requested) noexcept;

}  // namespace harmonav::optim
