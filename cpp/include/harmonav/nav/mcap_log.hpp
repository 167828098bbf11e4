// harmonav::nav: a navigation run as an MCAP file with ROS 2 messages (docs/mcap.md),
// written as it runs (harmonav-navigate) or afterwards from a NavResult (harmonav navigate).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "harmonav/mcap/writer.hpp"
#include "harmonav/nav/records.hpp"

namespace harmonav::nav {

//! The topics of a run log and their ROS 2 types:
//!   /camera/image    sensor_msgs/msg/Image (bgr8)       the camera frame of each look
//!   /camera/binary   sensor_msgs/msg/Image (mono8)      its free/obstacle image (Algorithm 2)
//!   /path/planned    nav_msgs/msg/Path                  each look's planned path (frame "world")
//!   /path/tracked    nav_msgs/msg/Path                  the part of it tracked before the next look
//!   /pose            geometry_msgs/msg/PoseStamped      the pose every sampling step (odometry on the robot)
//!   /pose/true       geometry_msgs/msg/PoseStamped      the true pose (simulation only)
//!   /wheels/command  std_msgs/msg/Float64MultiArray     [v_left, v_right] wheel speeds [m/s] (Algorithm 3)
//!   /wheels/encoders std_msgs/msg/Int32MultiArray       [left, right] cumulative encoder counts [pulses]
//! Log time = the run's time t [s] since its start (plus `start_time`).
class McapRunLog {
 public:
  //! `simulated`: also log /pose/true; `start_time`: added to every stamp [s] (e.g. wall-clock
  //! seconds since 1970 on the robot, 0 in simulation).
  McapRunLog(const std::string& path, bool simulated, double start_time = 0.0, mcap::WriterParams params = {});

  void look(const LookRecord& look);  //!< images (when the record has them) and paths
  void step(const StepRecord& step);  //!< poses, wheel command, encoder counts
  void close();                       //!< finishes the file; throws ConfigError on an I/O error
  std::uint64_t message_count() const noexcept { return writer_.message_count(); }

 private:
  mcap::Writer writer_;
  bool simulated_;
  double start_time_;
  std::uint16_t image_, binary_, planned_, tracked_, pose_, true_pose_, command_, encoders_;
  std::array<double, 2> counts_{0.0, 0.0};
};

//! Writes a finished run (looks interleaved with steps in time order) to `path`; returns the
//! number of messages. Images are logged for the looks that kept their frames
//! (NavParams::record_frames_every).
std::uint64_t write_mcap(const NavResult& result, const std::string& path, bool simulated = true);

}  // namespace harmonav::nav
