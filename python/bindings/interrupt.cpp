// Ctrl-C in long C++ calls (interrupt.hpp).
#include "interrupt.hpp"

#include <csignal>
#include <mutex>

namespace harmonav::python {
namespace {

std::mutex g_mutex;
int g_active = 0;          // Interruptible calls running, in all threads
bool g_installed = false;  // our handler is in place
struct sigaction g_previous;

bool is_function(const struct sigaction& a) {
  if (a.sa_flags & SA_SIGINFO) return a.sa_sigaction != nullptr;
  return a.sa_handler != SIG_DFL && a.sa_handler != SIG_IGN;
}

void on_sigint(int sig, siginfo_t* info, void* context) {
  cancel::request_all();  // every running call stops at its next poll
  // then Python's handler, which records the signal: KeyboardInterrupt as usual
  if (g_previous.sa_flags & SA_SIGINFO)
    g_previous.sa_sigaction(sig, info, context);
  else
    g_previous.sa_handler(sig);
}

}  // namespace

Interruptible::Interruptible() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_active++ > 0) return;
  struct sigaction current {};
  if (sigaction(SIGINT, nullptr, &current) != 0 || !is_function(current)) return;  // SIGINT ignored or default
  struct sigaction mine {};
  mine.sa_sigaction = on_sigint;
  mine.sa_flags = SA_SIGINFO | (current.sa_flags & (SA_ONSTACK | SA_RESTART));
  sigemptyset(&mine.sa_mask);
  g_previous = current;
  if (sigaction(SIGINT, &mine, nullptr) == 0) g_installed = true;
}

Interruptible::~Interruptible() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_active > 0 || !g_installed) return;
  g_installed = false;
  struct sigaction now {};
  // Python code may have set another handler meanwhile (signal.signal): then it stays
  if (sigaction(SIGINT, nullptr, &now) == 0 && (now.sa_flags & SA_SIGINFO) && now.sa_sigaction == on_sigint)
    sigaction(SIGINT, &g_previous, nullptr);
}

void Interruptible::raise() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace harmonav::python
