// harmonav::nav: the one transform between the robot frame and the world frame,
// used by the navigation loop, the simulated camera and the floor map.
//
// Robot frame: x to the right, y forward, z up [m], origin on the floor at the
// robot's reference point (the midpoint of the drive wheels). World frame: the
// pose (x, y, phi) of eq. 1, phi counterclockwise from the world x axis. The
// robot's forward axis is (cos phi, sin phi), its right axis (sin phi, -cos phi).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

//! A robot pose with its sine and cosine computed once, for transforming many points.
class RobotFrame {
 public:
  explicit RobotFrame(const sim::Pose& pose) noexcept
      : x_(pose.x), y_(pose.y), c_(std::cos(pose.phi)), s_(std::sin(pose.phi)) {}
  //! Robot frame (x right, y forward) -> world frame [m].
  Eigen::Vector2d to_world(double right, double forward) const noexcept {
    return {x_ + right * s_ + forward * c_, y_ - right * c_ + forward * s_};
  }
  Eigen::Vector2d to_world(const Eigen::Vector2d& p) const noexcept { return to_world(p.x(), p.y()); }
  //! World frame -> robot frame (x right, y forward) [m].
  Eigen::Vector2d to_robot(const Eigen::Vector2d& w) const noexcept {
    const double dx = w.x() - x_, dy = w.y() - y_;
    return {dx * s_ - dy * c_, dx * c_ + dy * s_};
  }
  //! A direction of the world frame (no translation) in the robot frame.
  Eigen::Vector2d direction_to_robot(double wx, double wy) const noexcept {
    return {wx * s_ - wy * c_, wx * c_ + wy * s_};
  }
  double cos_phi() const noexcept { return c_; }
  double sin_phi() const noexcept { return s_; }

 private:
  double x_, y_, c_, s_;
};

//! Robot frame (x right, y forward) -> world frame, for a pose.
inline Eigen::Vector2d robot_to_world(const sim::Pose& pose, const Eigen::Vector2d& point) {
  return RobotFrame(pose).to_world(point);
}
//! World frame -> robot frame.
inline Eigen::Vector2d world_to_robot(const sim::Pose& pose, const Eigen::Vector2d& point) {
  return RobotFrame(pose).to_robot(point);
}

}  // namespace harmonav::nav
