// Speed of Algorithm 2 (vision::Pipeline::run, the default settings) and of the image planner
// (vision::ImagePlanner::plan) on rendered frames, one thread, against the same stages as
// OpenCV's C++ calls with preallocated outputs (cvtColor, GaussianBlur, LUT to the logs,
// boxFilter, exp, convertTo, threshold with Otsu), which give the same binary images.
//
// Frames: BARN scene 7 and environment_1 seen from their starts by the simulated robot's camera
// (pinhole, 90 degrees, 0.5 m high, tilted 34 degrees) at 640 x 480 and 320 x 240. Each figure
// is the best of the rounds of the thread's CPU time per frame (on a shared machine the time the
// thread was not running is left out), the sides in alternating rounds. The opencv-python peer
// is bench/core/bench_pipeline.py; this one is for profiles (perf record) and the planner.
// Usage: bench_vision [data folder, default python/harmonav/data] [rounds, default 7] [frames per round, default 300]
//        [profile: only Pipeline::run and ImagePlanner::plan, rounds x frames times per frame, for perf record]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "../thread_time.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "harmonav/vision/planner.hpp"

using namespace harmonav;
namespace {

using bench::cpu_seconds;

// The stages as OpenCV calls, every output kept between frames, steps 4 and 5 as one float table.
struct OpenCVStages {
  cv::Mat table, grey, blurred, logs, mean, geo, binary;
  explicit OpenCVStages(const vision::PipelineParams& p) {
    const cv::Mat lut = vision::contrast_table(p.contrast_gain, p.contrast_pivot);
    table.create(1, 256, CV_32F);
    for (int k = 0; k < 256; ++k)
      table.at<float>(k) = static_cast<float>(std::log1p(static_cast<double>(lut.at<std::uint8_t>(k))));
  }
  const cv::Mat& operator()(const cv::Mat& frame) {
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    cv::GaussianBlur(grey, blurred, cv::Size(5, 5), 0.0);
    cv::LUT(blurred, table, logs);
    cv::boxFilter(logs, mean, CV_32F, cv::Size(3, 3));
    cv::exp(mean, mean);
    mean.convertTo(geo, CV_8U, 1.0, -1.0);
    cv::threshold(geo, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    return binary;
  }
};

template <class F>
double per_call_ms(F&& f, int frames) {
  const double t = cpu_seconds();
  for (int i = 0; i < frames; ++i) f();
  return (cpu_seconds() - t) / frames * 1e3;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "python/harmonav/data";
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  const int frames = argc > 3 ? std::atoi(argv[3]) : 300;
  const bool profile = argc > 4 && std::string(argv[4]) == "profile";
  cv::setNumThreads(1);
  const std::vector<std::pair<std::string, std::string>> worlds = {
      {"BARN 7", data + "/barn/barn_007.json"}, {"environment_1", data + "/worlds/environment_1.json"}};
  std::printf(
      "| world | frame | Pipeline::run [ms] | OpenCV stages [ms] | ratio | ImagePlanner::plan [ms] | pipeline + "
      "planner "
      "[ms] | pixels differing |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const auto& [name, path] : worlds) {
    const nav::World world = nav::load_world(path);
    for (const auto [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
      auto cam = std::make_shared<vision::PinholeCamera>(
          vision::PinholeParams::from_fov(w, h, 90.0 * M_PI / 180.0, 0.5, 34.0 * M_PI / 180.0));
      nav::Renderer renderer(cam);
      cv::Mat frame, binary;
      if (!renderer.render(world, world.start, 0.0, frame)) {
        std::fprintf(stderr, "could not render %s\n", name.c_str());
        return 1;
      }
      const vision::PipelineParams params;
      vision::Pipeline pipeline(params);
      OpenCVStages peer(params);
      vision::PlannerParams pp;
      pp.half_width = 0.215;
      vision::ImagePlanner planner(cam, pp);
      vision::ImagePath path;
      const Eigen::Vector2d goal(0.0, 10.0);
      pipeline.run(frame, binary);
      if (profile) {
        for (int i = 0; i < rounds * frames; ++i) {
          pipeline.run(frame, binary);
          planner.plan(binary, goal, path);
        }
        continue;
      }
      const int differing = cv::countNonZero(binary != peer(frame));
      double t_run = 1e9, t_peer = 1e9, t_plan = 1e9, t_both = 1e9;
      for (int r = 0; r < rounds; ++r) {
        t_run = std::min(t_run, per_call_ms([&] { pipeline.run(frame, binary); }, frames));
        t_peer = std::min(t_peer, per_call_ms([&] { peer(frame); }, frames));
        t_plan = std::min(t_plan, per_call_ms([&] { planner.plan(binary, goal, path); }, frames));
        t_both = std::min(t_both, per_call_ms(
                                      [&] {
                                        pipeline.run(frame, binary);
                                        planner.plan(binary, goal, path);
                                      },
                                      frames));
      }
      std::printf("| %s | %d x %d | %.3f | %.3f | %.2f | %.3f | %.3f | %d of %d |\n", name.c_str(), w, h, t_run, t_peer,
                  t_peer / t_run, t_plan, t_both, differing, w * h);
    }
  }
  return 0;
}
