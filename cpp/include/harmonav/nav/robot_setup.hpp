// harmonav::nav: the robot as it is built (sect. 4.1): geometry, servos, encoders,
// footprint and the link to its base; the robot file (format "harmonav.robot").
#pragma once

#include <string>
#include <vector>

#include "harmonav/nav/navigator.hpp"
#include "harmonav/robot/serial_link.hpp"
#include "harmonav/robot/servo.hpp"

namespace harmonav::nav {

//! The robot as it is built: geometry, servos, encoders and the link to the base
//! (file format "harmonav.robot", version 1; docs/robot.md). The defaults are the paper's
//! robot (sect. 4.1) as the firmware-in-the-loop bench models it, and the simulator's
//! default robot (nav::default_config).
struct RobotSetup {
  std::string name{"paper"};  //!< what the robot is called (recorded in the pairs designed for it)
  robot::ServoCalibration servo;
  robot::SerialLinkParams link;
  double wheel_base{0.3};      //!< [m]
  double wheel_radius{0.035};  //!< [m]
  int pulses_per_turn{4};      //!< encoder pulses per wheel turn (4 on the paper's robot)
  double robot_radius{0.2};    //!< footprint radius [m]
  //! v_ref: speed of the reference signals the loop gives this robot [m/s], at most servo.max_speed
  //! (0.15 m/s: 82 % of the servos' 0.183 m/s, room to catch up after a turn)
  double reference_speed{0.15};
  int command_timeout_ms{500};  //!< the base stops the wheels after this long without a command [ms]
  double settle_time{0.2};      //!< standing still before a frame is taken [s]
  int flush_frames{2};          //!< live camera: frames dropped before each look (stale buffers)
  void validate() const;        //!< throws ConfigError
  //! Fills the wheel, servo, odometry and footprint parts of a navigation configuration, sets
  //! v_ref (loop.speed) to reference_speed and caps its speeds (cap_speeds).
  void apply(NavConfig& config) const;
  //! The wheels' limits win: caps the loop's reference speed at the servos' max_speed and the turn-in-place
  //! speed (look.spin_speed) at 0.8 of it, whatever set them (the pair's metadata, the command line). Call it
  //! after the last change of `config`; returns one warning naming the cap for each speed it lowered.
  std::vector<std::string> cap_speeds(NavConfig& config) const;
  //! The fields that make two robots move differently under the same commands (geometry,
  //! servos, encoders, v_ref; not the footprint, which only the planner sees), one
  //! "field: a vs b" per difference; empty when none.
  std::vector<std::string> differences(const RobotSetup& other) const;
};
//! The robot of a navigation configuration as far as the configuration holds it (geometry,
//! servos, encoders, footprint, v_ref); link and timing fields stay at their defaults.
RobotSetup robot_of(const NavConfig& config);
RobotSetup robot_setup_from_json(const std::string& text, const std::string& source = {});
std::string robot_setup_to_json(const RobotSetup& setup, int indent = 2);
RobotSetup load_robot_setup(const std::string& path);

}  // namespace harmonav::nav
