// harmonav::nav: the real robot as a navigation platform.
#include "harmonav/nav/robot_platform.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/json.hpp"
#include "harmonav/names.hpp"

namespace harmonav::nav {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {
constexpr NameTable<BaseResetPolicy, 2> kBaseResetPolicyNames{
    {{{BaseResetPolicy::stop, "stop"}, {BaseResetPolicy::reinit, "reinit"}}}};
}  // namespace

std::string to_string(BaseResetPolicy p) { return kBaseResetPolicyNames.name(p); }
BaseResetPolicy base_reset_policy_from_string(const std::string& name, const std::string& field) {
  return kBaseResetPolicyNames.parse(name, field, "base reset policy");
}

// ------------------------------------------------------------------ frames

FrameSource::FrameSource(const std::string& spec, int width, int height) : spec_(spec) {
  require(!spec.empty(), "source", "is empty (a camera index, a video file or a folder of images)");
  const bool digits = std::all_of(spec.begin(), spec.end(), [](unsigned char c) { return std::isdigit(c); });
  std::error_code ec;
  if (!digits && fs::is_directory(spec, ec)) {
    for (const auto& entry : fs::directory_iterator(spec, ec)) {
      if (!entry.is_regular_file()) continue;
      std::string ext = entry.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
      if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".pgm" || ext == ".ppm" ||
          ext == ".tif" || ext == ".tiff")
        files_.push_back(entry.path().string());
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty()) throw ConfigError("source", "the folder holds no images", spec);
    return;
  }
  live_ = digits || spec.rfind("/dev/", 0) == 0;
  if (!live_ && !fs::exists(spec, ec)) throw ConfigError("source", "no such file or folder", spec);
  const bool opened = digits ? capture_.open(std::stoi(spec)) : capture_.open(spec);
  if (!opened || !capture_.isOpened())
    throw ConfigError("source", live_ ? "cannot open the camera" : "cannot open the video file", spec);
  if (live_ && width > 0 && height > 0) {
    capture_.set(cv::CAP_PROP_FRAME_WIDTH, width);
    capture_.set(cv::CAP_PROP_FRAME_HEIGHT, height);
  }
}

bool FrameSource::read(cv::Mat& frame) {
  if (!files_.empty()) {
    while (next_ < files_.size()) {
      frame = cv::imread(files_[next_++], cv::IMREAD_COLOR);
      if (!frame.empty()) {
        ++count_;
        return true;
      }
    }
    return false;
  }
  if (!capture_.read(frame) || frame.empty()) return false;
  ++count_;
  return true;
}

// ------------------------------------------------------------------ platform

RobotPlatform::RobotPlatform(robot::SerialLink& link, FrameSource& frames, RobotSetup setup,
                             const std::atomic<bool>* stop, std::FILE* csv_log, BaseResetPolicy on_reset)
    : link_(link), frames_(frames), setup_(setup), stop_(stop), csv_(csv_log), on_reset_(on_reset) {
  setup_.validate();
  t0_ = next_tick_ = Clock::now();
  if (csv_) {
    std::fputs(csv_header(), csv_);
    std::fflush(csv_);
  }
}

void RobotPlatform::set_up_base() {
  link_.set_timeout(setup_.command_timeout_ms);
  link_.reset_encoders();
  link_.servo_power(true);
  left_ = right_ = 0;
}

void RobotPlatform::start() {
  link_.ping();
  set_up_base();
  t0_ = next_tick_ = Clock::now();
}

double RobotPlatform::time() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

void RobotPlatform::wait(double seconds) {
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (!stopped() && Clock::now() < until)
    std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(10), until - Clock::now()));
}

bool RobotPlatform::capture(cv::Mat& frame, std::string& error, Outcome& outcome) {
  if (stopped()) {
    error = "stopped by the operator";
    outcome = Outcome::stopped;
    return false;
  }
  try {
    link_.set_speed(0, 0);  // the paper's robot stops to look (sect. 4.2)
  } catch (const std::exception& e) {
    error = std::string("serial link: ") + e.what();
    outcome = Outcome::error;
    return false;
  }
  wait(setup_.settle_time);
  if (frames_.live())
    for (int i = 0; i < setup_.flush_frames; ++i) frames_.read(frame);
  if (!frames_.read(frame)) {
    error = frames_.live() ? "the camera delivered no frame" : "no more recorded frames";
    outcome = frames_.live() ? Outcome::error : Outcome::stopped;
    return false;
  }
  ++look_;
  frame_time_ = Clock::now();
  fresh_frame_ = true;
  next_tick_ = frame_time_;
  return true;
}

DriveResult RobotPlatform::drive(const robot::WheelSpeeds& ws, double dt, StepRecord& rec) {
  DriveResult d;
  if (stopped()) {
    d.ok = false;
    d.outcome = Outcome::stopped;
    d.message = "stopped by the operator";
    return d;
  }
  CycleRecord c;
  c.t = time();
  c.look = rec.look;
  c.x = rec.estimate.x;
  c.y = rec.estimate.y;
  c.phi = rec.estimate.phi;
  c.r_x = rec.r_x;
  c.r_y = rec.r_y;
  c.u_x = rec.u_x;
  c.u_y = rec.u_y;
  c.v_left = ws.left;
  c.v_right = ws.right;
  c.left_us = setup_.servo.offset_for(ws.left);
  c.right_us = setup_.servo.offset_for(ws.right);
  c.action = robot::to_string(ws.action);
  try {
    link_.set_speed(c.left_us, c.right_us);
    const auto now = Clock::now();
    if (fresh_frame_) {
      c.latency = std::chrono::duration<double>(now - frame_time_).count();
      fresh_frame_ = false;
    }
    // hold the command until the next sampling instant
    if (next_tick_ < now) next_tick_ = now;
    next_tick_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
    while (!stopped() && Clock::now() < next_tick_)
      std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(5), next_tick_ - Clock::now()));
    const protocol::Encoders e = link_.encoders();
    d.dp_left = static_cast<double>(e.left - left_);
    d.dp_right = static_cast<double>(e.right - right_);
    left_ = e.left;
    right_ = e.right;
    c.left_count = left_;
    c.right_count = right_;
  } catch (const robot::BaseReset& e) {
    // The counts restarted at 0: the step's motion is unknown, never a jump back to the origin.
    ++base_resets_;
    d.dp_left = d.dp_right = 0.0;
    c.left_count = c.right_count = 0;
    c.action = "base_reset";
    if (on_reset_ == BaseResetPolicy::reinit) {
      try {
        set_up_base();
      } catch (const std::exception& again) {
        d.ok = false;
        d.outcome = Outcome::error;
        d.message = std::string("base reset, and setting it up again failed: ") + again.what();
      }
    } else {
      d.ok = false;
      d.outcome = Outcome::error;
      d.message = std::string("base reset: ") + e.what();
    }
  } catch (const robot::LinkError& e) {
    d.ok = false;
    d.outcome = Outcome::error;
    d.message = std::string("serial link lost: ") + e.what();
  } catch (const robot::BaseError& e) {
    d.ok = false;
    d.outcome = Outcome::error;
    d.message = e.what();
  }
  log(c);
  return d;
}

void RobotPlatform::halt() noexcept {
  try {
    link_.stop();
    link_.servo_power(false);
  } catch (...) {
    // the link is gone: the base stops the wheels by itself when its command timeout expires
  }
}

std::vector<double> RobotPlatform::latencies() const {
  std::vector<double> out;
  for (const auto& c : cycles_)
    if (c.latency >= 0.0) out.push_back(c.latency);
  return out;
}

const char* RobotPlatform::csv_header() noexcept {
  return "t,look,x,y,phi,r_x,r_y,u_x,u_y,v_left,v_right,left_us,right_us,left_count,right_count,latency,action\n";
}

void RobotPlatform::log(const CycleRecord& c) {
  cycles_.push_back(c);
  if (!csv_) return;
  std::fprintf(csv_, "%.6f,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%d,%ld,%ld,%.6f,%s\n", c.t, c.look, c.x,
               c.y, c.phi, c.r_x, c.r_y, c.u_x, c.u_y, c.v_left, c.v_right, c.left_us, c.right_us, c.left_count,
               c.right_count, c.latency, c.action.c_str());
  std::fflush(csv_);  // every cycle reaches the file at once: nothing is lost if the run ends abruptly
}

}  // namespace harmonav::nav
