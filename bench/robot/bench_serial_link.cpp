// Round trip of a request and its reply through the firmware-in-the-loop bench
// (harmonav-fil, the base's firmware logic on a pseudo-terminal), with
// robot::SerialLink: median and 99th percentile per request type.
//
// Usage: bench_serial_link PTY [requests]   (start `harmonav-fil` first; it prints PTY)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <vector>

#include "harmonav/robot/serial_link.hpp"

using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_serial_link PTY [requests]\n");
    return 2;
  }
  const int n = argc > 2 ? std::atoi(argv[2]) : 5000;
  try {
    harmonav::robot::SerialLink link(argv[1]);
    link.servo_power(true);
    link.set_timeout(60000);
    const std::vector<std::pair<const char*, std::function<void()>>> cases{
        {"PING", [&] { link.ping(); }},
        {"SET_SPEED", [&] { link.set_speed(50, 50); }},
        {"GET_ENCODERS", [&] { link.encoders(); }},
        {"GET_STATUS", [&] { link.status(); }},
    };
    std::printf("%-14s %10s %10s %10s   (%d requests each)\n", "request", "median", "p99", "max", n);
    for (const auto& [name, call] : cases) {
      std::vector<double> us;
      us.reserve(n);
      for (int i = 0; i < 100; ++i) call();  // warm up
      for (int i = 0; i < n; ++i) {
        const auto t0 = Clock::now();
        call();
        us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      }
      std::sort(us.begin(), us.end());
      std::printf("%-14s %8.1f us %8.1f us %8.1f us\n", name, us[us.size() / 2], us[us.size() * 99 / 100], us.back());
    }
    link.stop();
    std::printf("retries %llu, stale %llu\n", static_cast<unsigned long long>(link.stats().retries),
                static_cast<unsigned long long>(link.stats().stale));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_serial_link: %s\n", e.what());
    return 1;
  }
  return 0;
}
