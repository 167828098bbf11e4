// harmonav::nav: what a navigation run records: how it ended, every sampling
// step, every look, and the run's metrics.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harmonav/robot/wheels.hpp"
#include "harmonav/sim/unicycle.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "harmonav/vision/planner.hpp"

namespace harmonav::nav {

enum class Outcome {
  reached_goal,
  collision,
  no_path,  //!< no path for no_path_timeout: safe stop
  timeout,
  error,
  stopped,  //!< ended from outside: the operator (Ctrl-C), or the end of recorded frames
};
std::string to_string(Outcome o);

//! One sampling step of the loop.
struct StepRecord {
  double t{0.0};
  int look{0};
  sim::Pose pose;                         //!< true pose
  sim::Pose estimate;                     //!< what the controllers saw
  double r_x{0.0}, r_y{0.0};              //!< reference [m]
  double u_x{0.0}, u_y{0.0};              //!< controller outputs [m/s]
  double speed{0.0}, heading_error{0.0};  //!< V [m/s] and dphi [rad] (eq. 24)
  double v_left{0.0}, v_right{0.0};       //!< wheel speeds [m/s] (Algorithm 3)
  robot::WheelAction action{robot::WheelAction::stop};
  double dp_left{0.0}, dp_right{0.0};  //!< encoder increments [pulses]
  double clearance{0.0};               //!< footprint clearance [m]
  bool tracking{true};                 //!< false during turns in place to look
};

//! One look: the frame, the plan, and what came of it.
struct LookRecord {
  double t{0.0};
  sim::Pose pose, estimate;
  vision::PlanStatus status{vision::PlanStatus::no_path};
  std::vector<Eigen::Vector2d> path;    //!< planned path, world frame [m]
  std::vector<Eigen::Vector2i> pixels;  //!< image planner: the path in the image
  double tracked_length{0.0};           //!< the part tracked [m]
  cv::Mat frame, binary;                //!< kept when recording
  std::string action;                   //!< "track", "turn_to_look", "scan", "stop"
};

//! The floor map at the end of a run (NavParams::keep_map).
struct MapSnapshot {
  Eigen::Vector2d origin{0, 0};  //!< world point of cell (0, 0)'s corner [m]
  double resolution{0.0};        //!< [m]
  cv::Mat log_odds;              //!< CV_32F, > 0 occupied
  cv::Mat seen;                  //!< CV_8U, 1 seen by the camera
  cv::Mat traversed;             //!< CV_8U, 1 stood on by the robot
  bool empty() const noexcept { return log_odds.empty(); }
};

struct NavResult {
  Outcome outcome{Outcome::error};
  bool success{false};
  double time{0.0};         //!< [s]
  double path_length{0.0};  //!< travelled [m]
  //! The IAE of eq. 11 over the tracking steps, three ways (docs/design.md, "The navigation IAE"),
  //! each sum_k |error_k| dt [m s] with the true position at the start of step k:
  double iae{0.0};                //!< axes: |r_x - x| + |r_y - y|, the two axis controllers' IAE summed
  double iae_x{0.0}, iae_y{0.0};  //!< per axis: |r_x - x|, |r_y - y|
  double iae_distance{0.0};       //!< distance: |(r_x, r_y) - (x, y)|, to the reference point of the step
  double iae_path{0.0};           //!< path: distance to the look's planned path (the paper's sect. 4.4 wording)
  double min_clearance{0.0};      //!< [m]
  double score{0.0};              //!< BARN score
  double optimal_time{0.0};       //!< t_opt of the score [s]
  double reference_speed{0.0};    //!< v_ref used [m/s]
  int looks{0};
  int collided_with{-1};  //!< obstacle index
  //! The collision, where the platform knows it (the simulator): where the footprint touched the
  //! obstacle, whether the obstacle moves, whether it was in the camera's view at the last look,
  //! and how fast the robot was going toward it (along the contact normal) [m/s].
  Eigen::Vector2d collision_point{0, 0};
  bool collision_moving{false};
  bool collision_in_view{false};
  double collision_robot_speed{0.0};
  int guard_stops{0};      //!< tracking ended by the guard
  int guard_fallbacks{0};  //!< refused steps replaced by the path-following step (GuardParams::fallback)
  vision::FreeSide free_side{vision::FreeSide::bright};  //!< the side the pipeline took as free floor
  int tracking_aborts{0};                                //!< tracking ended by max_tracking_error
  int livelocks{0};                                      //!< livelocks detected (NavParams::livelock_looks)
  double turn_time{0.0};                                 //!< time spent turning on the spot [s]
  double give_way_time{0.0};                             //!< time spent giving way to moving obstacles [s]
  std::string message;
  std::vector<StepRecord> steps;
  std::vector<LookRecord> looks_log;
  MapSnapshot map;              //!< the floor map at the end (with NavParams::keep_map)
  double compute_seconds{0.0};  //!< wall-clock time of the run [s]
};

//! The BARN score: success * t_opt / clip(t, 2 t_opt, 8 t_opt).
double barn_score(bool success, double time, double optimal_time) noexcept;

}  // namespace harmonav::nav
