// harmonav::nav: the navigation loop (sect. 4.2, 4.4-4.5): stop, take a frame,
// run the pipeline, plan, turn the path into the reference signals r_x(t),
// r_y(t), track the configured fraction of it with the two adaptive fuzzy
// controllers and the wheel mapping, look again; until the goal is reached, a
// collision happens, no path exists for too long, or time runs out.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/robot/odometry.hpp"
#include "harmonav/robot/servo.hpp"
#include "harmonav/robot/wheels.hpp"
#include "harmonav/sim/reference.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "harmonav/vision/planner.hpp"

namespace harmonav::nav {

enum class PlannerKind {
  image,      //!< the paper's: plan in the current image, project onto the floor
  floor_map,  //!< plan on the floor map accumulated from past frames (camera only)
};
//! How long a turn of Algorithm 3 lasts within a sampling step (the paper is silent).
enum class TurnMode {
  settle,  //!< turn until the heading is reached, then straight for the rest of the step (default)
  held,    //!< the wheel speeds are held for the whole step (Algorithm 3 read literally)
};
enum class Feedback {
  odometry,   //!< the controllers see the encoder odometry (eq. 25)
  true_pose,  //!< the controllers see the simulated robot's true pose
};
enum class Outcome {
  reached_goal,
  collision,
  no_path,  //!< no path for no_path_timeout: safe stop
  timeout,
  error,
  stopped,  //!< ended from outside: the operator (Ctrl-C), or the end of recorded frames
};
std::string to_string(PlannerKind k);
std::string to_string(Feedback f);
std::string to_string(TurnMode m);
TurnMode turn_mode_from_string(const std::string& name);  //!< throws ConfigError
std::string to_string(Outcome o);
PlannerKind planner_kind_from_string(const std::string& name);  //!< throws ConfigError
Feedback feedback_from_string(const std::string& name);         //!< throws ConfigError

struct NavParams {
  double dt{0.1};     //!< control sampling time [s] (1 s on the paper's robot)
  int substeps{4};    //!< RK4 steps of eq. 1 per sampling step
  double speed{0.4};  //!< v_ref: speed along the planned path of the reference signals [m/s]
  //! Slow v_ref down to the range of the controllers' r_m' input (1 / its input gain), not below min_auto_speed.
  bool auto_speed{true};
  double min_auto_speed{0.1};      //!< [m/s]
  double track_fraction{0.25};     //!< fraction of each planned path tracked before looking again (25 % in the paper)
  double horizon{2.5};             //!< floor_map: path length the fraction applies to [m]
  double time_limit{120.0};        //!< [s]
  double no_path_timeout{20.0};    //!< consecutive time without a path before a safe stop [s]
  double stall_time{0.0};          //!< not stall_progress closer to the goal for this long ends as timeout [s]; 0: off
  double stall_progress{0.25};     //!< [m]
  double scan_turn{0.7};           //!< turn in place to look elsewhere when no path is found [rad]
  double look_turn{0.6};           //!< turn in place first when the path leaves the view by more than this [rad]
  double spin_speed{0.25};         //!< wheel speed of turns in place [m/s]
  double robot_radius{0.2};        //!< footprint radius for collisions and planning [m]
  double inflation_margin{0.08};   //!< floor_map: planning clearance beyond the radius [m]
  double look_time{0.0};           //!< time spent standing to take and process a frame [s]
  double max_tracking_error{0.2};  //!< farther from the reference ends the tracking and looks again [m]; 0: off
  double corridor{0.1};            //!< farther from the planned path ends the tracking and looks again [m]; 0: off
  bool guard{true};                //!< stop a step that would bring the footprint onto an obstacle of the floor map
  double guard_margin{0.05};       //!< the guard keeps this much beyond robot_radius from mapped obstacles [m]
  PlannerKind planner{PlannerKind::floor_map};
  Feedback feedback{Feedback::odometry};
  TurnMode turns{TurnMode::settle};
  bool first_step_rate{false};  //!< the first step of a look sees r_m' of the first segment (false: 0, the hold)
  sim::Interpolation interpolation{sim::Interpolation::linear};
  double score_speed{0.0};     //!< v_ref of the BARN score [m/s]; 0: `speed`
  int record_frames_every{0};  //!< keep the camera and binary images of every n-th look (0: none)
  void validate() const;       //!< throws ConfigError
};

//! Everything that configures a navigation.
struct NavConfig {
  NavParams loop;
  vision::PipelineParams pipeline;
  vision::PlannerParams planner;  //!< half_width is taken from loop.robot_radius
  FloorMapParams map;
  RenderParams render;
  robot::WheelParams wheels;
  //! The wheels' servos: the simulated robot's wheels turn at the speed the servo model gives
  //! for the pulse offset a wheel speed is sent as (dead band, 1 us steps, saturation).
  robot::ServoCalibration servo;
  robot::OdometryParams odometry;
  robot::EncoderParams encoders;
  void validate() const;
};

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

struct NavResult {
  Outcome outcome{Outcome::error};
  bool success{false};
  double time{0.0};         //!< [s]
  double path_length{0.0};  //!< travelled [m]
  double iae{0.0};          //!< sum over steps of (|r_x - x| + |r_y - y|) dt [m s]
  double iae_x{0.0}, iae_y{0.0};
  double min_clearance{0.0};    //!< [m]
  double score{0.0};            //!< BARN score
  double optimal_time{0.0};     //!< t_opt of the score [s]
  double reference_speed{0.0};  //!< v_ref used [m/s]
  int looks{0};
  int collided_with{-1};                                 //!< obstacle index
  int guard_stops{0};                                    //!< tracking ended by the guard
  vision::FreeSide free_side{vision::FreeSide::bright};  //!< the side the pipeline took as free floor
  int tracking_aborts{0};                                //!< tracking ended by max_tracking_error
  std::string message;
  std::vector<StepRecord> steps;
  std::vector<LookRecord> looks_log;
  double compute_seconds{0.0};  //!< wall-clock time of the run [s]
};

class Pilot;

//! The navigation loop on a simulated robot in a world (a Pilot on the simulator's Platform).
class Navigator {
 public:
  //! Throws ConfigError for a bad configuration or a world whose start is inside an obstacle.
  Navigator(World world, control::ControllerPair controllers, std::shared_ptr<const vision::CameraModel> camera,
            NavConfig config = {});
  const World& world() const noexcept { return world_; }
  const NavConfig& config() const noexcept { return config_; }
  const vision::CameraModel& camera() const noexcept { return *camera_; }
  //! Runs one navigation from the world's start. Never throws (errors end the run with Outcome::error).
  NavResult run() noexcept;

 private:
  World world_;
  std::shared_ptr<const vision::CameraModel> camera_;
  NavConfig config_;
  std::shared_ptr<const Pilot> pilot_;
};

//! The BARN score: success * t_opt / clip(t, 2 t_opt, 8 t_opt).
double barn_score(bool success, double time, double optimal_time) noexcept;

}  // namespace harmonav::nav
