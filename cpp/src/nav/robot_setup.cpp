// harmonav::nav: the robot file.
#include "harmonav/nav/robot_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/json.hpp"

namespace harmonav::nav {

void RobotSetup::validate() const {
  servo.validate();
  link.validate();
  require_positive(wheel_base, "wheel_base");
  require_positive(wheel_radius, "wheel_radius");
  require(pulses_per_turn >= 1, "pulses_per_turn", "must be >= 1, got " + std::to_string(pulses_per_turn));
  require_positive(robot_radius, "robot_radius");
  require_positive(reference_speed, "reference_speed");
  require(reference_speed <= servo.max_speed, "reference_speed",
          "is " + detail::to_text(reference_speed) + " m/s, above the servos' max_speed " +
              detail::to_text(servo.max_speed) + " m/s");
  require(command_timeout_ms >= 20 && command_timeout_ms <= 60000, "command_timeout_ms",
          "must lie in [20, 60000], got " + std::to_string(command_timeout_ms));
  require_non_negative(settle_time, "settle_time");
  require(flush_frames >= 0 && flush_frames <= 30, "flush_frames", "must lie in [0, 30]");
}

void RobotSetup::apply(NavConfig& c) const {
  validate();
  c.wheels.wheel_base = wheel_base;
  c.wheels.max_wheel_speed = servo.max_speed;
  c.servo = servo;
  c.odometry.wheel_base = wheel_base;
  c.odometry.wheel_radius = wheel_radius;
  c.odometry.pulses_per_turn = pulses_per_turn;
  c.loop.robot_radius = robot_radius;
  c.plan.image.half_width = robot_radius;
  c.loop.speed = reference_speed;
  cap_speeds(c);
}

std::vector<std::string> RobotSetup::cap_speeds(NavConfig& c) const {
  std::vector<std::string> warnings;
  char buf[200];
  if (!(c.loop.speed <= servo.max_speed)) {
    std::snprintf(buf, sizeof buf,
                  "reference speed %.4g m/s capped at the servos' max_speed %.4g m/s (robot file: servo.max_speed)",
                  c.loop.speed, servo.max_speed);
    warnings.emplace_back(buf);
    c.loop.speed = servo.max_speed;
  }
  const double spin_cap = 0.8 * servo.max_speed;  // a turn in place keeps a margin for the wheels' spread
  if (!(c.look.spin_speed <= spin_cap)) {
    std::snprintf(buf, sizeof buf, "turn-in-place speed %.4g m/s capped at 0.8 x servo.max_speed = %.4g m/s",
                  c.look.spin_speed, spin_cap);
    warnings.emplace_back(buf);
    c.look.spin_speed = spin_cap;
  }
  return warnings;
}

std::vector<std::string> RobotSetup::differences(const RobotSetup& o) const {
  std::vector<std::string> out;
  auto number = [&](const char* field, double a, double b) {
    if (std::abs(a - b) > 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}))
      out.push_back(std::string(field) + ": " + detail::to_text(a) + " vs " + detail::to_text(b));
  };
  number("wheel_base", wheel_base, o.wheel_base);
  number("wheel_radius", wheel_radius, o.wheel_radius);
  number("pulses_per_turn", pulses_per_turn, o.pulses_per_turn);
  number("reference_speed", reference_speed, o.reference_speed);
  number("servo.max_speed", servo.max_speed, o.servo.max_speed);
  number("servo.deadband_us", servo.deadband_us, o.servo.deadband_us);
  number("servo.saturation_us", servo.saturation_us, o.servo.saturation_us);
  return out;
}

RobotSetup robot_of(const NavConfig& c) {
  RobotSetup r;
  r.name.clear();
  r.servo = c.servo;
  r.wheel_base = c.wheels.wheel_base;
  r.wheel_radius = c.odometry.wheel_radius;
  r.pulses_per_turn = c.odometry.pulses_per_turn;
  r.robot_radius = c.loop.robot_radius;
  r.reference_speed = c.loop.speed;
  return r;
}

namespace {
RobotSetup read_robot_setup(const json::Object& j) {
  j.header("harmonav.robot", 1);
  j.only({"format", "version", "name", "wheel_base", "wheel_radius", "pulses_per_turn", "robot_radius",
          "reference_speed", "servo", "link", "command_timeout_ms", "settle_time", "flush_frames", "metadata"});
  j.metadata();
  RobotSetup s;
  s.name = j.text("name", s.name);
  s.wheel_base = j.number("wheel_base", s.wheel_base);
  s.wheel_radius = j.number("wheel_radius", s.wheel_radius);
  s.pulses_per_turn = j.int_value("pulses_per_turn", s.pulses_per_turn, 1, 1 << 30);
  s.robot_radius = j.number("robot_radius", s.robot_radius);
  s.reference_speed = j.number("reference_speed", s.reference_speed);
  s.command_timeout_ms = j.int_value("command_timeout_ms", s.command_timeout_ms, 20, 60000);
  s.settle_time = j.number("settle_time", s.settle_time);
  s.flush_frames = j.int_value("flush_frames", s.flush_frames, 0, 30);
  if (j.has("servo")) {
    const json::Object v = j.object("servo");
    v.only({"max_speed", "deadband_us", "saturation_us"});
    s.servo.max_speed = v.number("max_speed", s.servo.max_speed);
    s.servo.deadband_us = v.int_value("deadband_us", s.servo.deadband_us, -1000000, 1000000);
    s.servo.saturation_us = v.int_value("saturation_us", s.servo.saturation_us, -1000000, 1000000);
  }
  if (j.has("link")) {
    const json::Object v = j.object("link");
    v.only({"baud", "reply_timeout", "retries"});
    s.link.baud = v.int_value("baud", s.link.baud, 1, 100000000);
    s.link.reply_timeout = v.number("reply_timeout", s.link.reply_timeout);
    s.link.retries = v.int_value("retries", s.link.retries, 0, 1000000);
  }
  s.validate();
  return s;
}
}  // namespace

RobotSetup robot_setup_from_json(const std::string& text, const std::string& source) {
  return json::with_source(source,
                           [&] { return read_robot_setup(json::Object(json::parse(text, source), "", source)); });
}

std::string robot_setup_to_json(const RobotSetup& s, int indent) {
  json::Value j{{"format", "harmonav.robot"},
                {"version", 1},
                {"name", s.name},
                {"wheel_base", s.wheel_base},
                {"wheel_radius", s.wheel_radius},
                {"pulses_per_turn", s.pulses_per_turn},
                {"robot_radius", s.robot_radius},
                {"reference_speed", s.reference_speed},
                {"servo",
                 {{"max_speed", s.servo.max_speed},
                  {"deadband_us", s.servo.deadband_us},
                  {"saturation_us", s.servo.saturation_us}}},
                {"link", {{"baud", s.link.baud}, {"reply_timeout", s.link.reply_timeout}, {"retries", s.link.retries}}},
                {"command_timeout_ms", s.command_timeout_ms},
                {"settle_time", s.settle_time},
                {"flush_frames", s.flush_frames}};
  return j.dump(indent) + "\n";
}

RobotSetup load_robot_setup(const std::string& path) {
  return json::with_source(path, [&] { return read_robot_setup(json::Object(json::parse_file(path), "", path)); });
}

}  // namespace harmonav::nav
