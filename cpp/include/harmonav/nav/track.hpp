// harmonav::nav: the track stage of the navigation loop (sect. 4.2, 4.4): the
// planned path becomes the reference signals r_x(t), r_y(t) at v_ref; every dt
// the two adaptive fuzzy controllers give (u_x, u_y), eq. 24 and Algorithm 3
// give the wheel speeds; a fraction of the path is tracked before the next look.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/robot/wheels.hpp"
#include "harmonav/sim/reference.hpp"
#include "harmonav/sim/unicycle.hpp"

namespace harmonav::nav {

//! How long a turn of Algorithm 3 lasts within a sampling step (the paper is silent).
enum class TurnMode {
  settle,  //!< turn until the heading is reached, then straight for the rest of the step (default)
  held,    //!< the wheel speeds are held for the whole step (Algorithm 3 read literally)
};
std::string to_string(TurnMode m);
TurnMode turn_mode_from_string(const std::string& name);  //!< throws ConfigError

struct TrackParams {
  double fraction{0.25};           //!< fraction of each planned path tracked before looking again (25 % in the paper)
  double max_tracking_error{0.2};  //!< farther from the reference ends the tracking and looks again [m]; 0: off
  double corridor{0.1};            //!< farther from the planned path ends the tracking and looks again [m]; 0: off
  TurnMode turns{TurnMode::settle};
  bool first_step_rate{false};  //!< the first step of a look sees r_m' of the first segment (false: 0, the hold)
  sim::Interpolation interpolation{sim::Interpolation::linear};
  //! A narrow passage ahead (where the path's speed profile slows down) farther than twice this: the
  //! tracked part ends this far before it, so the robot looks at the passage from near before it
  //! goes through (the feet mapped from afar are coarse, and the odometry drifts) [m]; 0: off.
  double look_before_narrow{0.4};
  void validate() const;  //!< throws ConfigError
};

//! The reference signals r_x(t), r_y(t) of a planned path: the first `length` [m] of it at
//! speed v_ref [m/s], from t = 0, sampled every 5 cm of its length. With `speed` (a factor per
//! path point, interpolated along it), the speed there is v_ref times the factor.
std::pair<sim::Reference, sim::Reference> path_references(const std::vector<Eigen::Vector2d>& path, double length,
                                                          double v_ref, sim::Interpolation interpolation,
                                                          const std::vector<double>& speed = {});

//! One commanded sampling step.
struct StepCommand {
  double r_x{0.0}, r_y{0.0};              //!< reference [m]
  double u_x{0.0}, u_y{0.0};              //!< controller outputs [m/s]
  double speed{0.0}, heading_error{0.0};  //!< V [m/s] and dphi [rad] (eq. 24)
  robot::WheelSpeeds wheels;              //!< Algorithm 3 (stopped when a controller failed)
  robot::BodyVelocity body;               //!< of `wheels`
  double turn_time{0.0};                  //!< [s] how long `wheels` are held: dt, or less for a settled turn
  double v_after{0.0};                    //!< [m/s] straight speed for the rest of the step after a settled turn
  bool off_track{false};                  //!< the estimate left the reference or the corridor: stop and look again
};

class Tracker {
 public:
  //! Throws ConfigError for bad parameters.
  Tracker(const control::ControllerPair& controllers, TrackParams params, robot::WheelParams wheels, double dt);
  const TrackParams& params() const noexcept { return params_; }
  int order() const noexcept { return cx_.order(); }
  //! Resets the controllers' adaptation and the rate estimate, the robot standing at `start`.
  void reset(const sim::Pose& start);
  //! Starts following a planned path (world frame): the part tracked before the next look is
  //! `fraction` of it, the whole of it when it ends within goal_tolerance of the goal and is
  //! shorter than 1 m, at least 0.1 m. Returns the number of steps of that part (at least 2 when
  //! the first step is a hold, without first_step_rate).
  //! `speed`: a factor of v_ref per path point (slower in narrow passages); empty: 1.
  long follow(const std::vector<Eigen::Vector2d>& path, double v_ref, const Eigen::Vector2d& goal,
              double goal_tolerance, const std::vector<double>& speed = {});
  //! Step k's command without the controllers: V and phi toward the reference point of step k + 1
  //! from the estimate (u = (r(t_k+1) - e) / dt on each axis), through eq. (24) and Algorithm 3,
  //! as a step of `step` would drive it. Leaves the controllers alone. What the guard falls back on.
  StepCommand fallback_step(long k, const sim::Pose& e) const noexcept;
  double tracked_length() const noexcept { return tracked_; }
  //! The planned path being followed (world frame).
  const std::vector<Eigen::Vector2d>& path() const noexcept { return path_; }
  //! Step k of the path being followed, from the estimated pose: the reference, both
  //! controllers (which adapt), eq. 24 and Algorithm 3. Never throws.
  StepCommand step(long k, const sim::Pose& estimate) noexcept;

 private:
  // V, dphi and the wheels from cmd's (u_x, u_y) at heading phi: eq. (24), then Algorithm 3
  void command(StepCommand& cmd, double phi) const noexcept;
  void settle(StepCommand& cmd) const noexcept;  // the step's body velocity, turn_time and v_after
  control::AdaptiveFuzzyController cx_, cy_;
  TrackParams params_;
  robot::WheelParams wheels_;
  double dt_;
  sim::Pose previous_;
  std::vector<Eigen::Vector2d> path_;
  sim::Reference ref_x_, ref_y_;
  double v_ref_{0.0}, tracked_{0.0};
};

}  // namespace harmonav::nav
