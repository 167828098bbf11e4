// harmonav::nav: the navigation loop itself (sect. 4.2, 4.4-4.5), independent
// of what it drives. Each look runs the stages in turn:
//
//   look        the robot stands, takes a frame, Algorithm 2 (LookStage)
//   map update  the binary image onto the floor map (FloorMap::integrate)
//   plan        a path, a turn to look first, or no path (PathPlanner)
//   track       a fraction of the path, step by step (Tracker) ...
//   guard       ... each commanded step checked against the map first (Guard)
//
// A Platform (platform.hpp) supplies the frames and moves the wheels: the
// simulator or the real robot. The same Pilot decides on both.
#pragma once

#include <memory>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/platform.hpp"
#include "harmonav/nav/run_observer.hpp"
#include "harmonav/vision/camera.hpp"

namespace harmonav::nav {

//! The floor map's area: the mission's, or the start and goal's bounding box [m].
Eigen::Vector4d map_area(const Mission& mission);

class Pilot {
 public:
  //! Throws ConfigError for a bad configuration or controllers unfit for the robot's axes.
  Pilot(control::ControllerPair controllers, std::shared_ptr<const vision::CameraModel> camera, NavConfig config);
  const NavConfig& config() const noexcept { return config_; }
  //! v_ref: the configured speed, or slower when the controllers were designed for slower references.
  double reference_speed() const noexcept { return v_ref_; }
  //! Navigates until the goal, a collision, no path for too long, the time limit, or the
  //! platform ends the run. Never throws: errors end the run with Outcome::error.
  //! Safe to call from several threads at once (each run keeps its own state).
  //! `observer` (optional) sees every look and step as the run goes (run_observer.hpp).
  NavResult run(Platform& platform, const Mission& mission, RunObserver* observer = nullptr) const noexcept;
  //! Throws ConfigError for a mission the run would refuse before it starts (a floor map too large).
  void check(const Mission& mission) const;

 private:
  control::ControllerPair controllers_;
  std::shared_ptr<const vision::CameraModel> camera_;
  NavConfig config_;
  double v_ref_{0.0};
};

}  // namespace harmonav::nav
