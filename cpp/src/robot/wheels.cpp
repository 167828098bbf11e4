// harmonav::robot: eq. 24 and Algorithm 3.
#include "harmonav/robot/wheels.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::robot {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

namespace {
constexpr NameTable<BeyondNinety, 3> beyond_ninety_names{
    {{{BeyondNinety::spin_in_place, "spin_in_place"}, {BeyondNinety::pivot, "pivot"}, {BeyondNinety::stop, "stop"}}}};
constexpr NameTable<WheelAction, 6> wheel_action_names{{{{WheelAction::stop, "stop"},
                                                         {WheelAction::straight, "straight"},
                                                         {WheelAction::turn_left, "turn_left"},
                                                         {WheelAction::turn_right, "turn_right"},
                                                         {WheelAction::spin_left, "spin_left"},
                                                         {WheelAction::spin_right, "spin_right"}}}};
}  // namespace

std::string to_string(BeyondNinety v) { return beyond_ninety_names.name(v); }

BeyondNinety beyond_ninety_from_string(const std::string& name) {
  return beyond_ninety_names.parse(name, "beyond", "turn rule beyond 90 degrees");
}

std::string to_string(WheelAction v) { return wheel_action_names.name(v); }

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
