// Tests of harmonav::robot: eq. 24, Algorithm 3, eq. 25.
#include <gtest/gtest.h>

#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/robot/odometry.hpp"
#include "harmonav/robot/wheels.hpp"

using namespace harmonav;
using namespace harmonav::robot;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

TEST(Wheels, SpeedAndHeadingOfEquation24) {
  const SpeedHeading s = speed_heading(0.3, 0.4);
  EXPECT_DOUBLE_EQ(s.speed, 0.5);
  EXPECT_NEAR(s.heading, std::atan(0.4 / 0.3), 1e-15);
  EXPECT_NEAR(speed_heading(-1.0, 0.0).heading, 180 * kDeg, 1e-15);  // atan2: all four quadrants
}

TEST(Wheels, Algorithm3ByHand) {
  WheelParams p;
  p.max_wheel_speed = 1.0;
  auto w = wheel_speeds(0.4, 5 * kDeg, p);
  EXPECT_EQ(w.action, WheelAction::straight);
  EXPECT_DOUBLE_EQ(w.left, 0.4);
  EXPECT_DOUBLE_EQ(w.right, 0.4);
  w = wheel_speeds(0.4, 10 * kDeg, p);  // |dphi| <= 10 degrees: straight
  EXPECT_EQ(w.action, WheelAction::straight);
  w = wheel_speeds(0.4, 45 * kDeg, p);
  EXPECT_EQ(w.action, WheelAction::turn_left);
  EXPECT_DOUBLE_EQ(w.left, 0.0);
  EXPECT_DOUBLE_EQ(w.right, 0.4);
  w = wheel_speeds(0.4, -45 * kDeg, p);
  EXPECT_EQ(w.action, WheelAction::turn_right);
  EXPECT_DOUBLE_EQ(w.left, 0.4);
  EXPECT_DOUBLE_EQ(w.right, 0.0);
  w = wheel_speeds(0.4, 120 * kDeg, p);  // beyond 90 degrees: spin in place (default)
  EXPECT_EQ(w.action, WheelAction::spin_left);
  EXPECT_DOUBLE_EQ(w.left, -0.2);
  EXPECT_DOUBLE_EQ(w.right, 0.2);
  w = wheel_speeds(0.4, -170 * kDeg, p);
  EXPECT_EQ(w.action, WheelAction::spin_right);
  p.beyond = BeyondNinety::stop;
  w = wheel_speeds(0.4, 95 * kDeg, p);
  EXPECT_EQ(w.action, WheelAction::stop);
  EXPECT_DOUBLE_EQ(w.left, 0.0);
  p.beyond = BeyondNinety::pivot;
  EXPECT_EQ(wheel_speeds(0.4, -95 * kDeg, p).action, WheelAction::turn_right);
  w = wheel_speeds(3.0, 0.0, p);  // wheel speed limit
  EXPECT_DOUBLE_EQ(w.left, 1.0);
  w = wheel_speeds(0.4, 370 * kDeg, p);  // wrapped to 10 degrees
  EXPECT_EQ(w.action, WheelAction::straight);
  EXPECT_EQ(wheel_speeds(std::nan(""), 0.0, p).action, WheelAction::stop);
}

TEST(Wheels, BodyVelocity) {
  const BodyVelocity b = body_velocity({0.0, 0.4, WheelAction::turn_left}, 0.2);
  EXPECT_DOUBLE_EQ(b.v, 0.2);
  EXPECT_DOUBLE_EQ(b.omega, 2.0);
}

TEST(Odometry, PublishedFormulaByHand) {
  OdometryParams p;
  p.formula = OdometryFormula::published;
  Odometry o(p);
  o.update(2, 1);  // delta = 0 + (2 - 1) * 10 deg; x = 3 cos(10 deg); y = 3 sin(10 deg)
  EXPECT_NEAR(o.pose().phi, 10 * kDeg, 1e-15);
  EXPECT_NEAR(o.pose().x, 3 * std::cos(10 * kDeg), 1e-15);
  EXPECT_NEAR(o.pose().y, 3 * std::sin(10 * kDeg), 1e-15);
  o.update(1, 1);  // straight on: delta unchanged, 2 more units along it
  EXPECT_NEAR(o.pose().x, 5 * std::cos(10 * kDeg), 1e-14);
}

TEST(Odometry, GeneralFormulaByHand) {
  OdometryParams p;
  p.wheel_radius = 0.05;
  p.wheel_base = 0.3;
  p.pulses_per_turn = 4;
  Odometry o(p);
  const double d = 2 * 3.14159265358979323846 * 0.05 / 4;  // 0.0785 m per pulse
  o.update(4, 4);                                          // one wheel turn straight ahead
  EXPECT_NEAR(o.pose().x, 4 * d, 1e-15);
  EXPECT_NEAR(o.pose().y, 0.0, 1e-15);
  o.update(0, 1);  // right wheel one pulse: turn left by d / b, advance d / 2 along the new heading
  EXPECT_NEAR(o.pose().phi, d / 0.3, 1e-15);
  EXPECT_NEAR(o.pose().x, 4 * d + 0.5 * d * std::cos(d / 0.3), 1e-15);
  EXPECT_NEAR(o.pose().y, 0.5 * d * std::sin(d / 0.3), 1e-15);
  EXPECT_THROW(Odometry(OdometryParams{OdometryFormula::general, 0}), ConfigError);
}

TEST(Encoders, CountWholePulses) {
  Encoders e(0.1);
  double l, r;
  e.advance(0.05, 0.25, l, r);
  EXPECT_EQ(l, 0.0);
  EXPECT_EQ(r, 2.0);
  e.advance(0.06, 0.0, l, r);  // 0.11 m: the first pulse
  EXPECT_EQ(l, 1.0);
  EXPECT_EQ(r, 0.0);
  e.advance(-0.3, 0.0, l, r);  // backwards
  EXPECT_EQ(l, -3.0);
  EncoderParams ideal;
  ideal.quantise = false;
  Encoders f(0.1, ideal);
  f.advance(0.05, 0.0, l, r);
  EXPECT_NEAR(l, 0.5, 1e-12);
}
