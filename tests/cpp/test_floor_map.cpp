// Tests of the floor map (the map-update stage): ground rays against hand-computed
// geometry for both camera models, no occupancy from what is not on the ground, a map
// that grows, and the distance field against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/vision/pipeline.hpp"

using namespace harmonav;
using namespace harmonav::nav;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kNone = std::numeric_limits<double>::infinity();

//! A tall cylinder (taller than the camera: its edges lean in a tilted view) and a yawed box.
World tall_obstacles(const sim::Pose& pose) {
  World w;
  w.start = pose;
  w.goal = robot_to_world(pose, {0.0, 5.0});
  Obstacle cyl;
  cyl.position = robot_to_world(pose, {-0.45, 1.5});
  cyl.radius = 0.22;
  cyl.height = 1.4;
  cyl.colour = {40, 40, 150};
  Obstacle box;
  box.shape = Shape::box;
  box.position = robot_to_world(pose, {0.55, 1.9});
  box.size = {0.6, 0.3};
  box.yaw = pose.phi + 0.5;
  box.height = 0.9;
  box.colour = {150, 60, 30};
  w.obstacles = {cyl, box};
  return w;
}

//! Where a ray on the floor (from `from`, unit `dir`, world frame) first meets an obstacle's footprint.
double first_hit(const World& w, const Eigen::Vector2d& from, const Eigen::Vector2d& dir) {
  double best = kNone;
  for (const Obstacle& o : w.obstacles) {
    if (o.shape == Shape::cylinder) {
      const Eigen::Vector2d m = from - o.position;
      const double b = m.dot(dir), c = m.squaredNorm() - o.radius * o.radius;
      const double disc = b * b - c;
      if (disc >= 0.0 && -b - std::sqrt(disc) > 0.0) best = std::min(best, -b - std::sqrt(disc));
    } else {
      const double cy = std::cos(o.yaw), sy = std::sin(o.yaw);
      const Eigen::Vector2d m = from - o.position;
      const double p[2] = {cy * m.x() + sy * m.y(), -sy * m.x() + cy * m.y()};
      const double d[2] = {cy * dir.x() + sy * dir.y(), -sy * dir.x() + cy * dir.y()};
      double t0 = 0.0, t1 = kNone;
      bool miss = false;
      for (int k = 0; k < 2 && !miss; ++k) {
        const double half = 0.5 * o.size[k];
        if (std::abs(d[k]) < 1e-12) {
          miss = std::abs(p[k]) > half;
          continue;
        }
        double a = (-half - p[k]) / d[k], b = (half - p[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        miss = t0 > t1;
      }
      if (!miss && t0 > 0.0) best = std::min(best, t0);
    }
  }
  return best;
}

cv::Mat binary_of(const World& w, const sim::Pose& pose, const std::shared_ptr<const vision::CameraModel>& cam) {
  Renderer r(cam);
  cv::Mat frame, binary;
  EXPECT_TRUE(r.render(w, pose, 0.0, frame));
  vision::Pipeline p;
  EXPECT_EQ(p.run(frame, binary), vision::PipelineStatus::ok);
  return binary;
}

std::vector<std::shared_ptr<const vision::CameraModel>> cameras() {
  vision::FloorAngleParams fa;  // the paper's eq. 20-22: h 0.5 m, y_b 0.4 m, y_l 2.6 m, x_l 0.45 m
  vision::PinholeParams ph = vision::PinholeParams::from_fov(320, 240, 80.0 * kPi / 180.0, 0.45, 0.5);
  ph.position = {0.05, 0.1, 0.45};  // off the robot's centre
  ph.k1 = -0.08;
  return {default_camera(), std::make_shared<vision::FloorAngleCamera>(fa),
          std::make_shared<vision::PinholeCamera>(ph)};
}
}  // namespace

TEST(FloorMap, GroundRaysFindTheObstaclesFeetAsHandComputed) {
  const sim::Pose pose{1.0, -0.5, 0.4};
  const World w = tall_obstacles(pose);
  for (const auto& cam : cameras()) {
    SCOPED_TRACE(cam->describe());
    FloorMap map({-2, -2, 4, 4}, cam);
    const cv::Mat binary = binary_of(w, pose, cam);
    ASSERT_TRUE(map.integrate(binary, pose));
    EXPECT_GT(map.rays(), 50);
    const RobotFrame robot(pose);
    const Eigen::Vector2d foot_point = robot.to_world(cam->centre().head<2>());
    const std::vector<Eigen::Vector2d> feet = map.obstacle_points();
    int checked = 0;
    for (double az = -0.7; az <= 0.7; az += 0.01) {
      const Eigen::Vector2d dir = robot.to_world(std::sin(az), std::cos(az)) - robot.to_world(0.0, 0.0);
      const double t = first_hit(w, foot_point, dir);
      if (!(t < 2.2)) continue;
      // In view, well inside the image, with floor seen in front of it.
      Eigen::Vector2d px, near_px;
      const Eigen::Vector2d foot_r = robot.to_robot(foot_point + t * dir);
      if (!cam->floor_to_image(foot_r, px) || px.x() < 4 || px.x() > cam->width() - 5 || px.y() < 4 ||
          px.y() > cam->height() - 5)
        continue;
      if (!cam->floor_to_image(robot.to_robot(foot_point + (t - 0.1) * dir), near_px) ||
          near_px.y() > cam->height() - 1)
        continue;
      // The map has a foot there (to a pixel's depth on the floor) ...
      double nearest = kNone;
      for (const auto& f : feet) nearest = std::min(nearest, (f - (foot_point + t * dir)).norm());
      EXPECT_LT(nearest, 0.03 + 0.02 * t * t) << "azimuth " << az << ", foot at " << t << " m";
      // ... and the floor in front of it is free.
      for (double s = 0.3; s < t - 0.08; s += 0.05) {
        const Eigen::Vector2d q = foot_point + s * dir;
        // (a cell holding a foot is occupied: it reaches a cell's diagonal from the foot)
        if (w.clearance(q, 0.0) > 0.08) EXPECT_NE(map.state(q), CellState::occupied) << "at " << s << " m";
      }
      ++checked;
    }
    EXPECT_GT(checked, 20);
    // Nothing above the ground became occupancy: every mapped foot lies on an obstacle's outline.
    ASSERT_FALSE(feet.empty());
    for (const auto& f : feet) EXPECT_LT(std::abs(w.clearance(f, 0.0)), 0.05) << f.transpose();
  }
}

TEST(FloorMap, NoCellIsOccupiedThatTheCameraSeesAsFloor) {
  const sim::Pose pose{-0.3, 0.8, 2.2};
  const World w = tall_obstacles(pose);
  for (const auto& cam : cameras()) {
    SCOPED_TRACE(cam->describe());
    FloorMap map({-3, -3, 3, 3}, cam);
    const cv::Mat binary = binary_of(w, pose, cam);
    ASSERT_TRUE(map.integrate(binary, pose));
    cv::Mat floor;  // floor with its whole 5 x 5 neighbourhood
    cv::erode(binary, floor, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    auto seen_as_floor = [&](const Eigen::Vector2d& q) {
      Eigen::Vector2d px;
      if (!cam->floor_to_image(world_to_robot(pose, q), px)) return false;
      const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
      return u >= 0 && v >= 0 && u < cam->width() && v < cam->height() && floor.at<std::uint8_t>(v, u) != 0;
    };
    const double half = 0.5 * map.resolution();
    int free_seen = 0;
    for (int r = 0; r < map.rows(); ++r)
      for (int c = 0; c < map.cols(); ++c) {
        const Eigen::Vector2d q = map.cell_centre(r, c);
        if ((world_to_robot(pose, q) - cam->centre().head<2>()).norm() > map.params().max_range - 0.1) continue;
        // The whole cell (its centre and corners) seen as floor.
        bool all = seen_as_floor(q);
        for (double dx : {-half, half})
          for (double dy : {-half, half}) all = all && seen_as_floor(q + Eigen::Vector2d(dx, dy));
        if (!all) continue;
        EXPECT_NE(map.state(q), CellState::occupied) << q.transpose();
        free_seen += map.state(q) == CellState::free;
      }
    EXPECT_GT(free_seen, 500);
    // Unknown stays apart from free: behind the box, and behind the robot.
    EXPECT_EQ(map.state(robot_to_world(pose, {0.0, -1.0})), CellState::unknown);
    EXPECT_EQ(map.state(robot_to_world(pose, {0.6, 2.6})), CellState::unknown);
    EXPECT_EQ(map.state(robot_to_world(pose, {0.0, 1.0})), CellState::free);
  }
}

TEST(FloorMap, GrowsWhenTheRobotLeavesItsArea) {
  auto cam = default_camera();
  FloorMap map({0, 0, 1, 1}, cam);
  const int rows0 = map.rows(), cols0 = map.cols();
  const sim::Pose here{0.5, 0.5, kPi / 2};
  World w = tall_obstacles(here);
  ASSERT_TRUE(map.integrate(binary_of(w, here, cam), here));
  const Eigen::Vector2d free_here = robot_to_world(here, {0.0, 1.0});
  ASSERT_EQ(map.state(free_here), CellState::free);
  // 12 m away, facing the other way: the map grows to hold what is seen there, and keeps the rest.
  const sim::Pose far{-11.0, 6.0, -kPi / 2};
  World w2 = tall_obstacles(far);
  ASSERT_TRUE(map.integrate(binary_of(w2, far, cam), far));
  EXPECT_GT(map.rows() * map.cols(), rows0 * cols0);
  EXPECT_LT(map.origin().x(), -11.0 - 3.0);
  EXPECT_EQ(map.state(free_here), CellState::free);
  EXPECT_EQ(map.state(robot_to_world(far, {0.0, 1.0})), CellState::free);
  double nearest = kNone;  // the cylinder's near side was seen there
  for (const auto& f : map.obstacle_points())
    nearest = std::min(nearest, (f - robot_to_world(far, {-0.45, 1.5 - 0.22})).norm());
  EXPECT_LT(nearest, 0.03);
  // The footprint marks the floor the robot stands on as known.
  EXPECT_FALSE(map.known({20.0, 20.0}));
  map.mark_footprint({20.0, 20.0, 0.0}, 0.2);
  EXPECT_TRUE(map.known({20.0, 20.1}));
  EXPECT_EQ(map.state({20.0, 20.1}), CellState::free);
  EXPECT_FALSE(map.known({20.0, 20.3}));
}

TEST(FloorMap, ClearanceIsTheDistanceToTheNearestFoot) {
  auto cam = default_camera();
  FloorMap map({-3, -3, 3, 3}, cam);
  // Several views, so that the field is updated piecewise as feet come and go.
  for (double phi : {0.0, 1.2, 2.4, 3.6, 4.8}) {
    const sim::Pose p{0.2 * std::cos(phi), 0.2 * std::sin(phi), phi};
    World w = tall_obstacles(p);
    ASSERT_TRUE(map.integrate(binary_of(w, p, cam), p));
  }
  const std::vector<Eigen::Vector2d> feet = map.obstacle_points();
  ASSERT_GT(feet.size(), 50u);
  int near = 0;
  for (double x = -2.5; x <= 2.5; x += 0.13)
    for (double y = -2.5; y <= 2.5; y += 0.11) {
      double brute = kNone;
      for (const auto& f : feet) brute = std::min(brute, (f - Eigen::Vector2d(x, y)).norm());
      const double c = map.clearance({x, y});
      if (brute < 0.9) {
        EXPECT_NEAR(c, brute, 0.001) << x << ", " << y;
        ++near;
      } else {
        EXPECT_GT(c, 0.85);
      }
    }
  EXPECT_GT(near, 100);
}

TEST(FloorMap, BadInputIsRefusedAndNamed) {
  auto cam = default_camera();
  FloorMap map({-1, -1, 1, 1}, cam);
  EXPECT_FALSE(map.integrate(cv::Mat(10, 10, CV_8UC1, cv::Scalar(255)), {0, 0, 0}));
  EXPECT_FALSE(map.integrate(cv::Mat(240, 320, CV_8UC1, cv::Scalar(255)), {std::nan(""), 0, 0}));
  FloorMapParams p;
  p.sample_spacing = 0.1;  // coarser than the cells
  try {
    FloorMap bad({-1, -1, 1, 1}, cam, p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "sample_spacing");
  }
}

TEST(FloorMap, ASpeckShorterThanTheFootRunIsNoObstacle) {
  // Open floor with a speck two pixels tall (the appearance model's noise at a tile's corner) and
  // an obstacle's silhouette twelve pixels tall: with feet of two pixels the speck is an obstacle,
  // with three (on patterned floors) only the silhouette is.
  const auto cam = default_camera();
  const sim::Pose pose{0.0, 0.0, kPi / 2};
  cv::Mat binary(cam->height(), cam->width(), CV_8UC1, cv::Scalar(255));
  binary(cv::Rect(150, 60, 1, 2)).setTo(0);   // the speck, 2 m ahead
  binary(cv::Rect(60, 50, 20, 12)).setTo(0);  // a silhouette, as far
  auto occupied_near = [&](const FloorMap& map, int u, int v) {
    Eigen::Vector2d f;
    EXPECT_TRUE(cam->image_to_floor(Eigen::Vector2d(u, v), f));
    const Eigen::Vector2d q = robot_to_world(pose, f);
    for (double dx = -0.1; dx <= 0.1; dx += 0.025)
      for (double dy = -0.1; dy <= 0.1; dy += 0.025)
        if (map.state(q + Eigen::Vector2d(dx, dy)) == CellState::occupied) return true;
    return false;
  };
  for (const bool patterned : {false, true}) {
    SCOPED_TRACE(patterned);
    FloorMap map({-3, -3, 3, 3}, cam);
    ASSERT_TRUE(map.integrate(binary, pose, patterned));
    EXPECT_EQ(occupied_near(map, 150, 61), !patterned);
    EXPECT_TRUE(occupied_near(map, 70, 61));
  }
}

// The 3 x 1 erosion written out is cv::erode's on the whole image, edge columns included, for
// every width from 1; given an ROI (rows not contiguous) it reads that as a whole image.
TEST(FloorMap, TheErosionIsOpenCVsWithReplicatedBorders) {
  cv::RNG rng(11);
  for (int w = 1; w <= 40; ++w) {
    cv::Mat big(9, w + 6, CV_8UC1);
    rng.fill(big, cv::RNG::UNIFORM, 0, 256);
    cv::threshold(big, big, 127, 255, cv::THRESH_BINARY);
    big.at<std::uint8_t>(1, 3) = 77;  // not only 0 and 255
    const cv::Mat roi = big(cv::Rect(3, 1, w, 7));
    const cv::Mat whole = roi.clone();
    cv::Mat want, got, got_roi;
    cv::erode(whole, want, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 1)), cv::Point(-1, -1), 1,
              cv::BORDER_REPLICATE);
    erode_3x1(whole, got);
    erode_3x1(roi, got_roi);
    ASSERT_EQ(cv::norm(want, got, cv::NORM_INF), 0.0) << "width " << w;
    ASSERT_EQ(cv::norm(want, got_roi, cv::NORM_INF), 0.0) << "width " << w << ", an ROI";
  }
}
