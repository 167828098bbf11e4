// harmonav::nav: the simulated camera: renders what the robot's camera sees.
//
// Per-pixel ray casting against the floor plane and the obstacles (exact
// ray-cylinder and ray-box intersections with a depth buffer, inside each
// obstacle's projected bounding rectangle), so occlusion is exact for every
// camera model; optional sensor noise and a lighting change over time.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "harmonav/call_lock.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/camera.hpp"

namespace harmonav::nav {

struct RenderParams {
  double noise_std{0.0};        //!< sensor noise per channel [grey levels]
  double light_gain{1.0};       //!< overall brightness factor [-]
  double light_variation{0.0};  //!< relative amplitude of a slow brightness change [-]
  double light_period{20.0};    //!< period of the brightness change [s]
  double max_range{30.0};       //!< farther floor and obstacles are not drawn (sky colour) [m]
  double ambient{0.55};         //!< obstacle shading: ambient share [-]
  std::uint64_t seed{7};        //!< noise stream
  void validate() const;        //!< throws ConfigError
};

//! Keeps per-pixel working buffers between frames. Safe to share between threads:
//! concurrent render() calls on one Renderer take turns (a lock); one Renderer per
//! thread renders in parallel.
class Renderer {
 public:
  Renderer(std::shared_ptr<const vision::CameraModel> camera, RenderParams params = {});
  const vision::CameraModel& camera() const noexcept { return *camera_; }
  const RenderParams& params() const noexcept { return params_; }
  //! Renders the BGR frame seen from `pose` at time t [s] into `frame` (8-bit, 3 channels,
  //! the camera's size). Returns false (and a black frame) for a non-finite pose.
  bool render(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept;
  //! The same frame by the first implementation (per pixel: library floors, a sine and, on a
  //! cylinder's side, an arc tangent), byte for byte what render() gives; kept for the tests and
  //! bench/nav/bench_render, several times slower.
  bool render_reference(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept;
  //! The floor colour at a world point (the texture, before lighting and noise).
  static Colour floor_colour(const FloorStyle& style, double x, double y) noexcept;

 private:
  template <bool kFast>
  bool draw(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept;
  CallLock lock_;
  std::shared_ptr<const vision::CameraModel> camera_;
  RenderParams params_;
  static constexpr int kSpan = 16;
  //! What the camera's pixels see, worked out once per camera and range (a pixel's ray is an
  //! iterative undistortion): shared, read only, by every renderer of an equal camera (equal
  //! to_json()) and max_range, so that a benchmark's hundreds of runs build it once.
  struct Tables {
    std::vector<float> ray;    // 3 floats per pixel, robot frame
    std::vector<float> floor;  // per pixel: floor point x, y (robot frame) and ray length; NaN off the floor
    //! Per row and run of kSpan pixels: the bounds of their floor points (x min, x max, y min, y max),
    //! NaN when one of them is off the floor; the boxes' cull skips whole runs with them.
    std::vector<float> span_bounds;
    double max_azimuth{3.2};  // largest horizontal angle of a viewing ray from straight ahead [rad]
  };
  static std::shared_ptr<const Tables> tables_for(const vision::CameraModel& camera, double max_range);
  static std::shared_ptr<const Tables> build_tables(const vision::CameraModel& camera, double max_range);
  std::shared_ptr<const Tables> tables_;
  std::vector<float> depth_;
  //! An obstacle in the order they are drawn: nearest first (key: the nearest its outline comes),
  //! with its centre (robot frame), that centre's distance from the camera and its bounding radius.
  struct DrawOrder {
    double key;
    std::size_t index;
    Eigen::Vector2d centre;
    double horiz, bounding_radius;
  };
  std::vector<DrawOrder> order_;
  std::uint64_t frame_count_{0};
};

}  // namespace harmonav::nav
