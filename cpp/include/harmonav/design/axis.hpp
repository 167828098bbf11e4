// harmonav::design: the controller of one robot axis (eq. 23: q' = u), the one builder
// of it (the design's base, the navigation's preset pair, harmonav.presets.axis_controller).
#pragma once

#include <string>

#include "harmonav/control/adaptive_controller.hpp"

namespace harmonav::design {

//! Which signals feed an axis controller's fuzzy system.
enum class AxisInputs {
  error_reference,  //!< (e, r_m'): u* = r_m' + k_1 e (eq. 5 with f = 0, b = 1) is a function of exactly these
  state,            //!< q alone: the paper's reading of "state feedback" on x and y
  error,            //!< e alone
};
std::string to_string(AxisInputs a);
AxisInputs axis_inputs_from_string(const std::string& name);

//! Where an axis controller's singletons start.
enum class AxisSingletons {
  ideal,  //!< the ideal control u* = r_m' + k_1 e of eq. 5 sampled at the rule peaks (error-based layouts)
  zeros,  //!< zero: left to adaptation or design
};
std::string to_string(AxisSingletons s);
AxisSingletons axis_singletons_from_string(const std::string& name);

struct AxisControllerParams {
  AxisInputs inputs{AxisInputs::error_reference};
  double pole{1.0};              //!< k_1 [1/s]: desired error dynamics e' = -k_1 e
  double adaptation_gain{0.01};  //!< nu of eq. 9 (the paper: nu_x = 0.01, nu_y = 0.1); 0: adaptation off
  control::AdaptationMode adaptation_mode{control::AdaptationMode::per_step};
  bool supervisory{true};  //!< u_s of eq. 8
  double v_bar{0.5};       //!< V-bar of eq. 8
  std::string name{"axis"};
  int mf_count{5};           //!< uniform triangular MFs per input (sect. 3.1: peaks -1 ... 1)
  double error_range{1.0};   //!< e mapped onto [-1, 1] [m]
  double rate_range{1.0};    //!< r_m' mapped onto [-1, 1] [m/s]
  double state_range{10.0};  //!< q mapped onto [-1, 1] [m]
  AxisSingletons singletons{AxisSingletons::ideal};
  void validate() const;  //!< throws ConfigError (ideal singletons need an error-based layout)
};

//! The paper's settings of the x- or y-direction controller (sect. 4.4): a default-built
//! AxisControllerParams named "x" or "y" with adaptation gain nu_x = 0.01 or nu_y = 0.1.
//! Throws ConfigError (field "axis") for another axis.
AxisControllerParams paper_axis_params(const std::string& axis);

//! A controller for one robot axis q' = u (eq. 23: f = 0, b = 1): `inputs` fed by
//! mf_count uniform triangular MFs each, input gains 1 / range, singletons as `singletons`
//! says, error dynamics k_1 = pole with Q = 1 (P = 1/2), adaptation (eq. 9) with nu =
//! adaptation_gain, supervisory control (eq. 8) with V-bar, f^U = 0 and b_L = 1.
control::AdaptiveFuzzyController axis_controller(const AxisControllerParams& params = {});

//! The base whose fuzzy system a design replaces: axis_controller with zero singletons
//! (adaptation on: the design turns it on or off per strategy).
control::AdaptiveFuzzyController axis_base_controller(const AxisControllerParams& params = {});

}  // namespace harmonav::design
