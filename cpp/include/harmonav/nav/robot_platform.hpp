// harmonav::nav: the real robot as a navigation Platform (sect. 4.1, 4.5): camera
// frames from OpenCV's VideoCapture (a device, a video file, or a folder of
// images replayed), wheel commands and encoder counts over the serial link to
// the PIC18F4550 base (robot::SerialLink).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "harmonav/nav/pilot.hpp"
#include "harmonav/nav/robot_setup.hpp"
#include "harmonav/robot/odometry.hpp"
#include "harmonav/robot/serial_link.hpp"
#include "harmonav/robot/servo.hpp"
#include "harmonav/robot/wheels.hpp"

namespace harmonav::nav {

//! Camera frames: a device ("0", "/dev/video0"), a video file, or a folder of
//! images (.png, .jpg, .jpeg, .bmp, .pgm, .ppm, .tif) read in name order.
class FrameSource {
 public:
  //! Throws ConfigError naming `spec` when it cannot be opened or holds no images.
  explicit FrameSource(const std::string& spec, int width = 0, int height = 0);
  //! The next frame (8-bit BGR or grey); false at the end of a file or folder, or when a camera fails.
  bool read(cv::Mat& frame);
  //! A live camera (its buffered frames go stale while the robot moves).
  bool live() const noexcept { return live_; }
  const std::string& spec() const noexcept { return spec_; }
  std::size_t frames_read() const noexcept { return count_; }

 private:
  std::string spec_;
  bool live_{false};
  cv::VideoCapture capture_;
  std::vector<std::string> files_;
  std::size_t next_{0};
  std::size_t count_{0};
};

//! One line of the cycle log (also written as CSV).
struct CycleRecord {
  double t{0.0};  //!< [s] since the start
  int look{0};
  double x{0.0}, y{0.0}, phi{0.0};     //!< pose estimate at the step's start (odometry, eq. 25)
  double r_x{0.0}, r_y{0.0};           //!< reference [m]
  double u_x{0.0}, u_y{0.0};           //!< controller outputs [m/s]
  double v_left{0.0}, v_right{0.0};    //!< wheel speeds [m/s] (Algorithm 3)
  int left_us{0}, right_us{0};         //!< commanded pulse offsets [us]
  long left_count{0}, right_count{0};  //!< encoder counts after the step [pulses]
  double latency{-1.0};                //!< frame taken -> first wheel command after it [s]; -1 on other steps
  std::string action;
};

//! What the platform does when the base resets during a run (robot::BaseReset: brown-out, watchdog, reset pin).
enum class BaseResetPolicy {
  stop,    //!< end the run (Outcome::error, base_reset() true); the wheels stay stopped
  reinit,  //!< set the base up again (timeout, encoders, servo power) and go on from the odometry pose;
           //!< the step of the reset moves the odometry by nothing (its counts are lost with the reset)
};
std::string to_string(BaseResetPolicy p);
//! "stop" or "reinit"; throws ConfigError naming `field` (the command line names its option).
BaseResetPolicy base_reset_policy_from_string(const std::string& name, const std::string& field = "on_base_reset");

//! The real robot. Every drive step sends SET_SPEED, waits for the sampling
//! instant, and reads the encoders; every look stops the wheels, lets the robot
//! settle and takes a frame. Link failures end the run (the base then stops by
//! itself: the command timeout); `stop` (e.g. set by a SIGINT handler) ends it as
//! Outcome::stopped. halt() stops the wheels and switches the servo power off.
class RobotPlatform final : public Platform {
 public:
  RobotPlatform(robot::SerialLink& link, FrameSource& frames, RobotSetup setup, const std::atomic<bool>* stop = nullptr,
                std::FILE* csv_log = nullptr, BaseResetPolicy on_reset = BaseResetPolicy::stop);
  //! Pings the base, sets its command timeout, resets the encoders and switches the servos on.
  //! Throws robot::LinkError / robot::BaseError.
  void start();

  bool capture(cv::Mat& frame, std::string& error, Outcome& outcome) override;
  DriveResult drive(const robot::WheelSpeeds& wheels, double dt, StepRecord& rec) override;
  double time() const override;
  void wait(double seconds) override;
  std::optional<sim::Pose> true_pose() const override { return std::nullopt; }
  void halt() noexcept override;

  const std::vector<CycleRecord>& cycles() const noexcept { return cycles_; }
  //! Base resets seen during the run (with BaseResetPolicy::stop the run ended at the first).
  int base_resets() const noexcept { return base_resets_; }
  //! Frame-to-wheel-command latencies of the looks [s].
  std::vector<double> latencies() const;
  static const char* csv_header() noexcept;

 private:
  bool stopped() const noexcept { return stop_ && stop_->load(); }
  void log(const CycleRecord& c);
  void set_up_base();

  robot::SerialLink& link_;
  FrameSource& frames_;
  RobotSetup setup_;
  const std::atomic<bool>* stop_;
  std::FILE* csv_;
  BaseResetPolicy on_reset_;
  int base_resets_{0};
  std::chrono::steady_clock::time_point t0_;
  std::chrono::steady_clock::time_point next_tick_;
  std::chrono::steady_clock::time_point frame_time_;
  bool fresh_frame_{false};
  long left_{0}, right_{0};
  int look_{0};
  std::vector<CycleRecord> cycles_;
};

}  // namespace harmonav::nav
