#include "harmonav/design/axis.hpp"

#include "harmonav/error.hpp"

namespace harmonav::design {

using control::InputSource;
using control::Signal;

std::string to_string(AxisInputs a) {
  switch (a) {
    case AxisInputs::error_reference:
      return "error_reference";
    case AxisInputs::state:
      return "state";
    case AxisInputs::error:
      return "error";
  }
  return "?";
}

AxisInputs axis_inputs_from_string(const std::string& name) {
  if (name == "error_reference") return AxisInputs::error_reference;
  if (name == "state") return AxisInputs::state;
  if (name == "error") return AxisInputs::error;
  throw ConfigError("inputs", "unknown axis input layout '" + name + "' (expected error_reference, state or error)");
}

void AxisControllerParams::validate() const {
  require_positive(pole, "pole");
  require_positive(adaptation_gain, "adaptation_gain");
  require_non_negative(v_bar, "v_bar");
}

control::AdaptiveFuzzyController axis_base_controller(const AxisControllerParams& p) {
  p.validate();
  std::vector<InputSource> sources;
  switch (p.inputs) {
    case AxisInputs::error_reference:
      sources = {InputSource{Signal::error, 0}, InputSource{Signal::reference, 1}};
      break;
    case AxisInputs::state:
      sources = {InputSource{Signal::state, 0}};
      break;
    case AxisInputs::error:
      sources = {InputSource{Signal::error, 0}};
      break;
  }
  std::vector<fuzzy::Partition> parts(sources.size(), fuzzy::Partition::uniform(5));
  long rules = 1;
  for (const auto& part : parts) rules *= part.size();
  fuzzy::TSSystem system(parts, Eigen::VectorXd::Zero(rules));
  control::ErrorDynamics dynamics(Eigen::VectorXd::Constant(1, p.pole), Eigen::MatrixXd::Identity(1, 1));
  control::AdaptationParams adaptation;
  adaptation.enabled = true;
  adaptation.gain = p.adaptation_gain;
  adaptation.mode = p.adaptation_mode;
  control::SupervisoryParams supervisory;
  supervisory.enabled = p.supervisory;
  supervisory.v_bar = p.v_bar;
  supervisory.f_upper = 0.0;  // eq. 23: f = 0
  supervisory.b_lower = 1.0;  // b = 1
  return control::AdaptiveFuzzyController(std::move(system), std::move(dynamics), std::move(sources), adaptation,
                                          supervisory, true, p.name);
}

}  // namespace harmonav::design
