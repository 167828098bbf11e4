// harmonav::nav: the navigation loop (sect. 4.2, 4.4-4.5): stop, take a frame,
// run the pipeline, plan, turn the path into the reference signals r_x(t),
// r_y(t), track the configured fraction of it with the two adaptive fuzzy
// controllers and the wheel mapping, look again; until the goal is reached, a
// collision happens, no path exists for too long, or time runs out.
//
// The loop's stages, each with its own parameters: look (look.hpp), map update
// (floor_map.hpp), plan (plan.hpp), guard (guard.hpp), track (track.hpp); the
// Pilot (pilot.hpp) runs them on a Platform (platform.hpp).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/nav/floor_map.hpp"
#include "harmonav/nav/guard.hpp"
#include "harmonav/nav/look.hpp"
#include "harmonav/nav/movers.hpp"
#include "harmonav/nav/plan.hpp"
#include "harmonav/nav/platform.hpp"
#include "harmonav/nav/records.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/track.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/robot/odometry.hpp"
#include "harmonav/robot/servo.hpp"
#include "harmonav/robot/wheels.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/pipeline.hpp"

namespace harmonav::nav {

enum class Feedback {
  odometry,   //!< the controllers see the encoder odometry (eq. 25)
  true_pose,  //!< the controllers see the simulated robot's true pose
};
std::string to_string(Feedback f);
Feedback feedback_from_string(const std::string& name);  //!< throws ConfigError

constexpr double kMinNavDt = 1e-4;                            //!< the shortest sampling time [s]
constexpr double kMaxStepLogBytes = 512.0 * 1024.0 * 1024.0;  //!< the step log of one run, at most [bytes]

//! The loop as a whole: its clock, its speed, when it ends, the robot's footprint.
struct NavParams {
  double dt{0.1};   //!< control sampling time [s] (1 s on the paper's robot)
  int substeps{4};  //!< simulator: RK4 steps of eq. 1 per sampling step (per odometry interval when shorter)
  //! The wheels are held over a step in pieces of at most this, the odometry (eq. 25) updated after
  //! each: at a slow sampling (1 s) a whole step's pivot turn read as one straight move would put
  //! the estimate far off the arc actually driven [s].
  double odometry_interval{0.1};
  //! Between encoder pulses, each wheel's travel from its commanded speed, kept within the pulse
  //! interval counted (the true travel lies in [n, n + 1) pulses): with few pulses per turn (4 on the
  //! paper's robot, 5.5 cm each) whole pulses alone put the heading off by up to 0.18 rad. Off: eq. 25
  //! on the counted pulses only (the paper's reading).
  bool pulse_interpolation{true};
  double speed{0.4};  //!< v_ref: speed along the planned path of the reference signals [m/s]
  //! Slow v_ref down to the range of the controllers' r_m' input (1 / its input gain), not below min_auto_speed.
  bool auto_speed{true};
  double min_auto_speed{0.1};   //!< [m/s]
  double time_limit{120.0};     //!< [s]
  double stall_time{0.0};       //!< not stall_progress closer to the goal for this long ends as timeout [s]; 0: off
  double stall_progress{0.25};  //!< [m]
  double robot_radius{0.2};     //!< footprint radius for collisions, planning and the guard [m]
  Feedback feedback{Feedback::odometry};
  double score_speed{0.0};  //!< v_ref of the BARN score [m/s]; 0: `speed`
  bool keep_map{false};     //!< return the floor map at the end of the run (NavResult::map)
  //! Livelock: this many looks in a row that track from within livelock_distance of each other
  //! block where the robot keeps trying to go; the third time ends the run (a safe stop). 0: off.
  int livelock_looks{12};
  double livelock_distance{0.15};  //!< [m]
  //! The cells livelocks blocked are unblocked (and the plan made again) once they wall the goal
  //! off: they mark where the robot could not get on from where it stood, not what it saw.
  bool lift_livelock_marks{true};
  void validate() const;  //!< throws ConfigError
};

//! Everything that configures a navigation, stage by stage.
struct NavConfig {
  NavParams loop;
  LookParams look;
  vision::PipelineParams pipeline;  //!< the look's Algorithm 2
  FloorMapParams map;               //!< the map update
  PlanParams plan;
  GuardParams guard;
  MoverParams movers;  //!< moving obstacles: estimated between looks, the guard and giving way
  TrackParams track;
  RenderParams render;  //!< simulator: the camera
  robot::WheelParams wheels;
  //! The wheels' servos: the simulated robot's wheels turn at the speed the servo model gives
  //! for the pulse offset a wheel speed is sent as (dead band, 1 us steps, saturation).
  robot::ServoCalibration servo;
  robot::OdometryParams odometry;
  robot::EncoderParams encoders;  //!< simulator: the encoders
  void validate() const;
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

}  // namespace harmonav::nav
