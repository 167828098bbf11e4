// harmonav::control: the controller file format (docs/controller-format.md,
// schema in docs/controller.schema.json).
#pragma once

#include <string>

#include "harmonav/control/adaptive_controller.hpp"

namespace harmonav::control {

constexpr int kControllerFormatVersion = 1;

//! A controller as JSON text (format "harmonav.controller", version 1).
std::string controller_to_json(const AdaptiveFuzzyController& controller, int indent = 2);
//! Parses controller JSON (harmonav/json.hpp: depth, duplicate keys, integer
//! ranges); throws ConfigError naming `source`, the field (for instance
//! "inputs[1].partition.inner_peaks[0]") and the value for a bad value, an
//! unknown key, a missing field, an unknown version or malformed JSON.
//! The file holds the designed singletons and, when the controller has adapted
//! since (theta() differs from them), the working theta as "theta": loading
//! gives back the controller as it was saved, theta included.
AdaptiveFuzzyController controller_from_json(const std::string& text, const std::string& source = {});

AdaptiveFuzzyController load_controller(const std::string& path);
//! Written atomically: the previous file survives any failure.
void save_controller(const AdaptiveFuzzyController& controller, const std::string& path);

//! The x- and y-direction controllers of the robot (sect. 4.4), one file.
struct ControllerPair {
  AdaptiveFuzzyController x;
  AdaptiveFuzzyController y;
  std::string metadata{"{}"};
};

std::string controller_pair_to_json(const ControllerPair& pair, int indent = 2);
ControllerPair controller_pair_from_json(const std::string& text, const std::string& source = {});
ControllerPair load_controller_pair(const std::string& path);
void save_controller_pair(const ControllerPair& pair, const std::string& path);

}  // namespace harmonav::control
