// harmonav::nav: the simulated robot, the Platform the Navigator drives.
//
// A world, the rendered camera (Renderer), the unicycle of eq. 1 with the wheel
// speeds held over each drive at what the robot's servos give for the commanded ones
// (config.servo: dead band, saturation), collisions against the robot's footprint, and
// encoders counting pulses. The Navigator runs the Pilot on one; the Gymnasium
// environment (harmonav.gym) steps one directly, call by call.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/platform.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/robot/odometry.hpp"
#include "harmonav/robot/servo.hpp"

namespace harmonav::nav {

class SimulatedPlatform final : public Platform {
 public:
  //! The robot at the world's start, time 0. Keeps a reference to `world`, which must
  //! outlive the platform. Uses config.render, config.odometry, config.encoders,
  //! config.servo, config.wheels.wheel_base, config.loop.robot_radius and config.loop.substeps.
  SimulatedPlatform(const World& world, std::shared_ptr<const vision::CameraModel> camera, const NavConfig& config);

  //! Renders the frame seen from the true pose at the current time; false for a non-finite pose.
  bool capture(cv::Mat& frame, std::string& error, Outcome& outcome) override;
  //! eq. (1) over dt [s] in config.loop.substeps RK4 steps with the wheels held, the footprint
  //! checked against the world after each; a collision ends the drive where it happened
  //! (ok false, Outcome::collision). Fills rec.pose (true) and rec.clearance.
  DriveResult drive(const robot::WheelSpeeds& wheels, double dt, StepRecord& rec) override;
  double time() const override { return t_; }
  //! Lets `seconds` pass standing still, the footprint checked against the world (its movers) as
  //! often as a drive checks it: a mover that runs into the robot ends the wait there, and the next
  //! capture or drive ends the run with the collision (annotate reports it in any case).
  void wait(double seconds) override;
  std::optional<sim::Pose> true_pose() const override { return pose_; }
  //! path_length, min_clearance and collided_with of the run so far; after a collision, where it
  //! happened, whether the obstacle moves, whether it was in view at the last capture, and the
  //! robot's speed toward it.
  void annotate(NavResult& res) const override;

  const World& world() const noexcept { return world_; }
  double path_length() const noexcept { return path_length_; }      //!< travelled [m]
  double min_clearance() const noexcept { return min_clearance_; }  //!< footprint clearance, smallest so far [m]
  int collided_with() const noexcept { return collided_with_; }     //!< obstacle index; -1: none

 private:
  static constexpr double kWaitStep = 0.01;  //!< a wait's collision checks at most this far apart [s]
  //! The footprint against the world at time ts (the robot at `speed` [m/s]): the clearance, and on
  //! contact what was hit, where and how (t_ set to ts); true on contact.
  bool contact(double ts, double speed);
  DriveResult collided() const;
  std::string collision_message() const;
  //! Whether obstacle i was in the camera's view at the last capture (any point of its outline
  //! in the image), from the pose and time of that capture.
  bool was_in_view(std::size_t i) const;
  //! The world's clearance at `here` at time ts, exact: the moving obstacles each time, the
  //! standing ones from a list of those that can be nearest within kNearReach of where it was made.
  double world_clearance(const Eigen::Vector2d& here, double ts);

  const World& world_;
  Renderer renderer_;
  robot::Encoders encoders_;
  robot::ServoCalibration servo_;
  double wheel_base_, radius_;
  int substeps_;
  sim::Pose pose_;
  double t_{0.0};
  double path_length_{0.0};
  double min_clearance_{0.0};
  double clearance_{0.0};  // at the last check [m]
  int collided_with_{-1};
  bool collision_standing_{false};  // the collision happened in a wait
  Eigen::Vector2d collision_point_{0, 0};
  bool collision_moving_{false}, collision_in_view_{false};
  double collision_robot_speed_{0.0};
  bool captured_{false};                     // a frame was captured
  sim::Pose capture_pose_;                   // the true pose at the last capture
  double capture_t_{0.0};                    // and its time [s]
  static constexpr double kNearReach = 0.1;  //!< the standing obstacles' list holds within this [m]
  std::vector<std::size_t> moving_;          // indices of the moving obstacles
  std::vector<std::size_t> still_;           // and of the others
  std::vector<double> still_d_;              // their distances where near_ was made
  std::vector<std::size_t> near_;            // the standing ones that can be nearest near near_at_
  Eigen::Vector2d near_at_{0, 0};
  bool near_valid_{false};
};

//! The mission of a world: its start, goal, goal tolerance and reference path length.
Mission world_mission(const World& world);

}  // namespace harmonav::nav
