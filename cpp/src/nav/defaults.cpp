// harmonav::nav: ready-made parts.
#include "harmonav/nav/defaults.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/design/axis.hpp"
#include "harmonav/error.hpp"
#include "harmonav/fuzzy/membership.hpp"
#include "harmonav/fuzzy/ts_system.hpp"
#include "harmonav/nav/robot_setup.hpp"

namespace harmonav::nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

control::ControllerPair default_controller_pair() {
  return {design::axis_controller(design::paper_axis_params("x")),
          design::axis_controller(design::paper_axis_params("y")), "{}"};
}

std::shared_ptr<vision::PinholeCamera> default_camera() {
  return std::make_shared<vision::PinholeCamera>(
      vision::PinholeParams::from_fov(320, 240, 90.0 * kPi / 180.0, 0.5, 34.0 * kPi / 180.0));
}

NavConfig config_for(const RobotSetup& robot) {
  NavConfig c;
  robot.apply(c);
  c.loop.time_limit = 300.0;
  c.pipeline.free_side = vision::FreeSide::floor;  // the floor the robot starts on is free, bright or dark
  return c;
}

NavConfig default_config(double robot_width) {
  require_positive(robot_width, "robot_width");
  RobotSetup robot;
  robot.robot_radius = 0.5 * robot_width;
  return config_for(robot);
}

}  // namespace harmonav::nav
