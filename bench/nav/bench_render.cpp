// Speed of the simulated camera (nav::Renderer), before and after: render() against
// render_reference() (the first implementation, kept in the library), on the same frames.
//
// Worlds: a BARN scene (cylinders), environment_1 and design_test_1 (cylinders and boxes),
// each seen from 8 poses along the way from its start to its goal; the default camera
// (pinhole, 90 degrees, 0.5 m high, tilted 34 degrees) at 320 x 240 and 640 x 480. Every
// frame of the two is compared byte for byte before timing. Each figure is the best of 7
// rounds of the thread's CPU time over the 8 poses (on a shared machine the time the
// thread was not running is left out), the two renderers in alternating rounds.
// Usage: bench_render [data folder, default python/harmonav/data] [rounds, default 7]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "../thread_time.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/camera.hpp"

using namespace harmonav;
namespace {

using bench::cpu_seconds;

std::vector<sim::Pose> poses_along(const nav::World& w, int count) {
  std::vector<sim::Pose> out;
  const double dx = w.goal.x() - w.start.x, dy = w.goal.y() - w.start.y;
  const double heading = std::atan2(dy, dx);
  for (int k = 0; k < count; ++k) {
    const double a = 0.8 * k / count;
    out.push_back({w.start.x + a * dx, w.start.y + a * dy, heading + 0.3 * std::sin(1.7 * k)});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "python/harmonav/data";
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  const std::vector<std::pair<std::string, std::string>> worlds = {
      {"BARN 7", data + "/barn/barn_007.json"},
      {"environment_1", data + "/worlds/environment_1.json"},
      {"design_test_1", data + "/worlds/design_test_1.json"}};
  std::printf(
      "| world | frame | reference [ms] | render [ms] | reference / render | floor and sky alone: reference / render "
      "[ms] | bytes differing |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: |\n");
  bool all_equal = true;
  for (const auto& [name, path] : worlds) {
    const nav::World world = nav::load_world(path);
    const std::vector<sim::Pose> poses = poses_along(world, 8);
    for (const auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
      auto cam = std::make_shared<vision::PinholeCamera>(
          vision::PinholeParams::from_fov(w, h, 90.0 * M_PI / 180.0, 0.5, 34.0 * M_PI / 180.0));
      nav::Renderer renderer(cam);
      cv::Mat a, b;
      long differing = 0;
      for (std::size_t k = 0; k < poses.size(); ++k) {
        const double t = 0.5 * static_cast<double>(k);
        renderer.render_reference(world, poses[k], t, a);
        renderer.render(world, poses[k], t, b);
        cv::Mat diff;
        cv::compare(a.reshape(1), b.reshape(1), diff, cv::CMP_NE);
        differing += cv::countNonZero(diff);
      }
      all_equal = all_equal && differing == 0;
      // best of the rounds, per frame: the two renderers in alternating rounds
      auto time_pair = [&](const nav::World& scene, double& ref, double& fast) {
        ref = fast = 1e300;
        for (int r = 0; r < rounds; ++r) {
          double t0 = cpu_seconds();
          for (std::size_t k = 0; k < poses.size(); ++k) renderer.render_reference(scene, poses[k], 0.5 * k, a);
          ref = std::min(ref, (cpu_seconds() - t0) / static_cast<double>(poses.size()));
          t0 = cpu_seconds();
          for (std::size_t k = 0; k < poses.size(); ++k) renderer.render(scene, poses[k], 0.5 * k, b);
          fast = std::min(fast, (cpu_seconds() - t0) / static_cast<double>(poses.size()));
        }
      };
      double best_ref, best_new, floor_ref, floor_new;
      time_pair(world, best_ref, best_new);
      // the floor and sky alone (the obstacles' share is the rest)
      nav::World bare = world;
      bare.obstacles.clear();
      time_pair(bare, floor_ref, floor_new);
      std::printf("| %s (%zu obstacles) | %d x %d | %.3f | %.3f | %.2f | %.3f / %.3f | %ld of %ld |\n", name.c_str(),
                  world.obstacles.size(), w, h, best_ref * 1e3, best_new * 1e3, best_ref / best_new, floor_ref * 1e3,
                  floor_new * 1e3, differing, static_cast<long>(poses.size()) * w * h * 3);
    }
  }
  std::printf(all_equal ? "every frame equal byte for byte\n" : "FRAMES DIFFER\n");
  return all_equal ? 0 : 1;
}
