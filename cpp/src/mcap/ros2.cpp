#include "harmonav/mcap/ros2.hpp"

#include <cmath>
#include <cstring>

#include "harmonav/error.hpp"

namespace harmonav::mcap::ros2 {
namespace {

const char* kSeparator = "================================================================================\n";

std::string msg(const std::string& type, const std::string& text) {
  return kSeparator + ("MSG: " + type + "\n") + text;
}

const std::string kTime = "int32 sec\nuint32 nanosec\n";
const std::string kHeader = "builtin_interfaces/Time stamp\nstring frame_id\n";
const std::string kPoint = "float64 x\nfloat64 y\nfloat64 z\n";
const std::string kQuaternion = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
const std::string kPose = "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n";
const std::string kPoseStamped = "std_msgs/Header header\ngeometry_msgs/Pose pose\n";
const std::string kLayout = "std_msgs/MultiArrayDimension[] dim\nuint32 data_offset\n";
const std::string kDimension = "string label\nuint32 size\nuint32 stride\n";

std::string header_deps() { return msg("std_msgs/Header", kHeader) + msg("builtin_interfaces/Time", kTime); }
std::string pose_deps() {
  return msg("geometry_msgs/Pose", kPose) + msg("geometry_msgs/Point", kPoint) +
         msg("geometry_msgs/Quaternion", kQuaternion);
}
std::string layout_deps() {
  return msg("std_msgs/MultiArrayLayout", kLayout) + msg("std_msgs/MultiArrayDimension", kDimension);
}

void multi_array_layout(CdrWriter& w, const std::string& label, std::size_t size) {
  w.u32(1);  // dim[]: one dimension
  w.string(label);
  w.u32(static_cast<std::uint32_t>(size));
  w.u32(static_cast<std::uint32_t>(size));  // stride
  w.u32(0);                                 // data_offset
}

}  // namespace

Stamp Stamp::from_seconds(double t) {
  require(std::isfinite(t) && t >= 0.0 && t < 2147483647.0, "t",
          "a stamp needs 0 <= t < 2^31 s, got " + detail::to_text(t));
  const auto ns = static_cast<std::uint64_t>(std::llround(t * 1e9));  // nearest nanosecond
  Stamp s;
  s.sec = static_cast<std::int32_t>(ns / 1000000000ull);
  s.nanosec = static_cast<std::uint32_t>(ns % 1000000000ull);
  return s;
}

CdrWriter::CdrWriter() { buf_ = {0x00, 0x01, 0x00, 0x00}; }

void CdrWriter::align(std::size_t n) {
  while ((buf_.size() - 4) % n != 0) buf_.push_back(0);
}

template <class T>
void CdrWriter::put(T v) {
  align(sizeof(T));
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));  // little-endian host (x86-64, ARM)
  buf_.insert(buf_.end(), bytes, bytes + sizeof(T));
}

void CdrWriter::u8(std::uint8_t v) { buf_.push_back(v); }
void CdrWriter::u32(std::uint32_t v) { put(v); }
void CdrWriter::i32(std::int32_t v) { put(v); }
void CdrWriter::f64(double v) { put(v); }

void CdrWriter::string(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size() + 1));
  buf_.insert(buf_.end(), s.begin(), s.end());
  buf_.push_back(0);
}

void CdrWriter::bytes(const std::uint8_t* data, std::size_t size) {
  u32(static_cast<std::uint32_t>(size));
  buf_.insert(buf_.end(), data, data + size);
}

void CdrWriter::header(const Stamp& stamp, const std::string& frame_id) {
  i32(stamp.sec);
  u32(stamp.nanosec);
  string(frame_id);
}

void CdrWriter::pose(const PlanePose& p) {
  f64(p.x);
  f64(p.y);
  f64(0.0);
  // a rotation by phi about z
  f64(0.0);
  f64(0.0);
  f64(std::sin(0.5 * p.phi));
  f64(std::cos(0.5 * p.phi));
}

const SchemaText& image_schema() {
  static const SchemaText s{"sensor_msgs/msg/Image",
                            "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\n"
                            "uint32 step\nuint8[] data\n" +
                                header_deps()};
  return s;
}

const SchemaText& pose_stamped_schema() {
  static const SchemaText s{"geometry_msgs/msg/PoseStamped", kPoseStamped + header_deps() + pose_deps()};
  return s;
}

const SchemaText& path_schema() {
  static const SchemaText s{"nav_msgs/msg/Path", "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n" +
                                                     header_deps() + msg("geometry_msgs/PoseStamped", kPoseStamped) +
                                                     pose_deps()};
  return s;
}

const SchemaText& float64_array_schema() {
  static const SchemaText s{"std_msgs/msg/Float64MultiArray",
                            "std_msgs/MultiArrayLayout layout\nfloat64[] data\n" + layout_deps()};
  return s;
}

const SchemaText& int32_array_schema() {
  static const SchemaText s{"std_msgs/msg/Int32MultiArray",
                            "std_msgs/MultiArrayLayout layout\nint32[] data\n" + layout_deps()};
  return s;
}

std::vector<std::uint8_t> image(const Stamp& stamp, const std::string& frame_id, std::uint32_t height,
                                std::uint32_t width, const std::string& encoding, std::uint32_t step,
                                const std::uint8_t* data) {
  CdrWriter w;
  w.header(stamp, frame_id);
  w.u32(height);
  w.u32(width);
  w.string(encoding);
  w.u8(0);  // is_bigendian
  w.u32(step);
  w.bytes(data, std::size_t(step) * height);
  return w.take();
}

std::vector<std::uint8_t> path(const Stamp& stamp, const std::string& frame_id, const std::vector<PlanePose>& poses) {
  CdrWriter w;
  w.header(stamp, frame_id);
  w.u32(static_cast<std::uint32_t>(poses.size()));
  for (const auto& p : poses) {
    w.header(stamp, frame_id);
    w.pose(p);
  }
  return w.take();
}

std::vector<std::uint8_t> pose_stamped(const Stamp& stamp, const std::string& frame_id, const PlanePose& pose) {
  CdrWriter w;
  w.header(stamp, frame_id);
  w.pose(pose);
  return w.take();
}

std::vector<std::uint8_t> float64_array(const std::string& label, const std::vector<double>& data) {
  CdrWriter w;
  multi_array_layout(w, label, data.size());
  w.u32(static_cast<std::uint32_t>(data.size()));
  for (double v : data) w.f64(v);
  return w.take();
}

std::vector<std::uint8_t> int32_array(const std::string& label, const std::vector<std::int32_t>& data) {
  CdrWriter w;
  multi_array_layout(w, label, data.size());
  w.u32(static_cast<std::uint32_t>(data.size()));
  for (std::int32_t v : data) w.i32(v);
  return w.take();
}

}  // namespace harmonav::mcap::ros2
