// harmonav::nav: what the navigation loop drives, and where it goes.
//
// A Platform supplies the frames and moves the wheels: the simulator
// (Navigator, a rendered world) or the real robot (RobotPlatform, a camera and
// the serial link to the base). The same Pilot decides on both.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "harmonav/nav/records.hpp"
#include "harmonav/robot/wheels.hpp"
#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

//! How one held-wheel step went.
struct DriveResult {
  bool ok{true};  //!< false: the run ends, with `outcome` and `message`
  Outcome outcome{Outcome::error};
  std::string message;
  double dp_left{0.0}, dp_right{0.0};  //!< encoder increments over the step [pulses]
};

//! What the navigation loop drives.
class Platform {
 public:
  virtual ~Platform() = default;
  //! A frame taken where the robot stands now (the wheels stopped); false, with the
  //! reason in `error` (and `outcome`), when there is none.
  virtual bool capture(cv::Mat& frame, std::string& error, Outcome& outcome) = 0;
  //! Holds the wheel speeds [m/s] for dt [s]. May fill rec.pose and rec.clearance.
  virtual DriveResult drive(const robot::WheelSpeeds& wheels, double dt, StepRecord& rec) = 0;
  //! Time since the start of the run [s].
  virtual double time() const = 0;
  //! Lets `seconds` pass standing still (taking and processing a frame).
  virtual void wait(double seconds) = 0;
  //! The true pose, where the platform knows it (a simulation); otherwise none.
  virtual std::optional<sim::Pose> true_pose() const = 0;
  //! Stops the wheels; called when the run ends, whatever the reason. Never throws.
  virtual void halt() noexcept {}
  //! Adds what only the platform knows (clearances, collisions) to the result.
  virtual void annotate(NavResult&) const {}
};

//! Where to go.
struct Mission {
  sim::Pose start;             //!< the robot's pose at the start, world frame
  Eigen::Vector2d goal{0, 0};  //!< [m]
  double goal_tolerance{0.3};  //!< [m]
  double optimal_length{0.0};  //!< length of a reference path for the BARN score [m]; 0: the straight line
  //! Floor-map area (x_min, y_min, x_max, y_max) [m]; empty: start and goal's bounding box.
  Eigen::Vector4d area{0, 0, 0, 0};
};

}  // namespace harmonav::nav
