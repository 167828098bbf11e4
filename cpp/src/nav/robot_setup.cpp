// harmonav::nav: the robot file.
#include "harmonav/nav/robot_setup.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "harmonav/error.hpp"
#include "harmonav/io.hpp"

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
  c.loop.speed = reference_speed;
  // the wheels cannot go faster than the servos
  c.loop.spin_speed = std::min(c.loop.spin_speed, 0.8 * servo.max_speed);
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
using json = nlohmann::json;

double number(const json& j, const char* key, double fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_number()) throw ConfigError(where + key, "must be a number");
  const double v = j.at(key).get<double>();
  require_finite(v, where + key);
  return v;
}

int integer(const json& j, const char* key, int fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_number_integer()) throw ConfigError(where + key, "must be an integer");
  return j.at(key).get<int>();
}

void only(const json& j, std::initializer_list<const char*> keys, const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (std::find_if(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; }) == keys.end())
      throw ConfigError(where + it.key(), "unknown key");
}
}  // namespace

RobotSetup robot_setup_from_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw ConfigError("(file)", std::string("malformed JSON: ") + e.what(), source);
  }
  try {
    if (!j.is_object()) throw ConfigError("(top level)", "must be a JSON object");
    if (j.value("format", std::string()) != "harmonav.robot")
      throw ConfigError("format", "expected \"harmonav.robot\"");
    if (integer(j, "version", 0, "") != 1) throw ConfigError("version", "unsupported version (this build reads 1)");
    only(j,
         {"format", "version", "name", "wheel_base", "wheel_radius", "pulses_per_turn", "robot_radius",
          "reference_speed", "servo", "link", "command_timeout_ms", "settle_time", "flush_frames", "metadata"},
         "");
    RobotSetup s;
    if (j.contains("name")) {
      if (!j.at("name").is_string()) throw ConfigError("name", "must be a string");
      s.name = j.at("name").get<std::string>();
    }
    s.wheel_base = number(j, "wheel_base", s.wheel_base, "");
    s.wheel_radius = number(j, "wheel_radius", s.wheel_radius, "");
    s.pulses_per_turn = integer(j, "pulses_per_turn", s.pulses_per_turn, "");
    s.robot_radius = number(j, "robot_radius", s.robot_radius, "");
    s.reference_speed = number(j, "reference_speed", s.reference_speed, "");
    s.command_timeout_ms = integer(j, "command_timeout_ms", s.command_timeout_ms, "");
    s.settle_time = number(j, "settle_time", s.settle_time, "");
    s.flush_frames = integer(j, "flush_frames", s.flush_frames, "");
    if (j.contains("servo")) {
      const json& v = j.at("servo");
      only(v, {"max_speed", "deadband_us", "saturation_us"}, "servo.");
      s.servo.max_speed = number(v, "max_speed", s.servo.max_speed, "servo.");
      s.servo.deadband_us = integer(v, "deadband_us", s.servo.deadband_us, "servo.");
      s.servo.saturation_us = integer(v, "saturation_us", s.servo.saturation_us, "servo.");
    }
    if (j.contains("link")) {
      const json& v = j.at("link");
      only(v, {"baud", "reply_timeout", "retries"}, "link.");
      s.link.baud = integer(v, "baud", s.link.baud, "link.");
      s.link.reply_timeout = number(v, "reply_timeout", s.link.reply_timeout, "link.");
      s.link.retries = integer(v, "retries", s.link.retries, "link.");
    }
    s.validate();
    return s;
  } catch (const ConfigError& e) {
    throw ConfigError(e.field(), e.message(), source);
  }
}

std::string robot_setup_to_json(const RobotSetup& s, int indent) {
  json j{{"format", "harmonav.robot"},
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

RobotSetup load_robot_setup(const std::string& path) { return robot_setup_from_json(read_text_file(path), path); }

}  // namespace harmonav::nav
