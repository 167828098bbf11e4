// harmonav::design: the base controller of one robot axis (eq. 23: q' = u).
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

struct AxisControllerParams {
  AxisInputs inputs{AxisInputs::error_reference};
  double pole{1.0};              //!< k_1 [1/s]: desired error dynamics e' = -k_1 e
  double adaptation_gain{0.01};  //!< nu of eq. 9 (the paper: nu_x = 0.01, nu_y = 0.1)
  control::AdaptationMode adaptation_mode{control::AdaptationMode::per_step};
  bool supervisory{true};  //!< u_s of eq. 8
  double v_bar{0.5};       //!< V-bar of eq. 8
  std::string name{"axis"};
  void validate() const;
};

//! An axis controller with a uniform 5-MF partition per input and zero singletons:
//! the base whose fuzzy system a design replaces (error dynamics with Q = 1, f^U = 0, b_L = 1).
control::AdaptiveFuzzyController axis_base_controller(const AxisControllerParams& params = {});

}  // namespace harmonav::design
