// harmonav::nav: the sampling time and reference speed a pair was designed for.
#include "harmonav/nav/pair_settings.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "harmonav/error.hpp"

namespace harmonav::nav {

namespace {

using json = nlohmann::json;

std::optional<double> positive_number(const json& meta, const char* key) {
  const auto it = meta.find(key);
  if (it == meta.end() || it->is_null()) return std::nullopt;
  const std::string field = std::string("metadata.") + key;
  if (!it->is_number()) throw ConfigError(field, "must be a number, got " + it->dump());
  const double v = it->get<double>();
  if (!(std::isfinite(v) && v > 0.0)) throw ConfigError(field, "must be > 0, got " + detail::to_text(v));
  return v;
}

}  // namespace

PairSettings settings_from_metadata(const std::string& metadata_json) {
  json meta;
  try {
    meta = json::parse(metadata_json.empty() ? std::string("{}") : metadata_json);
  } catch (const json::exception& e) {
    throw ConfigError("metadata", std::string("malformed JSON: ") + e.what());
  }
  if (!meta.is_object()) throw ConfigError("metadata", "must be a JSON object");
  PairSettings s;
  s.sampling_time = positive_number(meta, "sampling_time");
  s.reference_speed = positive_number(meta, "reference_speed");
  if (const auto it = meta.find("first_step_rate"); it != meta.end() && !it->is_null()) {
    if (!it->is_boolean()) throw ConfigError("metadata.first_step_rate", "must be true or false, got " + it->dump());
    s.first_step_rate = it->get<bool>();
  }
  if (const auto it = meta.find("robot"); it != meta.end() && !it->is_null()) {
    if (!it->is_object()) throw ConfigError("metadata.robot", "must be a robot file's object, got " + it->dump());
    try {
      s.robot = robot_setup_from_json(it->dump());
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

PairSettings apply_pair_settings(const control::ControllerPair& pair, NavParams& params) {
  const PairSettings s = pair_settings(pair);
  if (s.sampling_time) params.dt = *s.sampling_time;
  if (s.reference_speed) {
    params.speed = *s.reference_speed;
    params.auto_speed = false;
  }
  if (s.first_step_rate) params.first_step_rate = *s.first_step_rate;
  return s;
}

}  // namespace harmonav::nav
