// harmonav: cancelling a long call (Ctrl-C) from outside.
//
// A long call (a simulation, a design, a navigation) runs inside a cancel::Scope
// and its loops poll cancel::requested(), two relaxed atomic loads, cheap enough
// for every step. A scope is cancelled by Scope::cancel() or by request_all(),
// which cancels every scope open at that moment in the process (the Python
// bindings call it from their SIGINT watcher). Work handed to other threads
// (the thread pool) carries the scope with it (Adopt). A cancelled call throws
// Cancelled from check() and leaves its objects as they were before the call.
#pragma once

#include <atomic>
#include <stdexcept>

namespace harmonav {

//! Thrown by cancel::check() when the running call was cancelled.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("interrupted") {}
};

namespace cancel {

//! Cancels every scope open now (async-signal-safe: one atomic increment).
void request_all() noexcept;

//! One cancellable call. Scopes nest: an inner scope on the same thread is
//! cancelled with the outer one.
class Scope {
 public:
  Scope() noexcept;
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

  void cancel() noexcept { flag_.store(true, std::memory_order_relaxed); }
  bool cancelled() const noexcept;

 private:
  friend class Adopt;
  friend bool requested() noexcept;
  std::atomic<bool> flag_{false};
  unsigned long generation_;
  const Scope* outer_;
};

//! Whether the calling thread's current scope was cancelled (false outside any scope).
bool requested() noexcept;

//! Throws Cancelled when requested().
void check();

//! The calling thread's current scope (nullptr outside any), to hand work to another thread.
const Scope* current() noexcept;

//! Makes `scope` the current scope of the calling thread for its lifetime (a worker
//! thread running a task of that scope).
class Adopt {
 public:
  explicit Adopt(const Scope* scope) noexcept;
  ~Adopt();
  Adopt(const Adopt&) = delete;
  Adopt& operator=(const Adopt&) = delete;

 private:
  const Scope* previous_;
};

}  // namespace cancel
}  // namespace harmonav
