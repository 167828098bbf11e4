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
  } else if (const auto p = meta.find("protocol_name"); p != meta.end() && p->is_string()) {
    s.first_step_rate = p->get<std::string>() != "navigation";
  }
  return s;
}

PairSettings pair_settings(const control::ControllerPair& pair) {
  PairSettings s = settings_from_metadata(pair.metadata);
  if (!s.sampling_time || !s.reference_speed || !s.first_step_rate) {
    const PairSettings x = settings_from_metadata(pair.x.metadata());
    if (!s.sampling_time) s.sampling_time = x.sampling_time;
    if (!s.reference_speed) s.reference_speed = x.reference_speed;
    if (!s.first_step_rate) s.first_step_rate = x.first_step_rate;
  }
  return s;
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
