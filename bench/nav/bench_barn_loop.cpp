// The navigation loop alone on BARN scenes, one after the other on one thread, for a profiler
// (`perf record -g build/bench/bench/nav/bench_barn_loop python/harmonav/data 0 15 30 ...`): the
// default configuration for the BARN robot (0.43 m), the preset pair, the default camera. Prints
// each run's outcome, looks and thread CPU time.
// Usage: bench_barn_loop [data folder, default python/harmonav/data] [BARN indices..., default every 15th]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../thread_time.hpp"
#include "bench_worlds.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/world.hpp"

int main(int argc, char** argv) {
  using namespace harmonav;
  const std::string data = argc > 1 ? argv[1] : "python/harmonav/data";
  std::vector<int> barn;
  for (int i = 2; i < argc; ++i) barn.push_back(std::atoi(argv[i]));
  if (barn.empty())
    for (int i = 0; i < 300; i += 15) barn.push_back(i);
  double total = 0.0;
  for (int i : barn) {
    const nav::World world = bench::barn_world(data, i);
    const nav::NavConfig config = nav::default_config(0.43);
    const double t0 = bench::cpu_seconds();
    nav::Navigator navigator(world, nav::default_controller_pair(), nav::default_camera(), config);
    const nav::NavResult r = navigator.run();
    const double t = bench::cpu_seconds() - t0;
    total += t;
    std::printf("BARN %3d: %s, %d looks, %.1f s simulated, %.3f s CPU\n", i, nav::to_string(r.outcome).c_str(), r.looks,
                r.time, t);
  }
  std::printf("total %.3f s CPU\n", total);
  return 0;
}
