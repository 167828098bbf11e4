// harmonav::nav: the navigation loop itself (sect. 4.2, 4.4-4.5), independent
// of what it drives: stop, take a frame, run the pipeline, plan, turn the path
// into the reference signals r_x(t), r_y(t), track the configured fraction of
// it with the two adaptive fuzzy controllers and the wheel mapping, look again.
//
// A Platform supplies the frames and moves the wheels: the simulator
// (Navigator, a rendered world) or the real robot (RobotPlatform, a camera and
// the serial link to the base). The same Pilot decides in both.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/vision/camera.hpp"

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

class Pilot {
 public:
  //! Throws ConfigError for a bad configuration or controllers unfit for the robot's axes.
  Pilot(control::ControllerPair controllers, std::shared_ptr<const vision::CameraModel> camera, NavConfig config);
  const NavConfig& config() const noexcept { return config_; }
  //! v_ref: the configured speed, or slower when the controllers were designed for slower references.
  double reference_speed() const noexcept { return v_ref_; }
  //! Navigates until the goal, a collision, no path for too long, the time limit, or the
  //! platform ends the run. Never throws: errors end the run with Outcome::error.
  NavResult run(Platform& platform, const Mission& mission) const noexcept;

 private:
  control::ControllerPair controllers_;
  std::shared_ptr<const vision::CameraModel> camera_;
  NavConfig config_;
  double v_ref_{0.0};
};

//! Robot frame (x right, y forward) -> world frame, for a pose.
Eigen::Vector2d robot_to_world(const sim::Pose& pose, const Eigen::Vector2d& point);
//! World frame -> robot frame.
Eigen::Vector2d world_to_robot(const sim::Pose& pose, const Eigen::Vector2d& point);

}  // namespace harmonav::nav
