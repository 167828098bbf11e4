// Speed of the floor appearance model (vision::FloorAppearance::learn_and_classify and classify,
// the default settings) on rendered frames, one thread, and a digest of every binary image (the
// same digest before and after a change of the model's code: the same outputs).
//
// Frames: the on-robot loop's corridor (bench/robot/bench_on_robot_loop.py) and BARN scene 7, seen
// along the way by the simulated robot's camera (pinhole, 90 degrees, 0.5 m high, tilted 34
// degrees) at 640 x 480 and 320 x 240; the model learns every frame in turn (only_floor after the
// first), as the loop does. Each figure is the best of the rounds of the thread's CPU time per
// frame. Usage: bench_floor_appearance [data folder, default python/harmonav/data] [rounds, default 7]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "../thread_time.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/floor_appearance.hpp"

using namespace harmonav;
namespace {

// The on-robot loop's corridor (bench/robot/bench_on_robot_loop.py's WORLD).
nav::World corridor() {
  std::string obstacles;
  for (int k = 0; k < 15; ++k)
    obstacles += std::string(k ? ", " : "") + "{\"shape\": \"cylinder\", \"position\": [" +
                 std::to_string(1.5 + 1.1 * k) + ", " + (k % 2 ? "-0.5" : "0.5") +
                 "], \"radius\": 0.12, \"height\": 0.5}";
  return nav::world_from_json(
      "{\"format\": \"harmonav.world\", \"version\": 1, \"name\": \"corridor\", \"start\": [0, 0, 0], "
      "\"goal\": [20, 0], \"walls\": [[-0.5, -1.0, 25.0, -1.0], [-0.5, 1.0, 25.0, 1.0]], \"obstacles\": [" +
      obstacles + "]}");
}

// FNV-1a over the bytes of every binary image.
void digest(std::uint64_t& h, const cv::Mat& m) {
  for (int y = 0; y < m.rows; ++y) {
    const std::uint8_t* p = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.cols; ++x) h = (h ^ p[x]) * 1099511628211ull;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "python/harmonav/data";
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  cv::setNumThreads(1);
  std::vector<std::pair<std::string, nav::World>> worlds = {{"corridor", corridor()},
                                                            {"BARN 7", nav::load_world(data + "/barn/barn_007.json")}};
  std::printf("| world | frame | learn_and_classify [ms] | classify [ms] | floor pixels | digest |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | --- |\n");
  for (const auto& [name, world] : worlds) {
    for (const auto [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
      auto cam = std::make_shared<vision::PinholeCamera>(
          vision::PinholeParams::from_fov(w, h, 90.0 * M_PI / 180.0, 0.5, 34.0 * M_PI / 180.0));
      nav::Renderer renderer(cam);
      std::vector<cv::Mat> frames;
      for (int i = 0; i < 24; ++i) {
        sim::Pose pose = world.start;
        pose.x += 0.25 * i * std::cos(pose.phi);
        pose.y += 0.25 * i * std::sin(pose.phi);
        pose.phi += 0.2 * std::sin(0.7 * i);
        cv::Mat f;
        if (renderer.render(world, pose, 0.0, f)) frames.push_back(f);
      }
      std::uint64_t hash = 1469598103934665603ull;
      long floor_pixels = 0;
      double t_learn = 1e9, t_classify = 1e9;
      cv::Mat binary;
      for (int r = 0; r < rounds; ++r) {
        vision::FloorAppearance model;
        double t = bench::cpu_seconds();
        for (std::size_t i = 0; i < frames.size(); ++i) {
          model.learn_and_classify(frames[i], i > 0, binary);
          if (r == 0) {
            digest(hash, binary);
            floor_pixels += cv::countNonZero(binary);
          }
        }
        t_learn = std::min(t_learn, (bench::cpu_seconds() - t) / static_cast<double>(frames.size()) * 1e3);
        t = bench::cpu_seconds();
        for (const cv::Mat& f : frames) model.classify(f, binary);
        t_classify = std::min(t_classify, (bench::cpu_seconds() - t) / static_cast<double>(frames.size()) * 1e3);
        if (r == 0) digest(hash, binary);
      }
      std::printf("| %s | %d x %d | %.3f | %.3f | %ld | %016llx |\n", name.c_str(), w, h, t_learn, t_classify,
                  floor_pixels, static_cast<unsigned long long>(hash));
    }
  }
  return 0;
}
