// harmonav: serialising the calls of an object that keeps working buffers.
#pragma once

#include <mutex>

namespace harmonav {

//! A mutex that copies as a fresh one. A class whose calls reuse member buffers (so
//! that a frame allocates nothing) holds one and locks it for the call: threads
//! sharing the object take turns, and a copy has its own buffers and its own lock.
class CallLock {
 public:
  CallLock() = default;
  CallLock(const CallLock&) noexcept {}
  CallLock& operator=(const CallLock&) noexcept { return *this; }
  [[nodiscard]] std::unique_lock<std::mutex> hold() const { return std::unique_lock<std::mutex>(mutex_); }

 private:
  mutable std::mutex mutex_;
};

}  // namespace harmonav
