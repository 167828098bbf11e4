// The C++ benchmarks' clock: the calling thread's CPU time (on a shared machine the time the
// thread was not running is left out; on a quiet one it is the wall-clock time).
#pragma once

#include <ctime>

namespace harmonav::bench {

inline double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace harmonav::bench
