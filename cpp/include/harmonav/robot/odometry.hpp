// harmonav::robot: wheel encoders and the odometry of eq. 25 (sect. 4.4).
#pragma once

#include <cstdint>
#include <string>

#include "harmonav/rng.hpp"
#include "harmonav/sim/unicycle.hpp"

namespace harmonav::robot {

enum class OdometryFormula {
  general,    //!< from the wheel radius, the wheel base and the pulses per turn (default)
  published,  //!< eq. 25 exactly as printed (pulses and degrees)
};
std::string to_string(OdometryFormula f);
OdometryFormula odometry_formula_from_string(const std::string& name);  //!< throws ConfigError

struct OdometryParams {
  OdometryFormula formula{OdometryFormula::general};
  int pulses_per_turn{4};      //!< encoder pulses per wheel turn (4 on the paper's robot)
  double wheel_radius{0.035};  //!< [m]
  double wheel_base{0.3};      //!< [m]
  //! published: heading change per pulse of difference, (dp_L - dp_R) * this (10 degrees in eq. 25) [rad]
  double published_angle_per_pulse{0.17453292519943295};
  //! published: distance per pulse of the sum dp_L + dp_R (1 in eq. 25 as printed; the pulse
  //! distance / 2 makes it metres) [m]
  double published_distance_per_pulse{1.0};
  void validate() const;  //!< throws ConfigError
  //! Distance the wheel rim travels per pulse: 2 pi r / pulses_per_turn [m].
  double distance_per_pulse() const noexcept;
};

//! Dead reckoning from encoder increments.
class Odometry {
 public:
  explicit Odometry(OdometryParams params = {}, sim::Pose start = {});
  const OdometryParams& params() const noexcept { return params_; }
  //! eq. (25) with the left and right increments (pulses, or fractions of pulses for ideal encoders).
  void update(double dp_left, double dp_right) noexcept;
  //! The estimate in the world frame: [m] and phi counterclockwise [rad] (general), or the
  //! published formula's own units (x, y in published_distance_per_pulse, phi = delta [rad]).
  const sim::Pose& pose() const noexcept { return pose_; }
  void reset(sim::Pose pose) noexcept { pose_ = pose; }

 private:
  OdometryParams params_;
  sim::Pose pose_;
};

//! Simulated wheel encoders: they count the rim travel of each wheel in pulses,
//! whole pulses only when `quantise` (the paper's hall-effect sensors), with an
//! optional random slip (relative travel error per update, normal with slip_std).
struct EncoderParams {
  bool quantise{true};
  double slip_std{0.0};  //!< standard deviation of the relative slip [-]
  std::uint64_t seed{1};
  void validate() const;  //!< throws ConfigError
};

class Encoders {
 public:
  Encoders(double distance_per_pulse, EncoderParams params = {});
  //! Adds the travel [m] of each wheel rim and returns the new pulse increments.
  void advance(double left_travel, double right_travel, double& dp_left, double& dp_right) noexcept;
  double left_count() const noexcept { return counted_left_; }
  double right_count() const noexcept { return counted_right_; }

 private:
  double distance_per_pulse_;
  EncoderParams params_;
  Rng rng_;
  double travel_left_{0.0}, travel_right_{0.0};    // [m]
  double counted_left_{0.0}, counted_right_{0.0};  // [pulses]
};

}  // namespace harmonav::robot
