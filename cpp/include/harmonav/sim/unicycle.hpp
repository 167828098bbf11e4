// harmonav::sim: unicycle kinematics of the robot (eq. 1).
#pragma once

namespace harmonav::sim {

//! Pose of the robot: position of the midpoint between the drive wheels and heading.
struct Pose {
  double x{0.0};    //!< [m]
  double y{0.0};    //!< [m]
  double phi{0.0};  //!< heading, counterclockwise from the x axis [rad]
};

//! eq. (1): x' = v cos phi, y' = v sin phi, phi' = omega, integrated by RK4
//! over dt in `substeps` steps with v [m/s] and omega [rad/s] held.
Pose unicycle_step(const Pose& pose, double v, double omega, double dt, int substeps = 1) noexcept;

}  // namespace harmonav::sim
