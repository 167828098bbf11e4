// harmonav::robot: eq. 24 and Algorithm 3.
#include "harmonav/robot/wheels.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"

namespace harmonav::robot {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::string to_string(BeyondNinety b) {
  switch (b) {
    case BeyondNinety::spin_in_place:
      return "spin_in_place";
    case BeyondNinety::pivot:
      return "pivot";
    case BeyondNinety::stop:
      return "stop";
  }
  return "?";
}

BeyondNinety beyond_ninety_from_string(const std::string& name) {
  for (auto b : {BeyondNinety::spin_in_place, BeyondNinety::pivot, BeyondNinety::stop})
    if (to_string(b) == name) return b;
  throw ConfigError("beyond", "expected spin_in_place, pivot or stop, got '" + name + "'");
}

std::string to_string(WheelAction a) {
  switch (a) {
    case WheelAction::stop:
      return "stop";
    case WheelAction::straight:
      return "straight";
    case WheelAction::turn_left:
      return "turn_left";
    case WheelAction::turn_right:
      return "turn_right";
    case WheelAction::spin_left:
      return "spin_left";
    case WheelAction::spin_right:
      return "spin_right";
  }
  return "?";
}

void WheelParams::validate() const {
  require_positive(wheel_base, "wheel_base");
  require_positive(max_wheel_speed, "max_wheel_speed");
  require_in_range(straight_band, 0.0, kPi, "straight_band");
  require_in_range(turn_limit, straight_band, kPi, "turn_limit");
  require_in_range(spin_speed_ratio, 0.0, 1.0, "spin_speed_ratio");
}

double wrap_angle(double a) noexcept {
  if (!std::isfinite(a)) return a;
  a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

SpeedHeading speed_heading(double u_x, double u_y) noexcept {
  return {std::hypot(u_x, u_y), std::atan2(u_y, u_x)};  // eq. (24)
}

WheelSpeeds wheel_speeds(double speed, double heading_error, const WheelParams& p) noexcept {
  if (!std::isfinite(speed) || !std::isfinite(heading_error) || !(speed > 0.0)) return {};
  const double v = std::min(speed, p.max_wheel_speed);
  const double d = wrap_angle(heading_error);
  // Algorithm 3
  if (std::abs(d) <= p.straight_band) return {v, v, WheelAction::straight};
  if (d > p.straight_band && d < p.turn_limit) return {0.0, v, WheelAction::turn_left};
  if (d < -p.straight_band && d > -p.turn_limit) return {v, 0.0, WheelAction::turn_right};
  // |dphi| >= 90 degrees: the paper is silent.
  switch (p.beyond) {
    case BeyondNinety::spin_in_place: {
      const double s = p.spin_speed_ratio * v;
      return d > 0 ? WheelSpeeds{-s, s, WheelAction::spin_left} : WheelSpeeds{s, -s, WheelAction::spin_right};
    }
    case BeyondNinety::pivot:
      return d > 0 ? WheelSpeeds{0.0, v, WheelAction::turn_left} : WheelSpeeds{v, 0.0, WheelAction::turn_right};
    case BeyondNinety::stop:
      return {};
  }
  return {};
}

BodyVelocity body_velocity(const WheelSpeeds& w, double wheel_base) noexcept {
  return {0.5 * (w.left + w.right), (w.right - w.left) / wheel_base};
}

}  // namespace harmonav::robot
