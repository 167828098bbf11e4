// harmonav::nav: ready-made parts for a navigation: a controller pair for the
// robot's two axes (until designed pairs are loaded from files), the simulated
// robot's camera and a configuration for a robot of a given width.
#pragma once

#include <memory>
#include <string>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/vision/camera.hpp"

namespace harmonav::nav {

//! The preset pair: two design::axis_controller (inputs e and r_m', 5 MFs each, singletons
//! at the ideal control u* = r_m' + k_1 e of eq. 5); x: adaptation gain 0.01, y: 0.1 (the
//! paper's nu_x, nu_y, sect. 4.4).
control::ControllerPair default_controller_pair();

//! The simulated robot's camera: 320 x 240 pinhole, 90 degrees across, 0.5 m high, tilted 34 degrees down.
std::shared_ptr<vision::PinholeCamera> default_camera();

struct RobotSetup;

//! The navigation set-up for a robot (a robot file, format harmonav.robot): its wheels,
//! servos, encoders, footprint and v_ref (RobotSetup::apply), camera only, the floor the
//! robot starts on taken as free, and a time limit of 300 s (BARN runs of the default robot
//! at 0.15 m/s take up to about 150 s).
NavConfig config_for(const RobotSetup& robot);
//! config_for the default robot (RobotSetup{}: the paper's robot) with a footprint of the given
//! width [m] (BARN: 0.43 m).
NavConfig default_config(double robot_width = 0.4);

}  // namespace harmonav::nav
