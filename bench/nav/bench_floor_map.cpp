// Speed of the floor map's hot spots (nav::FloorMap), before and after: integrate, the distance
// update (distance()) and clearance() against reference::FloorMap (the implementation before the
// distance-update and clearance changes, kept in floor_map_reference.hpp), on the same looks.
//
// The looks: the navigation loop runs once on each world (default configuration for a 0.43 m robot,
// the preset pair, every look's binary image kept); both maps take every look (integrate, then
// mark_footprint, as the loop does), then give their distances (compared byte for byte) and the
// clearance at 441 points on a 2 m square around the robot (compared exactly). Times are the
// thread's CPU time summed over the looks (the two maps in alternating order per look; clearance:
// the best of `rounds` rounds).
// Worlds: BARN scenes (default 0, 60, 120, 180, 240, 299) and the 20 m corridor of bench_planner.
// Usage: bench_floor_map [data folder, default python/harmonav/data] [rounds, default 5] [BARN indices...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "../thread_time.hpp"
#include "bench_worlds.hpp"
#include "floor_map_reference.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/world.hpp"

namespace harmonav::nav {
namespace {

using bench::cpu_seconds;
constexpr int kSegments = 24;  // segments from the robot per look, each at four inflations

bool same_mat(const cv::Mat& a, const cv::Mat& b) {
  if (a.rows != b.rows || a.cols != b.cols || a.type() != b.type()) return false;
  const std::size_t bytes = a.total() * a.elemSize();
  return bytes == 0 || std::memcmp(a.data, b.data, bytes) == 0;
}

struct Figures {
  int looks{0}, differing{0};
  double integrate[2]{0, 0}, distance[2]{0, 0}, clearance[2]{0, 0}, segments[2]{0, 0};  // [s]: reference, current
};

Figures measure(const World& world, int rounds) {
  NavConfig config = default_config(0.43);
  config.look.record_frames_every = 1;
  std::shared_ptr<vision::PinholeCamera> camera = default_camera();
  const NavResult run = Navigator(world, default_controller_pair(), camera, config).run();
  const double radius = config.loop.robot_radius;
  const Eigen::Vector4d area(std::min(world.start.x, world.goal.x()), std::min(world.start.y, world.goal.y()),
                             std::max(world.start.x, world.goal.x()) + 1e-3,
                             std::max(world.start.y, world.goal.y()) + 1e-3);
  reference::FloorMap a(area, camera, config.map);
  FloorMap b(area, camera, config.map);
  Figures out;
  for (const LookRecord& lr : run.looks_log) {
    if (lr.binary.empty()) continue;
    ++out.looks;
    const double foot = out.looks == 1 ? std::max(radius, b.blind_radius()) : radius;
    for (int turn = 0; turn < 2; ++turn) {
      const bool ref = (turn == 0) == (out.looks % 2 == 0);
      double t0 = cpu_seconds();
      if (ref) {
        a.integrate(lr.binary, lr.estimate);
        out.integrate[0] += cpu_seconds() - t0;
        a.mark_footprint(lr.estimate, foot);
        t0 = cpu_seconds();
        a.distance();
        out.distance[0] += cpu_seconds() - t0;
      } else {
        b.integrate(lr.binary, lr.estimate);
        out.integrate[1] += cpu_seconds() - t0;
        b.mark_footprint(lr.estimate, foot);
        t0 = cpu_seconds();
        b.distance();
        out.distance[1] += cpu_seconds() - t0;
      }
    }
    bool equal = same_mat(a.distance(), b.distance()) && same_mat(a.log_odds(), b.log_odds()) &&
                 same_mat(a.seen(), b.seen()) && a.origin() == b.origin();
    std::vector<Eigen::Vector2d> points;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) points.emplace_back(lr.estimate.x + 0.1 * i, lr.estimate.y + 0.1 * j);
    for (const auto& p : points) equal = equal && a.clearance(p) == b.clearance(p);
    if (!equal) ++out.differing;
    double best[2] = {1e300, 1e300};
    for (int r = 0; r < rounds; ++r) {
      double sum[2] = {0.0, 0.0};
      double t0 = cpu_seconds();
      for (const auto& p : points) sum[0] += a.clearance(p);
      best[0] = std::min(best[0], cpu_seconds() - t0);
      t0 = cpu_seconds();
      for (const auto& p : points) sum[1] += b.clearance(p);
      best[1] = std::min(best[1], cpu_seconds() - t0);
      if (sum[0] != sum[1]) ++out.differing;
    }
    out.clearance[0] += best[0];
    out.clearance[1] += best[1];
    // Segments from the robot, as the planner's string pulling asks (and nearer_than against the
    // clearance it stands for).
    const Eigen::Vector2d here(lr.estimate.x, lr.estimate.y);
    std::vector<Eigen::Vector2d> ends;
    for (int i = 0; i < kSegments; ++i) {
      const double angle = 2.0 * 3.14159265358979323846 * i / kSegments;
      ends.push_back(here + 1.5 * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    const double limits[] = {0.2, 0.25, 0.3, 0.5};
    for (const auto& e : ends)
      for (double l : limits) {
        if (a.segment_clear(here, e, l) != b.segment_clear(here, e, l)) ++out.differing;
        const Eigen::Vector2d m = 0.5 * (here + e);
        if ((a.clearance(m) < l) != b.nearer_than(m, l)) ++out.differing;
      }
    best[0] = best[1] = 1e300;
    for (int r = 0; r < rounds; ++r) {
      int count[2] = {0, 0};
      double t0 = cpu_seconds();
      for (const auto& e : ends)
        for (double l : limits) count[0] += a.segment_clear(here, e, l) ? 1 : 0;
      best[0] = std::min(best[0], cpu_seconds() - t0);
      t0 = cpu_seconds();
      for (const auto& e : ends)
        for (double l : limits) count[1] += b.segment_clear(here, e, l) ? 1 : 0;
      best[1] = std::min(best[1], cpu_seconds() - t0);
      if (count[0] != count[1]) ++out.differing;
    }
    out.segments[0] += best[0];
    out.segments[1] += best[1];
  }
  return out;
}

}  // namespace
}  // namespace harmonav::nav

int main(int argc, char** argv) {
  using namespace harmonav;
  const std::string data = argc > 1 ? argv[1] : "python/harmonav/data";
  const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::vector<int> barn;
  for (int i = 3; i < argc; ++i) barn.push_back(std::atoi(argv[i]));
  const auto worlds = bench::named_worlds(data, barn);
  std::printf(
      "| world | looks | integrate: reference / current [ms per look] | distance update: reference / current [ms "
      "per look] | clearance: reference / current [us per call] | segment_clear: reference / current [us per call] | "
      "looks "
      "differing |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  nav::Figures all;
  auto row = [](const char* name, const nav::Figures& f) {
    const double n = std::max(f.looks, 1);
    std::printf("| %s | %d | %.3f / %.3f | %.3f / %.3f | %.2f / %.2f | %.2f / %.2f | %d |\n", name, f.looks,
                1e3 * f.integrate[0] / n, 1e3 * f.integrate[1] / n, 1e3 * f.distance[0] / n, 1e3 * f.distance[1] / n,
                1e6 * f.clearance[0] / (441 * n), 1e6 * f.clearance[1] / (441 * n),
                1e6 * f.segments[0] / (4 * nav::kSegments * n), 1e6 * f.segments[1] / (4 * nav::kSegments * n),
                f.differing);
  };
  for (const auto& [name, world] : worlds) {
    const nav::Figures f = nav::measure(world, rounds);
    row(name.c_str(), f);
    all.looks += f.looks;
    all.differing += f.differing;
    for (int i = 0; i < 2; ++i) {
      all.integrate[i] += f.integrate[i];
      all.distance[i] += f.distance[i];
      all.clearance[i] += f.clearance[i];
      all.segments[i] += f.segments[i];
    }
  }
  row("all", all);
  std::printf(all.differing == 0 ? "every look equal\n" : "LOOKS DIFFER\n");
  return all.differing == 0 ? 0 : 1;
}
