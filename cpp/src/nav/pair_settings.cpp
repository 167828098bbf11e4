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
  if (meta.has("first_step_rate")) {
    s.first_step_rate = meta.boolean("first_step_rate");
  } else if (meta.has("protocol_name") && meta.at("protocol_name").is_string()) {
    s.first_step_rate = meta.text("protocol_name") != "navigation";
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
