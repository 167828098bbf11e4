#include "harmonav/nav/mcap_log.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"
#include "harmonav/mcap/ros2.hpp"

namespace harmonav::nav {
namespace {

using mcap::ros2::PlanePose;
using mcap::ros2::Stamp;

constexpr const char* kWorld = "world";

//! The planned path's poses, heading along the path.
std::vector<PlanePose> path_poses(const std::vector<Eigen::Vector2d>& path, double length_limit) {
  std::vector<PlanePose> poses;
  double s = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) s += (path[i] - path[i - 1]).norm();
    if (s > length_limit + 1e-9) break;
    const Eigen::Vector2d d =
        i + 1 < path.size() ? path[i + 1] - path[i] : (i > 0 ? path[i] - path[i - 1] : Eigen::Vector2d(1, 0));
    poses.push_back({path[i].x(), path[i].y(), std::atan2(d.y(), d.x())});
  }
  return poses;
}

std::vector<std::uint8_t> image_message(const Stamp& stamp, const cv::Mat& m, const std::string& frame) {
  cv::Mat c = m.isContinuous() ? m : m.clone();
  const bool mono = c.channels() == 1;
  if (c.depth() != CV_8U || (c.channels() != 1 && c.channels() != 3))
    throw ConfigError("frame", "expected an 8-bit grey or BGR image, got type " + std::to_string(c.type()));
  return mcap::ros2::image(stamp, frame, static_cast<std::uint32_t>(c.rows), static_cast<std::uint32_t>(c.cols),
                           mono ? "mono8" : "bgr8", static_cast<std::uint32_t>(c.step[0]), c.ptr<std::uint8_t>(0));
}

}  // namespace

McapRunLog::McapRunLog(const std::string& path, bool simulated, double start_time, mcap::WriterParams params)
    : writer_(path, std::move(params)), simulated_(simulated), start_time_(start_time) {
  require(std::isfinite(start_time) && start_time >= 0.0, "start_time", "must be >= 0 [s]");
  namespace r = mcap::ros2;
  auto schema = [&](const r::SchemaText& s) { return writer_.add_schema(s.name, "ros2msg", s.text); };
  const auto image = schema(r::image_schema());
  const auto path_s = schema(r::path_schema());
  const auto pose = schema(r::pose_stamped_schema());
  const auto f64 = schema(r::float64_array_schema());
  const auto i32 = schema(r::int32_array_schema());
  image_ = writer_.add_channel("/camera/image", image, "cdr");
  binary_ = writer_.add_channel("/camera/binary", image, "cdr");
  planned_ = writer_.add_channel("/path/planned", path_s, "cdr");
  tracked_ = writer_.add_channel("/path/tracked", path_s, "cdr");
  pose_ = writer_.add_channel("/pose", pose, "cdr");
  true_pose_ = simulated_ ? writer_.add_channel("/pose/true", pose, "cdr") : 0;
  command_ = writer_.add_channel("/wheels/command", f64, "cdr");
  encoders_ = writer_.add_channel("/wheels/encoders", i32, "cdr");
}

void McapRunLog::look(const LookRecord& look) {
  const Stamp stamp = Stamp::from_seconds(start_time_ + look.t);
  const std::uint64_t t = stamp.nanoseconds();
  if (!look.frame.empty()) writer_.write(image_, t, image_message(stamp, look.frame, "camera"));
  if (!look.binary.empty()) writer_.write(binary_, t, image_message(stamp, look.binary, "camera"));
  if (!look.path.empty()) {
    writer_.write(planned_, t, mcap::ros2::path(stamp, kWorld, path_poses(look.path, INFINITY)));
    writer_.write(tracked_, t, mcap::ros2::path(stamp, kWorld, path_poses(look.path, look.tracked_length)));
  }
}

void McapRunLog::step(const StepRecord& s) {
  const Stamp stamp = Stamp::from_seconds(start_time_ + s.t);
  const std::uint64_t t = stamp.nanoseconds();
  writer_.write(pose_, t, mcap::ros2::pose_stamped(stamp, kWorld, {s.estimate.x, s.estimate.y, s.estimate.phi}));
  if (simulated_)
    writer_.write(true_pose_, t, mcap::ros2::pose_stamped(stamp, kWorld, {s.pose.x, s.pose.y, s.pose.phi}));
  writer_.write(command_, t, mcap::ros2::float64_array("wheel", {s.v_left, s.v_right}));
  counts_[0] += s.dp_left;
  counts_[1] += s.dp_right;
  writer_.write(encoders_, t,
                mcap::ros2::int32_array("wheel", {static_cast<std::int32_t>(std::lround(counts_[0])),
                                                  static_cast<std::int32_t>(std::lround(counts_[1]))}));
}

void McapRunLog::on_look(const LookRecord& look) noexcept {
  if (!error_.empty()) return;
  try {
    this->look(look);
  } catch (const std::exception& e) {
    error_ = e.what();
  } catch (...) {
    error_ = "unknown error";
  }
}

void McapRunLog::on_step(const StepRecord& step) noexcept {
  if (!error_.empty()) return;
  try {
    this->step(step);
  } catch (const std::exception& e) {
    error_ = e.what();
  } catch (...) {
    error_ = "unknown error";
  }
}

void McapRunLog::close() {
  try {
    writer_.close();
  } catch (const std::exception&) {
    if (error_.empty()) throw;
  }
  if (!error_.empty()) throw ConfigError("mcap", error_ + " (logging stopped there)");
}

std::uint64_t write_mcap(const NavResult& result, const std::string& path, bool simulated) {
  McapRunLog log(path, simulated);
  std::size_t k = 0;
  for (const auto& s : result.steps) {
    while (k < result.looks_log.size() && result.looks_log[k].t <= s.t) log.look(result.looks_log[k++]);
    log.step(s);
  }
  while (k < result.looks_log.size()) log.look(result.looks_log[k++]);
  log.close();
  return log.message_count();
}

}  // namespace harmonav::nav
