// harmonav::nav: ready-made parts.
#include "harmonav/nav/defaults.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/fuzzy/membership.hpp"
#include "harmonav/fuzzy/ts_system.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

control::AdaptiveFuzzyController axis_controller(const AxisControllerParams& p, const std::string& name) {
  require(p.mf_count >= 2, "mf_count", "must be >= 2, got " + std::to_string(p.mf_count));
  require_positive(p.pole, "pole");
  require_positive(p.error_range, "error_range");
  require_positive(p.rate_range, "rate_range");
  require_non_negative(p.adaptation_gain, "adaptation_gain");
  const fuzzy::Partition part = fuzzy::Partition::uniform(p.mf_count);
  const std::vector<double>& peaks = part.peaks();
  const int m = static_cast<int>(peaks.size());
  Eigen::VectorXd theta(m * m);
  for (int i = 0; i < m; ++i)  // first input (e) varies slowest
    for (int j = 0; j < m; ++j) theta[i * m + j] = peaks[j] * p.rate_range + p.pole * peaks[i] * p.error_range;
  Eigen::VectorXd gains(2);
  gains << 1.0 / p.error_range, 1.0 / p.rate_range;
  fuzzy::TSSystem ts({part, part}, theta, gains);
  Eigen::VectorXd k(1);
  k << p.pole;
  control::ErrorDynamics dynamics(k, Eigen::MatrixXd::Identity(1, 1));
  control::AdaptationParams adaptation;
  adaptation.enabled = p.adaptation_gain > 0.0;
  adaptation.gain = std::max(p.adaptation_gain, 1e-300);
  control::SupervisoryParams supervisory;
  supervisory.enabled = p.supervisory;
  supervisory.v_bar = p.v_bar;
  return control::AdaptiveFuzzyController(std::move(ts), std::move(dynamics),
                                          {{control::Signal::error, 0}, {control::Signal::reference, 1}}, adaptation,
                                          supervisory, true, name);
}

control::ControllerPair default_controller_pair() {
  AxisControllerParams px, py;
  px.adaptation_gain = 0.01;
  py.adaptation_gain = 0.1;
  return {axis_controller(px, "x"), axis_controller(py, "y"), "{}"};
}

std::shared_ptr<vision::PinholeCamera> default_camera() {
  return std::make_shared<vision::PinholeCamera>(
      vision::PinholeParams::from_fov(320, 240, 90.0 * kPi / 180.0, 0.5, 34.0 * kPi / 180.0));
}

NavConfig default_config(double robot_width) {
  require_positive(robot_width, "robot_width");
  NavConfig c;
  c.loop.robot_radius = 0.5 * robot_width;
  c.plan.image.half_width = 0.5 * robot_width;
  const double wheel_base = std::max(0.2, robot_width - 0.06);
  c.wheels.wheel_base = wheel_base;
  c.wheels.max_wheel_speed = 0.6;
  c.odometry.wheel_base = wheel_base;
  c.odometry.wheel_radius = 0.05;
  c.odometry.pulses_per_turn = 512;
  c.pipeline.free_side = vision::FreeSide::floor;  // the floor the robot starts on is free, bright or dark
  return c;
}

}  // namespace harmonav::nav
