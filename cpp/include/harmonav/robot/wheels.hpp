// harmonav::robot: from the controllers' u_x, u_y to the wheel speeds
// (eq. 24 and Algorithm 3, sect. 4.4).
#pragma once

#include <string>

namespace harmonav::robot {

//! What to do when the heading error is 90 degrees or more (the paper is silent).
enum class BeyondNinety {
  spin_in_place,  //!< V_L = -V_s, V_R = +V_s (or the reverse): turn on the spot toward the heading (default)
  pivot,          //!< as for a heading error just under 90 degrees (one wheel stopped)
  stop,           //!< both wheels stopped (the paper's algorithm read literally: no branch applies)
};
std::string to_string(BeyondNinety b);
BeyondNinety beyond_ninety_from_string(const std::string& name);  //!< throws ConfigError

struct WheelParams {
  double wheel_base{0.3};                     //!< distance between the drive wheels [m]
  double max_wheel_speed{0.5};                //!< largest wheel speed magnitude [m/s]
  double straight_band{0.17453292519943295};  //!< |dphi| up to this: straight ahead (10 degrees) [rad]
  double turn_limit{1.5707963267948966};      //!< pivot turns below this heading error (90 degrees) [rad]
  BeyondNinety beyond{BeyondNinety::spin_in_place};
  double spin_speed_ratio{0.5};  //!< spinning in place: wheel speed = ratio * V [-]
  void validate() const;         //!< throws ConfigError
};

//! eq. (24): V = sqrt(u_x^2 + u_y^2), phi = atan(u_y / u_x) (atan2, all four quadrants).
struct SpeedHeading {
  double speed{0.0};    //!< V [m/s]
  double heading{0.0};  //!< phi [rad]
};
SpeedHeading speed_heading(double u_x, double u_y) noexcept;

enum class WheelAction { stop, straight, turn_left, turn_right, spin_left, spin_right };
std::string to_string(WheelAction a);

struct WheelSpeeds {
  double left{0.0};   //!< V_L [m/s]
  double right{0.0};  //!< V_R [m/s]
  WheelAction action{WheelAction::stop};
};

//! Algorithm 3: wheel speeds from the speed V and the heading error dphi (desired
//! heading minus current heading, wrapped to (-pi, pi]); V is limited to the
//! wheel speed limit. Non-finite input stops the wheels.
WheelSpeeds wheel_speeds(double speed, double heading_error, const WheelParams& params) noexcept;

//! Body velocities of a differential drive: v = (V_L + V_R) / 2, omega = (V_R - V_L) / b.
struct BodyVelocity {
  double v{0.0};      //!< [m/s]
  double omega{0.0};  //!< [rad/s]
};
BodyVelocity body_velocity(const WheelSpeeds& wheels, double wheel_base) noexcept;

//! An angle wrapped to (-pi, pi].
double wrap_angle(double angle) noexcept;

}  // namespace harmonav::robot
