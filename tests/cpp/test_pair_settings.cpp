// Tests of harmonav::nav pair settings: the sampling time and reference speed a pair was designed for.
#include <gtest/gtest.h>

#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/pair_settings.hpp"
#include "harmonav/nav/robot_setup.hpp"

using namespace harmonav;
using namespace harmonav::nav;

namespace {
control::ControllerPair pair_with(const std::string& metadata) {
  control::ControllerPair p = default_controller_pair();
  p.metadata = metadata;
  return p;
}

std::string field_of(const std::string& metadata) {
  try {
    settings_from_metadata(metadata);
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "no error";
}
}  // namespace

TEST(PairSettings, ReadsBothFieldsAndLeavesTheRestAlone) {
  const PairSettings s = settings_from_metadata(R"({"sampling_time": 0.25, "reference_speed": 0.3, "seed": 4})");
  ASSERT_TRUE(s.sampling_time && s.reference_speed);
  EXPECT_DOUBLE_EQ(*s.sampling_time, 0.25);
  EXPECT_DOUBLE_EQ(*s.reference_speed, 0.3);
  EXPECT_FALSE(s.empty());
  EXPECT_TRUE(settings_from_metadata("{}").empty());
  EXPECT_TRUE(settings_from_metadata(R"({"sampling_time": null})").empty());
  const PairSettings only_dt = settings_from_metadata(R"({"sampling_time": 1})");
  EXPECT_TRUE(only_dt.sampling_time && !only_dt.reference_speed);
}

TEST(PairSettings, NamesTheBadField) {
  EXPECT_EQ(field_of(R"({"sampling_time": "fast"})"), "metadata.sampling_time");
  EXPECT_EQ(field_of(R"({"sampling_time": 0})"), "metadata.sampling_time");
  EXPECT_EQ(field_of(R"({"reference_speed": -0.4})"), "metadata.reference_speed");
  EXPECT_EQ(field_of("[1, 2]"), "metadata");
  EXPECT_EQ(field_of("{not json"), "metadata");
}

TEST(PairSettings, ApplySetsDtAndSpeedAndStopsGuessingTheSpeed) {
  NavConfig c;
  NavParams& p = c.loop;
  const double dt0 = p.dt;
  const PairSettings none = apply_pair_settings(pair_with("{}"), c);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(p.dt, dt0);
  EXPECT_TRUE(p.auto_speed);

  apply_pair_settings(pair_with(R"({"sampling_time": 0.2})"), c);
  EXPECT_DOUBLE_EQ(p.dt, 0.2);
  EXPECT_TRUE(p.auto_speed);  // the speed is not stated: still taken from the input range

  apply_pair_settings(pair_with(R"({"sampling_time": 0.05, "reference_speed": 0.25, "first_step_rate": true})"), c);
  EXPECT_DOUBLE_EQ(p.dt, 0.05);
  EXPECT_DOUBLE_EQ(p.speed, 0.25);
  EXPECT_FALSE(p.auto_speed);
  EXPECT_TRUE(c.track.first_step_rate);  // the track stage's setting
}

TEST(PairSettings, FallsBackToTheXControllersMetadata) {
  control::ControllerPair p = pair_with(R"({"reference_speed": 0.3})");
  p.x.set_metadata(R"({"sampling_time": 0.5, "reference_speed": 0.9})");
  const PairSettings s = pair_settings(p);
  ASSERT_TRUE(s.sampling_time && s.reference_speed);
  EXPECT_DOUBLE_EQ(*s.sampling_time, 0.5);    // the pair says nothing: the x controller's
  EXPECT_DOUBLE_EQ(*s.reference_speed, 0.3);  // the pair's own wins
}

TEST(PairSettings, TheNavigatorRunsAtThePairsSettings) {
  World w;
  w.start = {0.0, 0.0, 1.5707963267948966};
  w.goal = {0.0, 2.5};
  const control::ControllerPair pair = pair_with(R"({"sampling_time": 0.2, "reference_speed": 0.3})");
  NavConfig cfg = default_config(0.3);
  apply_pair_settings(pair, cfg);
  const NavResult r = Navigator(w, pair, default_camera(), cfg).run();
  ASSERT_EQ(r.outcome, Outcome::reached_goal) << r.message;
  EXPECT_DOUBLE_EQ(r.reference_speed, 0.3);
  ASSERT_GE(r.steps.size(), 2u);
  for (std::size_t i = 1; i < r.steps.size(); ++i) EXPECT_NEAR(r.steps[i].t - r.steps[i - 1].t, 0.2, 1e-9);
}

// ------------------------------------------------------------------ one robot

TEST(Robot, TheSimulatorsDefaultRobotIsTheRobotFilesRobot) {
  const RobotSetup robot;  // the robot file's defaults: the paper's robot as the firmware bench models it
  const NavConfig c = default_config(0.4);
  EXPECT_EQ(c.wheels.wheel_base, robot.wheel_base);
  EXPECT_EQ(c.odometry.wheel_base, robot.wheel_base);
  EXPECT_EQ(c.odometry.wheel_radius, robot.wheel_radius);
  EXPECT_EQ(c.odometry.pulses_per_turn, 4);
  EXPECT_EQ(c.wheels.max_wheel_speed, robot.servo.max_speed);
  EXPECT_EQ(c.servo.max_speed, robot.servo.max_speed);
  EXPECT_EQ(c.servo.deadband_us, robot.servo.deadband_us);
  EXPECT_EQ(c.servo.saturation_us, robot.servo.saturation_us);
  EXPECT_EQ(c.loop.speed, robot.reference_speed);
  EXPECT_LE(c.look.spin_speed, robot.servo.max_speed);
  EXPECT_EQ(c.loop.robot_radius, 0.2);
  EXPECT_TRUE(robot_of(c).differences(robot).empty());
  // a robot file's robot, wherever the set-up is made from it
  RobotSetup other;
  other.wheel_base = 0.25;
  other.servo.max_speed = 0.3;
  other.reference_speed = 0.2;
  const NavConfig o = config_for(other);
  EXPECT_EQ(o.wheels.wheel_base, 0.25);
  EXPECT_EQ(o.loop.speed, 0.2);
  EXPECT_EQ(robot_of(o).differences(robot),
            (std::vector<std::string>{"wheel_base: 0.25 vs 0.3", "reference_speed: 0.2 vs 0.15",
                                      "servo.max_speed: 0.3 vs 0.18326"}));
  other.reference_speed = 0.5;  // faster than its servos
  try {
    other.validate();
    ADD_FAILURE() << "a v_ref above the servos' speed was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "reference_speed");
  }
}

TEST(Robot, TheSimulatedWheelsTurnAsTheServosDo) {
  World w;
  w.start = {0.0, 0.0, 1.5707963267948966};
  w.goal = {0.0, 2.5};
  NavConfig cfg = default_config(0.3);
  cfg.loop.feedback = Feedback::true_pose;
  cfg.loop.speed = 0.4;  // ask for more than the servos give...
  cfg.wheels.max_wheel_speed = 0.5;
  cfg.loop.time_limit = 20.0;
  const NavResult r = Navigator(w, default_controller_pair(), default_camera(), cfg).run();
  ASSERT_GE(r.steps.size(), 20u);
  // ...the wheels turn at most at the servos' speed: no step moves the robot further
  for (std::size_t i = 1; i < r.steps.size(); ++i) {
    const double moved =
        std::hypot(r.steps[i].pose.x - r.steps[i - 1].pose.x, r.steps[i].pose.y - r.steps[i - 1].pose.y);
    EXPECT_LE(moved, cfg.servo.max_speed * cfg.loop.dt + 1e-9) << "step " << i;
  }
  bool commanded_faster = false;
  for (const StepRecord& s : r.steps) commanded_faster |= std::max(s.v_left, s.v_right) > cfg.servo.max_speed + 0.05;
  EXPECT_TRUE(commanded_faster);  // the commands asked for more
  // within the dead band nothing moves: a servo whose dead band swallows every command
  cfg.servo.deadband_us = 199;
  cfg.servo.max_speed = 1e-4;  // every command saturates at 0.1 mm/s
  const NavResult still = Navigator(w, default_controller_pair(), default_camera(), cfg).run();
  EXPECT_LT(still.path_length, 1e-4 * still.time + 1e-9);
}

TEST(PairSettings, ThePairsRobotAndTheMismatchWarning) {
  const PairSettings none = settings_from_metadata(R"({"sampling_time": 1})");
  EXPECT_FALSE(none.robot);
  EXPECT_EQ(robot_mismatch(none, default_config()), "");
  const PairSettings s = settings_from_metadata(R"({"robot": {"format": "harmonav.robot", "version": 1}})");
  ASSERT_TRUE(s.robot);
  EXPECT_EQ(s.robot->name, "paper");
  EXPECT_EQ(robot_mismatch(s, default_config()), "");     // its own robot
  EXPECT_EQ(robot_mismatch(s, default_config(0.6)), "");  // another footprint moves the same
  NavConfig other = default_config();
  other.wheels.wheel_base = 0.25;
  other.odometry.pulses_per_turn = 16;
  const std::string w = robot_mismatch(s, other);
  EXPECT_NE(w.find("robot 'paper'"), std::string::npos) << w;
  EXPECT_NE(w.find("wheel_base: 0.3 vs 0.25"), std::string::npos) << w;
  EXPECT_NE(w.find("pulses_per_turn: 4 vs 16"), std::string::npos) << w;
  // a pair that asks for references faster than the wheels
  const PairSettings fast = settings_from_metadata(R"({"reference_speed": 0.4})");
  EXPECT_NE(robot_mismatch(fast, default_config()).find("faster than this robot's wheels"), std::string::npos);
  EXPECT_EQ(field_of(R"({"robot": {"format": "harmonav.robot", "version": 1, "wheel_base": -1}})"),
            "metadata.robot.wheel_base");
  EXPECT_EQ(field_of(R"({"robot": 3})"), "metadata.robot");
  // the first step's rate: the explicit field, never guessed from the protocol's name
  EXPECT_FALSE(settings_from_metadata(R"({"protocol_name": "paper"})").first_step_rate);
  EXPECT_TRUE(*settings_from_metadata(R"({"first_step_rate": true})").first_step_rate);
}
