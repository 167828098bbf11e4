// harmonav::nav: the sampling time and reference speed a pair was designed for.
#include "harmonav/nav/pair_settings.hpp"

#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/json.hpp"

namespace harmonav::nav {

PairSettings settings_from_metadata(const std::string& metadata_json) {
  const json::Value value = json::parse_object(metadata_json.empty() ? std::string("{}") : metadata_json, "metadata");
  const json::Object meta(value, "metadata", "");
  PairSettings s;
  auto positive = [&](const char* key) -> std::optional<double> {
    if (!meta.has(key)) return std::nullopt;
    const double v = meta.number(key);
    require_positive(v, meta.field(key));
    return v;
  };
  s.sampling_time = positive("sampling_time");
  s.reference_speed = positive("reference_speed");
  if (meta.has("first_step_rate")) s.first_step_rate = meta.boolean("first_step_rate");
  if (meta.has("robot")) {
    meta.object("robot");  // a robot file's object, or an error naming metadata.robot
    try {
      s.robot = robot_setup_from_json(meta.at("robot").dump());
    } catch (const ConfigError& e) {
      throw ConfigError("metadata.robot." + e.field(), e.message());
    }
  }
  return s;
}

PairSettings pair_settings(const control::ControllerPair& pair) {
  PairSettings s = settings_from_metadata(pair.metadata);
  if (!s.sampling_time || !s.reference_speed || !s.first_step_rate || !s.robot) {
    const PairSettings x = settings_from_metadata(pair.x.metadata());
    if (!s.sampling_time) s.sampling_time = x.sampling_time;
    if (!s.reference_speed) s.reference_speed = x.reference_speed;
    if (!s.first_step_rate) s.first_step_rate = x.first_step_rate;
    if (!s.robot) s.robot = x.robot;
  }
  return s;
}

std::string robot_mismatch(const PairSettings& s, const NavConfig& config) {
  std::string out;
  if (s.robot) {
    const RobotSetup running = robot_of(config);
    // v_ref is the navigation's, set from the pair or by the user: compare what the robot is
    RobotSetup designed = *s.robot;
    designed.reference_speed = running.reference_speed;
    const std::vector<std::string> diff = designed.differences(running);
    if (!diff.empty()) {
      out = "the pair was designed for the robot '" + designed.name + "', this navigation runs another (";
      for (std::size_t i = 0; i < diff.size(); ++i) out += (i ? ", " : "") + diff[i];
      out += "; the pair's value first)";
    }
  }
  if (s.reference_speed && *s.reference_speed > config.servo.max_speed) {
    if (!out.empty()) out += "; ";
    out += "the pair was designed for references at " + detail::to_text(*s.reference_speed) +
           " m/s, faster than this robot's wheels (servo.max_speed " + detail::to_text(config.servo.max_speed) +
           " m/s)";
  }
  return out;
}

PairSettings apply_pair_settings(const control::ControllerPair& pair, NavConfig& config) {
  const PairSettings s = pair_settings(pair);
  if (s.sampling_time) config.loop.dt = *s.sampling_time;
  if (s.reference_speed) {
    config.loop.speed = *s.reference_speed;
    config.loop.auto_speed = false;
  }
  if (s.first_step_rate) config.track.first_step_rate = *s.first_step_rate;
  return s;
}

}  // namespace harmonav::nav
