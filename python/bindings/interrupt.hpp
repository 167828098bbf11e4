// Ctrl-C in long C++ calls: while one runs (the GIL released), a SIGINT handler
// chained in front of Python's cancels every open harmonav::cancel::Scope, and
// the C++ loops, which poll cancel::requested(), stop within a step. Back with
// the GIL, the call raises KeyboardInterrupt (or whatever Python's own SIGINT
// handler raises). Objects used by the call stay as they were before it.
#pragma once

#include <optional>
#include <type_traits>
#include <utility>

#include "common.hpp"
#include "harmonav/cancel.hpp"

namespace harmonav::python {

//! One interruptible call: construct it holding the GIL, before releasing it.
class Interruptible {
 public:
  Interruptible();
  ~Interruptible();
  Interruptible(const Interruptible&) = delete;
  Interruptible& operator=(const Interruptible&) = delete;

  bool interrupted() const noexcept { return scope_.cancelled(); }
  //! With the GIL held: raises the pending KeyboardInterrupt (PyErr_CheckSignals
  //! runs Python's handler; a handler that raises nothing still ends the call
  //! with KeyboardInterrupt, since its result is incomplete).
  [[noreturn]] void raise();

 private:
  cancel::Scope scope_;
};

//! fn() with the GIL released, interruptible by Ctrl-C; harmonav::Cancelled thrown
//! by fn, or an interruption seen after it returned, becomes KeyboardInterrupt.
template <class Fn>
auto interruptible(Fn&& fn) -> decltype(fn()) {
  using R = decltype(fn());
  Interruptible guard;
  bool cancelled = false;
  if constexpr (std::is_void_v<R>) {
    {
      py::gil_scoped_release release;
      try {
        fn();
      } catch (const Cancelled&) {
        cancelled = true;
      }
    }
    if (cancelled || guard.interrupted()) guard.raise();
  } else {
    std::optional<R> result;
    {
      py::gil_scoped_release release;
      try {
        result.emplace(fn());
      } catch (const Cancelled&) {
        cancelled = true;
      }
    }
    if (cancelled || guard.interrupted()) guard.raise();
    return std::move(*result);
  }
}

}  // namespace harmonav::python
