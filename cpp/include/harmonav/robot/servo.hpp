// harmonav::robot: continuous-rotation RC servo wheels (sect. 4.1): wheel speed
// [m/s] <-> command pulse offset [us] from the 1.5 ms neutral pulse.
#pragma once

namespace harmonav::robot {

//! A dead band around neutral, then speed rising linearly with the pulse offset up
//! to saturation (the firmware-in-the-loop bench's wheel model; measure your own
//! servos and put their figures in the robot file).
struct ServoCalibration {
  double max_speed{0.18326};  //!< wheel rim speed at saturation_us [m/s] (50 rev/min, 35 mm radius)
  int deadband_us{20};        //!< |offset| below which the wheel stands [us]
  int saturation_us{200};     //!< |offset| from which the wheel turns at max_speed [us]
  void validate() const;      //!< throws ConfigError
  //! The offset [us] for a wheel speed [m/s]: 0 for 0, otherwise past the dead band,
  //! clamped to +-saturation_us. Positive: that wheel drives the robot forward.
  int offset_for(double wheel_speed) const noexcept;
  //! The wheel speed [m/s] the model gives for an offset [us].
  double speed_for(int offset_us) const noexcept;
};

}  // namespace harmonav::robot
