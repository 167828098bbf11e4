#include "harmonav/robot/servo.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "harmonav/error.hpp"

namespace harmonav::robot {

void ServoCalibration::validate() const {
  require_positive(max_speed, "servo.max_speed");
  require(deadband_us >= 0 && deadband_us < saturation_us, "servo.deadband_us",
          "must lie in [0, saturation_us), got " + std::to_string(deadband_us));
  require(saturation_us > 0 && saturation_us <= 500, "servo.saturation_us",
          "must lie in (0, 500] [us], got " + std::to_string(saturation_us));
}

int ServoCalibration::offset_for(double v) const noexcept {
  if (!std::isfinite(v) || std::abs(v) < 1e-9) return 0;
  const double a = std::min(std::abs(v) / max_speed, 1.0);
  const int us = static_cast<int>(std::lround(deadband_us + a * (saturation_us - deadband_us)));
  return v > 0 ? us : -us;
}

double ServoCalibration::speed_for(int offset_us) const noexcept {
  const int a = std::abs(offset_us);
  if (a <= deadband_us) return 0.0;
  const double s = max_speed * std::min(1.0, static_cast<double>(a - deadband_us) / (saturation_us - deadband_us));
  return offset_us > 0 ? s : -s;
}

}  // namespace harmonav::robot
