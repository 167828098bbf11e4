// harmonav::nav: what a designed controller pair was designed for. A pair
// designed by harmonav's design protocols records the sampling time and the
// speed of its training references in its metadata ("sampling_time" [s],
// "reference_speed" [m/s]), whether those references had their rate at the first
// step of each path ("first_step_rate"), and the robot it was designed for
// ("robot", a robot file's object); the navigation loop runs a pair best at those
// (docs/design.md, "Sampling time and speed"), so it takes them from the pair
// unless the user sets dt or v_ref, and says when the robot differs.
#pragma once

#include <optional>
#include <string>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/robot_setup.hpp"

namespace harmonav::nav {

struct PairSettings {
  std::optional<double> sampling_time;    //!< Delta t of the design [s]
  std::optional<double> reference_speed;  //!< speed of the training references [m/s]
  //! Whether the training references had their rate at the first step of each path
  //! (NavParams::first_step_rate): metadata "first_step_rate".
  std::optional<bool> first_step_rate;
  std::optional<RobotSetup> robot;  //!< the robot the pair was designed for: metadata "robot"
  bool empty() const noexcept { return !sampling_time && !reference_speed && !first_step_rate && !robot; }
};

//! The settings in a metadata JSON object (absent or null fields stay unset).
//! Throws ConfigError("metadata.sampling_time", ...) for a value that is not a
//! number > 0, and for text that is not a JSON object.
PairSettings settings_from_metadata(const std::string& metadata_json);

//! The pair's settings: from the pair's metadata, a field it lacks from the x
//! controller's metadata (a pair assembled from single controller files).
PairSettings pair_settings(const control::ControllerPair& pair);

//! When the pair states the robot it was designed for and `config` runs another: one line
//! naming both and every difference ("wheel_base: 0.34 vs 0.3", pair's value first); else "".
std::string robot_mismatch(const PairSettings& settings, const NavConfig& config);

//! Sets config.loop.dt, config.loop.speed and config.track.first_step_rate from the pair's
//! settings where it has them; a pair that states its speed also turns auto_speed off (its
//! speed is known, not guessed from its input range). Returns the settings applied.
PairSettings apply_pair_settings(const control::ControllerPair& pair, NavConfig& config);

}  // namespace harmonav::nav
