// Tests of harmonav::nav::Renderer's fast path: byte for byte the frames of the first
// implementation (render_reference), on random worlds, poses and cameras.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/rng.hpp"
#include "harmonav/vision/camera.hpp"

using namespace harmonav;
using namespace harmonav::nav;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Cylinders and boxes around the pose, some moving, some large, some over the camera.
World random_world(Rng& rng, const sim::Pose& pose) {
  World w;
  w.floor.tile = rng.uniform(0.1, 1.0);
  w.floor.grain = rng.uniform(0.005, 0.05);
  w.floor.noise = rng.uniform(0.0, 20.0);
  w.light.variation = rng.uniform(0.0, 0.3);
  const int n = 3 + static_cast<int>(rng.uniform(0.0, 25.0));
  for (int k = 0; k < n; ++k) {
    Obstacle o;
    o.shape = rng.uniform(0.0, 1.0) < 0.4 ? Shape::box : Shape::cylinder;
    const double a = rng.uniform(-kPi, kPi), d = rng.uniform(0.3, 6.0);
    o.position = {pose.x + d * std::cos(a), pose.y + d * std::sin(a)};
    o.radius = rng.uniform(0.03, 0.6);
    o.size = {rng.uniform(0.05, 3.0), rng.uniform(0.05, 1.0)};
    o.yaw = rng.uniform(-4.0, 4.0);
    o.height = rng.uniform(0.1, 1.5);
    o.stripes = rng.uniform(0.0, 1.0);
    o.colour = {static_cast<std::uint8_t>(rng.uniform(0.0, 255.0)), static_cast<std::uint8_t>(rng.uniform(0.0, 255.0)),
                static_cast<std::uint8_t>(rng.uniform(0.0, 255.0))};
    if (rng.uniform(0.0, 1.0) < 0.2) {
      o.motion.kind = MotionKind::circle;
      o.motion.centre = o.position + Eigen::Vector2d(0.3, 0.1);
      o.motion.speed = 0.4;
    }
    w.obstacles.push_back(o);
  }
  return w;
}

long differing_bytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  cv::Mat diff;
  cv::compare(a.reshape(1), b.reshape(1), diff, cv::CMP_NE);
  return cv::countNonZero(diff);
}

}  // namespace

TEST(Renderer, TheFastPathGivesTheReferenceFramesByteForByte) {
  std::vector<std::shared_ptr<const vision::CameraModel>> cams;
  cams.push_back(std::make_shared<vision::PinholeCamera>(
      vision::PinholeParams::from_fov(160, 120, 90.0 * kPi / 180.0, 0.5, 34.0 * kPi / 180.0)));
  vision::PinholeParams distorted = vision::PinholeParams::from_fov(96, 72, 100.0 * kPi / 180.0, 0.35, 0.2);
  distorted.k1 = -0.2;
  distorted.k2 = 0.05;
  distorted.p1 = 0.001;
  cams.push_back(std::make_shared<vision::PinholeCamera>(distorted));
  vision::FloorAngleParams fa;
  fa.width = 80;
  fa.height_px = 60;
  cams.push_back(std::make_shared<vision::FloorAngleCamera>(fa));
  Rng rng(2024);
  long frames = 0, obstacle_pixels = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // far from the origin and turned many times, now and then
    const double far = trial % 5 == 4 ? 1e5 : 1.0;
    const sim::Pose pose{rng.uniform(-5.0, 5.0) * far, rng.uniform(-5.0, 5.0) * far,
                         rng.uniform(-kPi, kPi) + (trial % 3 == 2 ? 200.0 * kPi : 0.0)};
    const World w = random_world(rng, pose);
    for (const auto& cam : cams) {
      RenderParams rp;
      rp.noise_std = trial % 4 == 0 ? 3.0 : 0.0;
      Renderer fast(cam, rp), reference(cam, rp);
      cv::Mat a, b;
      const double t = rng.uniform(0.0, 30.0);
      ASSERT_TRUE(fast.render(w, pose, t, a));
      ASSERT_TRUE(reference.render_reference(w, pose, t, b));
      ASSERT_EQ(differing_bytes(a, b), 0) << "trial " << trial << ", " << cam->describe();
      // the obstacles were drawn: not only floor
      World bare = w;
      bare.obstacles.clear();
      Renderer floor_only(cam, rp);
      cv::Mat c;
      ASSERT_TRUE(floor_only.render(bare, pose, t, c));
      obstacle_pixels += differing_bytes(a, c);
      ++frames;
    }
  }
  EXPECT_EQ(frames, 180);
  EXPECT_GT(obstacle_pixels, 100000);
}

// The ray tables are shared between renderers of an equal camera (Renderer::tables_for, keyed by
// the camera's JSON and the range), and only between those: each of seven cameras (more than the
// cache keeps) gives its own frame, the same from a renderer of another, equal camera object made
// later in another order, and from renderers made and run on four threads at once.
TEST(Renderer, RenderersOfEqualCamerasShareTheirTablesAndNoOthersDo) {
  auto camera = [](int i) -> std::shared_ptr<const vision::CameraModel> {
    vision::PinholeParams p = vision::PinholeParams::from_fov(96 + 16 * (i % 2), 72, (80.0 + 5.0 * i) * kPi / 180.0,
                                                              0.5, (28.0 + 2.0 * i) * kPi / 180.0);
    if (i == 6) p.k1 = -0.1;
    return std::make_shared<vision::PinholeCamera>(p);
  };
  Rng rng(77);
  const sim::Pose pose{0.3, -0.2, 1.1};
  const World w = random_world(rng, pose);
  constexpr int kCameras = 7;
  std::vector<cv::Mat> first(kCameras);
  for (int i = 0; i < kCameras; ++i) {
    Renderer r(camera(i), RenderParams{});
    ASSERT_TRUE(r.render(w, pose, 1.0, first[i]));
  }
  for (int i = 0; i < kCameras; ++i)
    for (int j = i + 1; j < kCameras; ++j)
      if (first[i].size() == first[j].size()) EXPECT_GT(differing_bytes(first[i], first[j]), 1000) << i << ", " << j;
  for (int i = kCameras - 1; i >= 0; --i) {
    Renderer r(camera(i), RenderParams{});
    cv::Mat again;
    ASSERT_TRUE(r.render(w, pose, 1.0, again));
    EXPECT_EQ(differing_bytes(again, first[i]), 0) << "camera " << i;
  }
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int n = 0; n < 3 * kCameras; ++n) {
        const int i = (n * (k + 1) + k) % kCameras;
        Renderer r(camera(i), RenderParams{});
        cv::Mat frame;
        if (!r.render(w, pose, 1.0, frame) || differing_bytes(frame, first[i]) != 0) ++wrong[k];
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong, std::vector<int>(4, 0));
}
