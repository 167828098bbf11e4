// harmonav::nav: a navigation run as an MCAP file with ROS 2 messages (docs/mcap.md),
// written as it runs (a RunObserver of Pilot::run: harmonav-navigate) or afterwards from a
// NavResult (harmonav navigate).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "harmonav/mcap/writer.hpp"
#include "harmonav/nav/records.hpp"
#include "harmonav/nav/run_observer.hpp"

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
//!
//! As the observer of Pilot::run the log is streamed: each chunk (WriterParams: 1 MiB or one
//! second of log time) is written and flushed to the file as it fills, so that a run killed
//! midway leaves a file readable up to its last chunk (without the summary: a reader reads
//! it from the start). An I/O error stops the logging, not the run; close() reports it.
class McapRunLog final : public RunObserver {
 public:
  //! `simulated`: also log /pose/true; `start_time`: added to every stamp [s] (e.g. wall-clock
  //! seconds since 1970 on the robot, 0 in simulation).
  McapRunLog(const std::string& path, bool simulated, double start_time = 0.0, mcap::WriterParams params = {});

  void look(const LookRecord& look);  //!< images (when the record has them) and paths; throws on an I/O error
  void step(const StepRecord& step);  //!< poses, wheel command, encoder counts; throws on an I/O error
  //! Finishes the file; throws ConfigError on an I/O error, now or earlier while observing.
  void close();
  std::uint64_t message_count() const noexcept { return writer_.message_count(); }
  const std::string& path() const noexcept { return writer_.path(); }

  //! RunObserver: look() and step(); the first error is kept (error()) and ends the logging.
  void on_look(const LookRecord& look) noexcept override;
  void on_step(const StepRecord& step) noexcept override;
  const std::string& error() const noexcept { return error_; }

 private:
  mcap::Writer writer_;
  bool simulated_;
  double start_time_;
  std::uint16_t image_, binary_, planned_, tracked_, pose_, true_pose_, command_, encoders_;
  std::array<double, 2> counts_{0.0, 0.0};
  std::string error_;
};

//! Writes a finished run (looks interleaved with steps in time order) to `path`; returns the
//! number of messages. Images are logged for the looks that kept their frames
//! (NavParams::record_frames_every).
std::uint64_t write_mcap(const NavResult& result, const std::string& path, bool simulated = true);

}  // namespace harmonav::nav
