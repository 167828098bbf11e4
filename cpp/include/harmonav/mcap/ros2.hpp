// harmonav::mcap: ROS 2 messages in CDR (XCDR1, little endian, as rmw serialises them)
// and their ros2msg schemas, for MCAP files that ROS 2 tools (rosbag2, rosbags) and
// Foxglove read as sensor_msgs, nav_msgs, geometry_msgs and std_msgs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace harmonav::mcap::ros2 {

//! builtin_interfaces/Time of t [s] (non-negative).
struct Stamp {
  std::int32_t sec{0};
  std::uint32_t nanosec{0};
  static Stamp from_seconds(double t);
  std::uint64_t nanoseconds() const noexcept { return std::uint64_t(sec) * 1000000000ull + nanosec; }
};

//! A pose in the plane as geometry_msgs/Pose: position (x, y, 0), yaw phi [rad] about z.
struct PlanePose {
  double x{0.0}, y{0.0}, phi{0.0};
};

//! CDR encoding: alignment of each primitive to its size, relative to the data after the
//! 4-byte encapsulation header (00 01 00 00: CDR, little endian).
class CdrWriter {
 public:
  CdrWriter();
  void u8(std::uint8_t v);
  void u32(std::uint32_t v);
  void i32(std::int32_t v);
  void f64(double v);
  void string(const std::string& s);                             //!< uint32 length with the NUL, the bytes, NUL
  void bytes(const std::uint8_t* data, std::size_t size);        //!< uint8[]: uint32 count, the bytes
  void header(const Stamp& stamp, const std::string& frame_id);  //!< std_msgs/Header
  void pose(const PlanePose& p);                                 //!< geometry_msgs/Pose
  std::vector<std::uint8_t> take() { return std::move(buf_); }

 private:
  void align(std::size_t n);
  template <class T>
  void put(T v);
  std::vector<std::uint8_t> buf_;
};

//! The schema name ("sensor_msgs/msg/Image") and ros2msg text (the type's definition and
//! each type it uses, after a "MSG: pkg/Type" separator) of the types below.
struct SchemaText {
  std::string name, text;
};
const SchemaText& image_schema();          //!< sensor_msgs/msg/Image
const SchemaText& path_schema();           //!< nav_msgs/msg/Path
const SchemaText& pose_stamped_schema();   //!< geometry_msgs/msg/PoseStamped
const SchemaText& float64_array_schema();  //!< std_msgs/msg/Float64MultiArray
const SchemaText& int32_array_schema();    //!< std_msgs/msg/Int32MultiArray

//! sensor_msgs/Image: `encoding` "bgr8", "rgb8" or "mono8"; rows of `step` bytes.
std::vector<std::uint8_t> image(const Stamp& stamp, const std::string& frame_id, std::uint32_t height,
                                std::uint32_t width, const std::string& encoding, std::uint32_t step,
                                const std::uint8_t* data);
//! nav_msgs/Path of planar poses, each stamped like the path.
std::vector<std::uint8_t> path(const Stamp& stamp, const std::string& frame_id, const std::vector<PlanePose>& poses);
//! geometry_msgs/PoseStamped.
std::vector<std::uint8_t> pose_stamped(const Stamp& stamp, const std::string& frame_id, const PlanePose& pose);
//! std_msgs/Float64MultiArray with one labelled dimension.
std::vector<std::uint8_t> float64_array(const std::string& label, const std::vector<double>& data);
//! std_msgs/Int32MultiArray with one labelled dimension.
std::vector<std::uint8_t> int32_array(const std::string& label, const std::vector<std::int32_t>& data);

}  // namespace harmonav::mcap::ros2
