// harmonav::robot: encoders and eq. 25.
#include "harmonav/robot/odometry.hpp"

#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"
#include "harmonav/robot/wheels.hpp"

namespace harmonav::robot {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

namespace {
constexpr NameTable<OdometryFormula, 2> odometry_formula_names{
    {{{OdometryFormula::general, "general"}, {OdometryFormula::published, "published"}}}};
}  // namespace

std::string to_string(OdometryFormula v) { return odometry_formula_names.name(v); }

OdometryFormula odometry_formula_from_string(const std::string& name) {
  return odometry_formula_names.parse(name, "formula", "odometry formula");
}

void OdometryParams::validate() const {
  require(pulses_per_turn >= 1, "pulses_per_turn", "must be >= 1, got " + std::to_string(pulses_per_turn));
  require_positive(wheel_radius, "wheel_radius");
  require_positive(wheel_base, "wheel_base");
  require_finite(published_angle_per_pulse, "published_angle_per_pulse");
  require_positive(published_distance_per_pulse, "published_distance_per_pulse");
}

double OdometryParams::distance_per_pulse() const noexcept { return 2.0 * kPi * wheel_radius / pulses_per_turn; }

Odometry::Odometry(OdometryParams params, sim::Pose start) : params_(params), pose_(start) {
  params_.validate();
  require_finite(start.x, "start.x");
  require_finite(start.y, "start.y");
  require_finite(start.phi, "start.phi");
}

void Odometry::update(double dp_left, double dp_right) noexcept {
  if (!std::isfinite(dp_left) || !std::isfinite(dp_right)) return;
  if (params_.formula == OdometryFormula::published) {
    // eq. (25) as printed
    pose_.phi = pose_.phi + (dp_left - dp_right) * params_.published_angle_per_pulse;
    pose_.x = pose_.x + (dp_left + dp_right) * params_.published_distance_per_pulse * std::cos(pose_.phi);
    pose_.y = pose_.y + (dp_left + dp_right) * params_.published_distance_per_pulse * std::sin(pose_.phi);
    return;
  }
  // eq. (25), general form: the same structure from the wheel geometry, heading counterclockwise.
  const double d = params_.distance_per_pulse();
  pose_.phi = wrap_angle(pose_.phi + (dp_right - dp_left) * d / params_.wheel_base);
  const double ds = 0.5 * (dp_left + dp_right) * d;
  pose_.x += ds * std::cos(pose_.phi);
  pose_.y += ds * std::sin(pose_.phi);
}

void EncoderParams::validate() const { require_non_negative(slip_std, "slip_std"); }

Encoders::Encoders(double distance_per_pulse, EncoderParams params)
    : distance_per_pulse_(distance_per_pulse), params_(params), rng_(params.seed) {
  require_positive(distance_per_pulse, "distance_per_pulse");
  params_.validate();
}

void Encoders::advance(double left, double right, double& dp_left, double& dp_right) noexcept {
  if (!std::isfinite(left) || !std::isfinite(right)) {
    dp_left = dp_right = 0.0;
    return;
  }
  if (params_.slip_std > 0.0) {
    left *= 1.0 + rng_.normal(0.0, params_.slip_std);
    right *= 1.0 + rng_.normal(0.0, params_.slip_std);
  }
  travel_left_ += left;
  travel_right_ += right;
  double cl = travel_left_ / distance_per_pulse_, cr = travel_right_ / distance_per_pulse_;
  if (params_.quantise) {
    cl = std::floor(cl + 1e-9);
    cr = std::floor(cr + 1e-9);
  }
  dp_left = cl - counted_left_;
  dp_right = cr - counted_right_;
  counted_left_ = cl;
  counted_right_ = cr;
}

}  // namespace harmonav::robot
