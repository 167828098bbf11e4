#include "harmonav/design/axis.hpp"

#include <algorithm>

#include "harmonav/error.hpp"
#include "harmonav/fuzzy/membership.hpp"
#include "harmonav/fuzzy/ts_system.hpp"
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

namespace {
constexpr NameTable<AxisSingletons, 2> axis_singletons_names{
    {{{AxisSingletons::ideal, "ideal"}, {AxisSingletons::zeros, "zeros"}}}};
}  // namespace

std::string to_string(AxisSingletons v) { return axis_singletons_names.name(v); }

AxisSingletons axis_singletons_from_string(const std::string& name) {
  return axis_singletons_names.parse(name, "singletons", "start of the singletons");
}

void AxisControllerParams::validate() const {
  require_positive(pole, "pole");
  require_non_negative(adaptation_gain, "adaptation_gain");
  require_non_negative(v_bar, "v_bar");
  require(mf_count >= 2 && mf_count <= 50, "mf_count", "must lie in [2, 50], got " + std::to_string(mf_count));
  require_positive(error_range, "error_range");
  require_positive(rate_range, "rate_range");
  require_positive(state_range, "state_range");
  require(!(singletons == AxisSingletons::ideal && inputs == AxisInputs::state), "singletons",
          "'ideal' needs an error-based input layout; use 'zeros' with inputs 'state'");
}

AxisControllerParams paper_axis_params(const std::string& axis) {
  require(axis == "x" || axis == "y", "axis", "expected x or y, got '" + axis + "'");
  AxisControllerParams p;
  p.name = axis;
  p.adaptation_gain = axis == "x" ? 0.01 : 0.1;  // sect. 4.4: nu_x = 0.01, nu_y = 0.1
  return p;
}

control::AdaptiveFuzzyController axis_controller(const AxisControllerParams& p) {
  p.validate();
  const fuzzy::Partition part = fuzzy::Partition::uniform(p.mf_count);
  const std::vector<double>& peaks = part.peaks();
  const auto m = static_cast<Eigen::Index>(peaks.size());
  std::vector<InputSource> sources;
  Eigen::VectorXd gains, ideal;
  switch (p.inputs) {
    case AxisInputs::error_reference:
      sources = {InputSource{Signal::error, 0}, InputSource{Signal::reference, 1}};
      gains = Eigen::Vector2d(1.0 / p.error_range, 1.0 / p.rate_range);
      ideal.resize(m * m);
      for (Eigen::Index i = 0; i < m; ++i)  // first input (e) varies slowest
        for (Eigen::Index j = 0; j < m; ++j)
          ideal[i * m + j] = peaks[static_cast<std::size_t>(j)] * p.rate_range +
                             p.pole * peaks[static_cast<std::size_t>(i)] * p.error_range;  // eq. (5): r_m' + k_1 e
      break;
    case AxisInputs::error:
      sources = {InputSource{Signal::error, 0}};
      gains = Eigen::VectorXd::Constant(1, 1.0 / p.error_range);
      ideal.resize(m);
      for (Eigen::Index i = 0; i < m; ++i) ideal[i] = p.pole * peaks[static_cast<std::size_t>(i)] * p.error_range;
      break;
    case AxisInputs::state:
      sources = {InputSource{Signal::state, 0}};
      gains = Eigen::VectorXd::Constant(1, 1.0 / p.state_range);
      ideal = Eigen::VectorXd::Zero(m);
      break;
  }
  const Eigen::VectorXd theta = p.singletons == AxisSingletons::ideal ? ideal : Eigen::VectorXd::Zero(ideal.size());
  fuzzy::TSSystem system(std::vector<fuzzy::Partition>(sources.size(), part), theta, gains);
  control::ErrorDynamics dynamics(Eigen::VectorXd::Constant(1, p.pole), Eigen::MatrixXd::Identity(1, 1));
  control::AdaptationParams adaptation;
  adaptation.enabled = p.adaptation_gain > 0.0;
  adaptation.gain = std::max(p.adaptation_gain, 1e-300);  // a gain must be > 0 even when adaptation is off
  adaptation.mode = p.adaptation_mode;
  control::SupervisoryParams supervisory;
  supervisory.enabled = p.supervisory;
  supervisory.v_bar = p.v_bar;
  supervisory.f_upper = 0.0;  // eq. 23: f = 0
  supervisory.b_lower = 1.0;  // b = 1
  return control::AdaptiveFuzzyController(std::move(system), std::move(dynamics), std::move(sources), adaptation,
                                          supervisory, true, p.name);
}

control::AdaptiveFuzzyController axis_base_controller(const AxisControllerParams& params) {
  AxisControllerParams p = params;
  require_positive(p.adaptation_gain, "adaptation_gain");  // the design's strategies adapt with it
  p.singletons = AxisSingletons::zeros;
  return axis_controller(p);
}

}  // namespace harmonav::design
