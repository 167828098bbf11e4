#include "harmonav/design/axis.hpp"

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::design {

using control::InputSource;
using control::Signal;

namespace {
constexpr NameTable<AxisInputs, 3> axis_inputs_names{
    {{{AxisInputs::error_reference, "error_reference"}, {AxisInputs::state, "state"}, {AxisInputs::error, "error"}}}};
}  // namespace

std::string to_string(AxisInputs v) { return axis_inputs_names.name(v); }

AxisInputs axis_inputs_from_string(const std::string& name) {
  return axis_inputs_names.parse(name, "inputs", "axis input layout");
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
