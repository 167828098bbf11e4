// harmonav::design: training reference pairs (x_r(t), y_r(t)) like the ones the
// image-plane planner produces (sect. 1, 4.2): a robot moving at a set speed along
// a smooth path with turns, replanned after each tracked fraction, sampled at dt.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "harmonav/sim/reference.hpp"

namespace harmonav::design {

struct TrainingPathParams {
  double speed{0.15};          //!< robot speed along the path [m/s]
  double planned_length{3.0};  //!< length of one planned path [m]
  double fraction{0.25};       //!< fraction of each planned path tracked before replanning (25 %, sect. 4.2)
  int segments{10};            //!< planned paths (tracked fractions) in one reference
  double max_curvature{1.0};   //!< largest path curvature [1/m]
  double goal_heading{1.5707963267948966};  //!< direction of the goal [rad] (+y: the camera looks along +y)
  double goal_pull{0.6};     //!< curvature per radian of heading error that turns the path toward the goal [1/m]
  double replan_jump{0.05};  //!< largest offset between a segment's end and the next segment's start [m]
  double start_offset{0.3};  //!< the robot starts this far behind the first point (camera blind area) [m]
  double dt{1.0};            //!< sampling time [s]
  void validate() const;
};

//! A sampled reference pair: t_k = k dt, positions and velocities.
struct TrainingPath {
  Eigen::VectorXd t;   //!< [s]
  Eigen::VectorXd x;   //!< x_r(t_k) [m]
  Eigen::VectorXd y;   //!< y_r(t_k) [m]
  Eigen::VectorXd vx;  //!< x_r'(t_k) [m/s]
  Eigen::VectorXd vy;  //!< y_r'(t_k) [m/s]
  double x0{0.0};      //!< the robot's initial position [m]
  double y0{0.0};
  double duration() const noexcept { return t.size() ? t[t.size() - 1] : 0.0; }
  //! r_m = x_r with r_m' = x_r' (samples, linear between them).
  sim::Reference x_reference() const;
  sim::Reference y_reference() const;
};

//! A reference pair for the seed: the same seed gives the same path everywhere.
TrainingPath generate_training_path(const TrainingPathParams& params, std::uint64_t seed);

}  // namespace harmonav::design
