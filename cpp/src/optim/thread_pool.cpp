#include "harmonav/optim/thread_pool.hpp"

#include <string>
#include <system_error>

#include "harmonav/error.hpp"

namespace harmonav::optim {

int resolve_threads(int requested) noexcept {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

ThreadPool::ThreadPool(int threads) {
  const int n = resolve_threads(threads);
  try {
    workers_.reserve(static_cast<std::size_t>(n - 1));
    for (int i = 1; i < n; ++i) workers_.emplace_back([this] { work(); });
  } catch (const std::exception& e) {
    // the threads already started must end before the pool is gone: no joinable
    // std::thread may be destroyed, and none may wait for work that never comes
    const int started = static_cast<int>(workers_.size()) + 1;
    stop();
    throw ConfigError("threads", "could start only " + std::to_string(started) + " of the " + std::to_string(n) +
                                     " threads asked for (" + e.what() + "); ask for fewer");
  }
}

ThreadPool::~ThreadPool() { stop(); }

void ThreadPool::stop() noexcept {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_)
    if (t.joinable()) t.join();
  workers_.clear();
}

void ThreadPool::run_tasks() {
  // called with the lock not held
  for (;;) {
    int i;
    bool skip;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= count_) return;
      i = next_++;
      skip = static_cast<bool>(error_);  // a task failed (or the call was cancelled): the rest are not run
    }
    if (!skip) {
      try {
        (*task_)(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (++finished_ == count_) done_.notify_all();
  }
}

void ThreadPool::work() {
  long seen = 0;
  for (;;) {
    const cancel::Scope* scope;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      scope = scope_;
    }
    const cancel::Adopt adopt(scope);  // the caller's cancellation reaches the tasks run here
    run_tasks();
  }
}

void ThreadPool::parallel_for(int n, const std::function<void(int)>& fn) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &fn;
    count_ = n;
    next_ = 0;
    finished_ = 0;
    error_ = nullptr;
    scope_ = cancel::current();
    ++generation_;
  }
  start_.notify_all();
  run_tasks();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return finished_ == count_; });
  task_ = nullptr;
  scope_ = nullptr;
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

}  // namespace harmonav::optim
